#include "inertc/solve/profile_ordering.hpp"

#include <algorithm>
#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/cuthill_mckee_ordering.hpp>
#include <boost/property_map/property_map.hpp>
#include <cstdint>
#include <deque>
#include <numeric>
#include <stdexcept>
#include <string>
#include <tuple>

namespace inertc {

bool is_permutation(std::span<const int> perm) {
  std::vector<bool> seen(perm.size(), false);
  for (const int v : perm) {
    if (v < 0 || static_cast<std::size_t>(v) >= perm.size() || seen[v]) return false;
    seen[v] = true;
  }
  return true;
}

Permutation inverse(std::span<const int> perm) {
  if (!is_permutation(perm))
    throw std::invalid_argument("inverse: not a permutation of 0.." +
                                std::to_string(static_cast<long>(perm.size()) - 1));
  Permutation pos(perm.size());
  for (std::size_t k = 0; k < perm.size(); ++k) pos[perm[k]] = static_cast<int>(k);
  return pos;
}

Permutation natural_ordering(int n) {
  if (n < 0) throw std::invalid_argument("natural_ordering: negative size " + std::to_string(n));
  Permutation perm(static_cast<std::size_t>(n));
  std::iota(perm.begin(), perm.end(), 0);
  return perm;
}

namespace {

/// Row lengths i - f_i of the lower triangle of P N P', row by row.
std::vector<int> row_lengths(const UnknownGraph& graph, std::span<const int> perm) {
  if (static_cast<int>(perm.size()) != graph.size())
    throw std::invalid_argument("profile: permutation of " + std::to_string(perm.size()) +
                                " unknowns for a graph of " + std::to_string(graph.size()));
  const Permutation pos = inverse(perm);
  std::vector<int> lengths(perm.size());
  for (std::size_t i = 0; i < perm.size(); ++i) {
    int first = static_cast<int>(i);
    for (const int w : graph.neighbours(perm[i])) first = std::min(first, pos[w]);
    lengths[i] = static_cast<int>(i) - first;
  }
  return lengths;
}

/// The node of smallest degree among `nodes`, ties by smallest index.
int min_degree_node(const UnknownGraph& graph, std::span<const int> nodes) {
  int best = nodes.front();
  for (const int v : nodes)
    if (graph.degree(v) < graph.degree(best) || (graph.degree(v) == graph.degree(best) && v < best))
      best = v;
  return best;
}

/// The level structure rooted at `root`: level 0 = {root}, level k+1 = the unvisited
/// neighbours of level k. Only the number of levels and the last level are needed.
struct LevelStructure {
  int levels = 0;
  std::vector<int> last;
};

LevelStructure rooted_level_structure(const UnknownGraph& graph, int root) {
  std::vector<bool> seen(static_cast<std::size_t>(graph.size()), false);
  std::vector<int> level{root};
  seen[root] = true;
  LevelStructure result;
  while (!level.empty()) {
    ++result.levels;
    std::vector<int> next;
    for (const int v : level)
      for (const int w : graph.neighbours(v))
        if (!seen[w]) {
          seen[w] = true;
          next.push_back(w);
        }
    if (next.empty()) result.last = std::move(level);
    level = std::move(next);
  }
  return result;
}

/// Reverses each component's block of `order` in place (the blocks are contiguous, in the
/// order of `components`).
void reverse_within_components(Permutation& order,
                               const std::vector<std::vector<int>>& components) {
  auto block = order.begin();
  for (const auto& component : components) {
    std::reverse(block, block + static_cast<long>(component.size()));
    block += static_cast<long>(component.size());
  }
}

/// Distances (number of edges) from `root` to every node of its component; -1 elsewhere.
std::vector<int> distances_from(const UnknownGraph& graph, int root) {
  std::vector<int> distance(static_cast<std::size_t>(graph.size()), -1);
  std::vector<int> queue{root};
  distance[root] = 0;
  for (std::size_t head = 0; head < queue.size(); ++head)
    for (const int w : graph.neighbours(queue[head]))
      if (distance[w] < 0) {
        distance[w] = distance[queue[head]] + 1;
        queue.push_back(w);
      }
  return distance;
}

/// A binary min-heap of nodes 0..size-1, each held at most once with its own key, that can
/// change a node's key or take it out wherever it sits: it never holds more than the candidates
/// of the moment, where a heap of every key ever pushed grows with the edges.
template <class Key>
class IndexedMinHeap {
 public:
  explicit IndexedMinHeap(int size)
      : key_(static_cast<std::size_t>(size)), position_(static_cast<std::size_t>(size), -1) {}

  [[nodiscard]] bool empty() const { return heap_.empty(); }
  /// The node of the smallest key; the heap must not be empty.
  [[nodiscard]] int top() const { return heap_.front(); }

  /// Puts `node` in with `key`, or gives it `key` if it is in already.
  void set(int node, const Key& key) {
    key_[node] = key;
    if (position_[node] < 0) {
      position_[node] = static_cast<int>(heap_.size());
      heap_.push_back(node);
    }
    sift_down(sift_up(position_[node]));
  }
  /// Takes `node` out; nothing when it is not in.
  void remove(int node) {
    const int at = position_[node];
    if (at < 0) return;
    position_[node] = -1;
    const int last = heap_.back();
    heap_.pop_back();
    if (last == node) return;
    place(at, last);
    sift_down(sift_up(at));
  }

 private:
  std::vector<Key> key_;
  std::vector<int> position_;  ///< index in heap_, or -1
  std::vector<int> heap_;

  [[nodiscard]] bool less(int a, int b) const { return key_[heap_[a]] < key_[heap_[b]]; }
  void place(int at, int node) {
    heap_[at] = node;
    position_[node] = at;
  }
  void swap_entries(int a, int b) {
    const int node_a = heap_[a];
    place(a, heap_[b]);
    place(b, node_a);
  }
  int sift_up(int at) {
    while (at > 0 && less(at, (at - 1) / 2)) {
      swap_entries(at, (at - 1) / 2);
      at = (at - 1) / 2;
    }
    return at;
  }
  void sift_down(int at) {
    const int size = static_cast<int>(heap_.size());
    while (true) {
      int smallest = at;
      for (const int child : {2 * at + 1, 2 * at + 2})
        if (child < size && less(child, smallest)) smallest = child;
      if (smallest == at) return;
      swap_entries(at, smallest);
      at = smallest;
    }
  }
};

/// The greedy front minimisation of banker_ordering for one component, appended to `order`.
/// The state is shared across components (they touch no common node).
class FrontNumbering {
 public:
  /// \param border true: candidates are the front and the outside nodes bordering it; false:
  /// the front alone.
  FrontNumbering(const UnknownGraph& graph, bool border)
      : graph_(graph),
        border_(border),
        state_(static_cast<std::size_t>(graph.size()), kOutside),
        outside_(static_cast<std::size_t>(graph.size()), 0),
        front_neighbours_(static_cast<std::size_t>(graph.size()), 0),
        distance_(static_cast<std::size_t>(graph.size()), 0),
        candidates_(graph.size()) {
    for (int v = 0; v < graph.size(); ++v) outside_[v] = graph.degree(v);
  }

  void number_component(int start, Permutation& order) {
    const std::vector<int> distance = distances_from(graph_, start);
    for (std::size_t v = 0; v < distance.size(); ++v)
      if (distance[v] >= 0) distance_[v] = distance[v];
    number(start, order);
    while (!candidates_.empty()) number(candidates_.top(), order);
  }

 private:
  enum State : unsigned char { kOutside, kFront, kNumbered };
  /// (growth of the front, outside (1) before front (0), distance, degree, node), see
  /// banker_ordering: smallest first. Packed into two words, every part non-negative (growth
  /// >= -1 is stored + 1), so that the heap compares two integers, not five: first = growth + 1
  /// in the high 32 bits, the outside flag in bit 31, the distance below; second = degree in
  /// the high 32 bits, the node below.
  using Key = std::pair<std::uint64_t, std::uint64_t>;

  [[nodiscard]] bool candidate(int v) const {
    return state_[v] == kFront || (border_ && state_[v] == kOutside && front_neighbours_[v] > 0);
  }
  [[nodiscard]] Key key(int v) const {
    const int in_front = state_[v] == kFront ? 1 : 0;
    const auto growth_plus_one = static_cast<std::uint64_t>(outside_[v] - in_front + 1);
    return {growth_plus_one << 32U | static_cast<std::uint64_t>(1 - in_front) << 31U |
                static_cast<std::uint64_t>(distance_[v]),
            static_cast<std::uint64_t>(graph_.degree(v)) << 32U | static_cast<std::uint64_t>(v)};
  }
  /// After a change of v's state or counts: v is among the candidates with its current key, or
  /// not among them.
  void refresh(int v) {
    if (candidate(v))
      candidates_.set(v, key(v));
    else
      candidates_.remove(v);
  }

  void number(int v, Permutation& order) {
    const State before = state_[v];
    state_[v] = kNumbered;
    candidates_.remove(v);
    order.push_back(v);
    for (const int w : graph_.neighbours(v)) {
      if (state_[w] == kNumbered) continue;
      if (before == kOutside) {
        --outside_[w];
        refresh(w);
      } else if (--front_neighbours_[w] == 0 && state_[w] == kOutside) {
        // A front node leaving changes no key (front_neighbours_ is not part of it), only, here,
        // a border node's candidacy.
        refresh(w);
      }
    }
    for (const int w : graph_.neighbours(v))
      if (state_[w] == kOutside) enter_front(w);
  }

  /// `u` joins the front: it is no longer outside for its neighbours, and they border it.
  void enter_front(int u) {
    state_[u] = kFront;
    for (const int w : graph_.neighbours(u)) {
      if (state_[w] == kNumbered) continue;
      --outside_[w];
      ++front_neighbours_[w];
      refresh(w);
    }
    refresh(u);
  }

  const UnknownGraph& graph_;
  bool border_;
  std::vector<State> state_;
  std::vector<int> outside_;           ///< neighbours in state kOutside
  std::vector<int> front_neighbours_;  ///< neighbours in state kFront
  std::vector<int> distance_;          ///< from the component's start node
  IndexedMinHeap<Key> candidates_;
};

}  // namespace

std::int64_t profile(const UnknownGraph& graph, std::span<const int> perm) {
  const std::vector<int> lengths = row_lengths(graph, perm);
  return std::accumulate(lengths.begin(), lengths.end(), std::int64_t{0});
}

int half_bandwidth(const UnknownGraph& graph, std::span<const int> perm) {
  const std::vector<int> lengths = row_lengths(graph, perm);
  return lengths.empty() ? 0 : *std::max_element(lengths.begin(), lengths.end());
}

std::int64_t lower_nonzeros(const UnknownGraph& graph) {
  return graph.size() + graph.edge_count();
}

int pseudo_peripheral_node(const UnknownGraph& graph, std::span<const int> component) {
  if (component.empty()) throw std::invalid_argument("pseudo_peripheral_node: empty component");
  for (const int v : component)
    if (v < 0 || v >= graph.size())
      throw std::invalid_argument("pseudo_peripheral_node: node " + std::to_string(v) +
                                  " outside the graph of " + std::to_string(graph.size()));
  int root = min_degree_node(graph, component);
  LevelStructure structure = rooted_level_structure(graph, root);
  while (true) {
    const int candidate = min_degree_node(graph, structure.last);
    LevelStructure next = rooted_level_structure(graph, candidate);
    if (next.levels <= structure.levels) return root;
    root = candidate;
    structure = std::move(next);
  }
}

namespace {

Permutation greedy_front_numbering(const UnknownGraph& graph,
                                   const std::vector<std::vector<int>>& components,
                                   const std::vector<int>& starts, bool border) {
  Permutation order;
  order.reserve(static_cast<std::size_t>(graph.size()));
  FrontNumbering numbering(graph, border);
  for (std::size_t c = 0; c < components.size(); ++c) numbering.number_component(starts[c], order);
  return order;
}

}  // namespace

Permutation banker_ordering(const UnknownGraph& graph) {
  const auto components = graph.components();
  std::vector<int> starts;
  for (const auto& component : components)
    starts.push_back(pseudo_peripheral_node(graph, component));
  Permutation bordered = greedy_front_numbering(graph, components, starts, true);
  Permutation front_only = greedy_front_numbering(graph, components, starts, false);
  return profile(graph, front_only) < profile(graph, bordered) ? front_only : bordered;
}

Permutation reverse_cuthill_mckee_ordering(const UnknownGraph& graph) {
  using BoostGraph =
      boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS,
                            boost::property<boost::vertex_color_t, boost::default_color_type>>;
  const int n = graph.size();
  BoostGraph boost_graph(static_cast<std::size_t>(n));
  for (int v = 0; v < n; ++v)
    for (const int w : graph.neighbours(v))
      if (v < w)
        boost::add_edge(static_cast<std::size_t>(v), static_cast<std::size_t>(w), boost_graph);

  // Boost sorts each node's newly reached neighbours with std::sort by this "degree", which is
  // not stable; degree * n + index makes the order total: by degree, then smallest index.
  std::vector<std::int64_t> sort_key(static_cast<std::size_t>(n));
  for (int v = 0; v < n; ++v) sort_key[v] = std::int64_t{graph.degree(v)} * n + v;
  const auto degree_map =
      boost::make_iterator_property_map(sort_key.begin(), get(boost::vertex_index, boost_graph));

  const auto components = graph.components();
  std::deque<std::size_t> starts;
  for (const auto& component : components)
    starts.push_back(static_cast<std::size_t>(pseudo_peripheral_node(graph, component)));

  std::vector<std::size_t> visited;
  visited.reserve(static_cast<std::size_t>(n));
  boost::cuthill_mckee_ordering(boost_graph, starts, std::back_inserter(visited),
                                get(boost::vertex_color, boost_graph), degree_map);
  Permutation order(visited.begin(), visited.end());
  reverse_within_components(order, components);
  return order;
}

}  // namespace inertc
