#include <algorithm>
#include <bit>
#include <catch2/catch.hpp>
#include <chrono>
#include <cstdint>
#include <iostream>
#include <limits>
#include <random>
#include <tuple>
#include <vector>

#include "inertc/deck/allocation.hpp"
#include "inertc/solve/profile_ordering.hpp"
#include "inertc/solve/unknown_graph.hpp"
#include "support/arizona_unknowns.hpp"

using namespace inertc;

namespace {

UnknownGraph path_graph(int n) {
  std::vector<std::vector<int>> edges;
  for (int v = 0; v + 1 < n; ++v) edges.push_back({v, v + 1});
  return UnknownGraph(n, edges);
}

/// Centre 0, leaves 1..n-1.
UnknownGraph star_graph(int n) {
  std::vector<std::vector<int>> edges;
  for (int v = 1; v < n; ++v) edges.push_back({0, v});
  return UnknownGraph(n, edges);
}

/// rows x columns grid, node (r, c) = columns * r + c, 4-neighbour.
UnknownGraph grid_graph(int rows, int columns) {
  std::vector<std::vector<int>> edges;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < columns; ++c) {
      const int v = columns * r + c;
      if (c + 1 < columns) edges.push_back({v, v + 1});
      if (r + 1 < rows) edges.push_back({v, v + columns});
    }
  return UnknownGraph(rows * columns, edges);
}

/// The minimum profile over all n! orderings, by a second method: profile = sum over k of the
/// size of the front (unnumbered nodes adjacent to numbered ones) after k+1 nodes are numbered
/// (row i contributes i - f_i = the number of steps k, f_i <= k < i, during which it is in the
/// front), so min profile = min over chains of subsets S_1 < S_2 < ... of sum |front(S)|, a
/// dynamic programme over the 2^n subsets. Only for small n.
std::int64_t minimum_profile(const UnknownGraph& graph) {
  const int n = graph.size();
  const std::uint32_t full = (std::uint32_t{1} << n) - 1;
  std::vector<std::uint32_t> adjacent(static_cast<std::size_t>(n), 0);
  for (int v = 0; v < n; ++v)
    for (const int w : graph.neighbours(v)) adjacent[v] |= std::uint32_t{1} << w;
  std::vector<std::int64_t> best(std::size_t{full} + 1, std::numeric_limits<std::int64_t>::max());
  best[0] = 0;
  for (std::uint32_t set = 1; set <= full; ++set) {
    std::uint32_t reach = 0;
    for (int v = 0; v < n; ++v)
      if (set >> v & 1) reach |= adjacent[v];
    const int front = std::popcount(reach & ~set);
    for (int v = 0; v < n; ++v)
      if (set >> v & 1) best[set] = std::min(best[set], best[set & ~(std::uint32_t{1} << v)]);
    best[set] += front;
  }
  return best[full];
}

std::vector<int> reversed(std::vector<int> perm) {
  std::reverse(perm.begin(), perm.end());
  return perm;
}

}  // namespace

TEST_CASE("UnknownGraph from observations: every pair of one observation, sorted, no loops",
          "[ordering]") {
  const UnknownGraph g(5, {{3, 1, 3}, {0, 1}, {4}});
  REQUIRE(g.size() == 5);
  CHECK(std::vector<int>(g.neighbours(1).begin(), g.neighbours(1).end()) == std::vector<int>{0, 3});
  CHECK(std::vector<int>(g.neighbours(3).begin(), g.neighbours(3).end()) == std::vector<int>{1});
  CHECK(g.degree(4) == 0);
  CHECK(g.degree(2) == 0);
  CHECK(g.edge_count() == 2);
  CHECK(g.components() == std::vector<std::vector<int>>{{0, 1, 3}, {2}, {4}});
  CHECK_THROWS_AS(UnknownGraph(3, {{0, 3}}), std::invalid_argument);
  CHECK_THROWS_AS(UnknownGraph(3, {{-1}}), std::invalid_argument);
}

TEST_CASE("UnknownGraph from a sparse pattern: either triangle, stored zeros count", "[ordering]") {
  Eigen::SparseMatrix<double> upper(4, 4);
  std::vector<Eigen::Triplet<double>> t{{0, 0, 1.0}, {0, 2, 0.0}, {1, 3, 2.0}, {2, 3, 1.0}};
  upper.setFromTriplets(t.begin(), t.end());
  Eigen::SparseMatrix<double> lower = upper.transpose();
  for (const auto& m : {upper, lower}) {
    const UnknownGraph g(m);
    REQUIRE(g.size() == 4);
    CHECK(g.edge_count() == 3);
    CHECK(std::vector<int>(g.neighbours(3).begin(), g.neighbours(3).end()) ==
          std::vector<int>{1, 2});
    CHECK(std::vector<int>(g.neighbours(0).begin(), g.neighbours(0).end()) == std::vector<int>{2});
  }
  CHECK_THROWS_AS(UnknownGraph(Eigen::SparseMatrix<double>(2, 3)), std::invalid_argument);

  // The same upper triangle as bare compressed columns: column 0 {0}, 1 {}, 2 {0}, 3 {1, 2}.
  const std::vector<int> starts{0, 1, 1, 2, 4};
  const std::vector<int> rows{0, 0, 1, 2};
  const UnknownGraph g = UnknownGraph::from_compressed_columns(4, starts, rows);
  CHECK(g.edge_count() == 3);
  CHECK(std::vector<int>(g.neighbours(3).begin(), g.neighbours(3).end()) == std::vector<int>{1, 2});
  CHECK(UnknownGraph::from_compressed_columns(0, std::vector<int>{0}, {}).size() == 0);
  CHECK_THROWS_AS(UnknownGraph::from_compressed_columns(4, std::vector<int>{0, 1, 1, 2}, rows),
                  std::invalid_argument);
  CHECK_THROWS_AS(UnknownGraph::from_compressed_columns(4, std::vector<int>{0, 2, 1, 2, 4}, rows),
                  std::invalid_argument);
  CHECK_THROWS_AS(UnknownGraph::from_compressed_columns(4, starts, std::vector<int>{0, 0, 1, 4}),
                  std::invalid_argument);
  // Both triangles of the same matrix, rows out of order and one entry repeated: the same
  // graph, each list sorted and without repeats (edges 0-2, 1-3, 2-3 by hand).
  const std::vector<int> both_starts{0, 2, 3, 6, 9};
  const std::vector<int> both_rows{2, 0, 3, 3, 0, 2, 2, 1, 2};
  const UnknownGraph both = UnknownGraph::from_compressed_columns(4, both_starts, both_rows);
  CHECK(both.edge_count() == 3);
  for (int v = 0; v < 4; ++v)
    CHECK(std::vector<int>(both.neighbours(v).begin(), both.neighbours(v).end()) ==
          std::vector<int>(g.neighbours(v).begin(), g.neighbours(v).end()));
}

TEST_CASE("Permutation helpers", "[ordering]") {
  CHECK(is_permutation(std::vector<int>{2, 0, 1}));
  CHECK(is_permutation(std::vector<int>{}));
  CHECK_FALSE(is_permutation(std::vector<int>{0, 0}));
  CHECK_FALSE(is_permutation(std::vector<int>{1, 2}));
  CHECK_FALSE(is_permutation(std::vector<int>{-1, 0}));
  // perm = [2, 0, 1]: unknown 2 is numbered 0th, 0 is 1st, 1 is 2nd -> pos = [1, 2, 0].
  CHECK(inverse(std::vector<int>{2, 0, 1}) == std::vector<int>{1, 2, 0});
  CHECK_THROWS_AS(inverse(std::vector<int>{1, 1}), std::invalid_argument);
  CHECK(natural_ordering(3) == std::vector<int>{0, 1, 2});
  CHECK(natural_ordering(0).empty());
  CHECK_THROWS_AS(natural_ordering(-1), std::invalid_argument);
  CHECK_THROWS_AS(profile(path_graph(3), std::vector<int>{0, 1}), std::invalid_argument);
  CHECK_THROWS_AS(half_bandwidth(path_graph(2), std::vector<int>{1, 1}), std::invalid_argument);
}

namespace {

/// Banker's rules applied literally, by rescanning every node at every step (a second
/// implementation of the documented rules, O(n^2 deg)).
std::vector<int> naive_numbering(const UnknownGraph& g, bool border) {
  const int n = g.size();
  std::vector<int> order;
  std::vector<bool> numbered(static_cast<std::size_t>(n), false);
  auto in_front = [&](int v) {
    if (numbered[v]) return false;
    for (const int w : g.neighbours(v))
      if (numbered[w]) return true;
    return false;
  };
  auto outside = [&](int v) { return !numbered[v] && !in_front(v); };
  for (const auto& component : g.components()) {
    const int start = pseudo_peripheral_node(g, component);
    // Distances from the start by breadth-first search.
    std::vector<int> distance(static_cast<std::size_t>(n), -1);
    std::vector<int> queue{start};
    distance[start] = 0;
    for (std::size_t h = 0; h < queue.size(); ++h)
      for (const int w : g.neighbours(queue[h]))
        if (distance[w] < 0) {
          distance[w] = distance[queue[h]] + 1;
          queue.push_back(w);
        }
    int next = start;
    while (next >= 0) {
      numbered[next] = true;
      order.push_back(next);
      next = -1;
      std::tuple<int, int, int, int> best{};
      for (const int c : component) {
        bool is_candidate = in_front(c);
        if (border && !is_candidate && outside(c))
          for (const int w : g.neighbours(c)) is_candidate = is_candidate || in_front(w);
        if (!is_candidate) continue;
        int loan = 0;
        for (const int w : g.neighbours(c))
          if (outside(w)) ++loan;
        const std::tuple<int, int, int, int> key{loan - (in_front(c) ? 1 : 0), in_front(c) ? 0 : 1,
                                                 distance[c], g.degree(c)};
        if (next < 0 || key < best) {
          next = c;  // components are sorted, so the first of equal keys has the smallest index
          best = key;
        }
      }
    }
  }
  return order;
}

/// The documented choice between the two numberings: the front-only one only when its
/// profile is smaller.
std::vector<int> naive_banker(const UnknownGraph& g) {
  const std::vector<int> bordered = naive_numbering(g, true);
  const std::vector<int> front_only = naive_numbering(g, false);
  return profile(g, front_only) < profile(g, bordered) ? front_only : bordered;
}

/// Reproducible pseudo-random graph (std::mt19937's sequence is fixed by the standard).
UnknownGraph random_graph(int n, int edges, unsigned seed) {
  std::mt19937 generator(seed);
  std::vector<std::vector<int>> pairs;
  for (int e = 0; e < edges; ++e)
    pairs.push_back({static_cast<int>(generator() % static_cast<unsigned>(n)),
                     static_cast<int>(generator() % static_cast<unsigned>(n))});
  return UnknownGraph(n, pairs);
}

}  // namespace

TEST_CASE("Profile and half-bandwidth of a path (n = 5) by hand", "[ordering]") {
  // 0-1-2-3-4. Natural order: every row i >= 1 starts at column i-1: profile 4 = n-1 (each
  // row of a connected graph but the first has i - f_i >= 1, so n-1 is the optimum), bandwidth 1.
  const UnknownGraph g = path_graph(5);
  CHECK(profile(g, natural_ordering(5)) == 4);
  CHECK(half_bandwidth(g, natural_ordering(5)) == 1);
  CHECK(lower_nonzeros(g) == 9);
  // perm [0, 2, 4, 1, 3]: pos = [0, 3, 1, 4, 2]. Rows: 0: 0; 1 (node 2, neighbours at 3, 4): 0;
  // 2 (node 4, neighbour at 4): 0; 3 (node 1, neighbours at 0, 1): 3; 4 (node 3, at 1, 2): 3.
  const std::vector<int> bad{0, 2, 4, 1, 3};
  CHECK(profile(g, bad) == 6);
  CHECK(half_bandwidth(g, bad) == 3);
  // Start node: 0 (smallest index of minimum degree 1); the structure rooted at 4 has the same
  // 5 levels, so 0 stays. Banker numbers along the front {k+1}: the natural order. Boost's CM
  // from 0 is the natural order too, reversed for RCM.
  CHECK(pseudo_peripheral_node(g, g.components().front()) == 0);
  CHECK(banker_ordering(g) == std::vector<int>{0, 1, 2, 3, 4});
  CHECK(reverse_cuthill_mckee_ordering(g) == std::vector<int>{4, 3, 2, 1, 0});
  CHECK(profile(g, banker_ordering(g)) == 4);
  CHECK(profile(g, reverse_cuthill_mckee_ordering(g)) == 4);
  CHECK(minimum_profile(g) == 4);
}

TEST_CASE("Profile of a star (centre 0, leaves 1..5) by hand", "[ordering]") {
  const UnknownGraph g = star_graph(6);
  // Centre last: the leaves' rows hold only their diagonal, the centre's row is full (5):
  // profile 5 = n-1, the optimum. Centre first: leaf row k starts at column 0, 1+2+3+4+5 = 15
  // = n(n-1)/2, a full triangle, the worst any ordering can do.
  CHECK(profile(g, std::vector<int>{1, 2, 3, 4, 5, 0}) == 5);
  CHECK(half_bandwidth(g, std::vector<int>{1, 2, 3, 4, 5, 0}) == 5);
  CHECK(profile(g, natural_ordering(6)) == 15);
  CHECK(minimum_profile(g) == 5);
  // Start: leaf 1 (3 levels; the leaf 2 at the end of its structure also has 3 levels).
  CHECK(pseudo_peripheral_node(g, g.components().front()) == 1);
  // Banker: 1; front {0} (net loan 4 - 1 = 3); the leaves 2..5 border the front and bring
  // nothing in (net loan 0): they go first, by index, until with 1..4 numbered the centre's
  // net loan is 1 - 1 = 0 too and, in the front, it beats leaf 5. Rows 0..3 hold only their
  // diagonal, the centre's row 4 reaches back to column 0, leaf 5's to the centre: profile
  // 4 + 1 = 5, the optimum.
  CHECK(banker_ordering(g) == std::vector<int>{1, 2, 3, 4, 0, 5});
  CHECK(profile(g, banker_ordering(g)) == 5);
  CHECK(half_bandwidth(g, banker_ordering(g)) == 4);
  // CM from 1: 1, 0, then 0's new neighbours by degree and index: 2 3 4 5. Reversed, the
  // centre is next to last: rows 0..3 leaves (0), row 4 the centre (4), row 5 leaf 1 (1).
  CHECK(reverse_cuthill_mckee_ordering(g) == std::vector<int>{5, 4, 3, 2, 0, 1});
  CHECK(profile(g, reverse_cuthill_mckee_ordering(g)) == 5);
}

TEST_CASE("Profiles on a 3 x 4 grid by hand", "[ordering]") {
  //   0  1  2  3       node (r, c) = 4r + c; degrees: corners 2, 5 and 6 four, the rest 3
  //   4  5  6  7
  //   8  9 10 11
  const UnknownGraph g = grid_graph(3, 4);
  // Natural (row by row): row 0 contributes 0+1+1+1; every node of rows 1 and 2 starts at the
  // node above, 4 columns back: 3 + 8 * 4 = 35, bandwidth 4.
  CHECK(profile(g, natural_ordering(12)) == 35);
  CHECK(half_bandwidth(g, natural_ordering(12)) == 4);
  // Column by column (along the short side): 0+1+1 for the first column, 3 for every other
  // node: 2 + 9 * 3 = 29, bandwidth 3.
  const std::vector<int> by_columns{0, 4, 8, 1, 5, 9, 2, 6, 10, 3, 7, 11};
  CHECK(profile(g, by_columns) == 29);
  CHECK(half_bandwidth(g, by_columns) == 3);
  // Start: 0 (6 levels; 11, at the end, also 6).
  CHECK(pseudo_peripheral_node(g, g.components().front()) == 0);
  // Banker by hand. After each step: the front, and the net loans of the candidates (front
  // nodes, then in brackets outside nodes bordering the front); distances d from node 0 are
  // r + c:
  //  0: {1:1, 4:1} [2:2, 5:2, 8:1]           -> 1 (front before outside; d, degree tie; index)
  //  1: {4:0, 2:1, 5:1} [3:1, 6:2, 8:1, 9:2] -> 4
  //  4: {2:1, 5:1, 8:0} [...]                -> 8
  //  8: {2:1, 5:0, 9:0} [...]                -> 5 (d 2 < 3)
  //  5: {2:0, 9:0, 6:1} [3:1, 7:2, 10:1]     -> 2 (d 2 < 3)
  //  2: {9:0, 6:1, 3:0} [...]                -> 3 (d 3 as 9, degree 2 < 3)
  //  3: {9:0, 6:0, 7:0} [...]                -> 9 (d 3 as 6, degree 3 < 4)
  //  9: {6:-1, 7:0, 10:0} [11:1]             -> 6
  //  6: {7:0, 10:0} [11:0]                   -> 7 (front first; d 4, degree 3 tie; index)
  //  7: {10:-1, 11:-1}                       -> 10 (d 4 < 5), then 11
  // Profile = sum of the front sizes after each step = 2+3+3+3+3+3+3+3+2+2+1 = 28; row by row:
  // 0 1 2 1 3 4 1 4 4 3 3 2: bandwidth 4.
  const std::vector<int> banker{0, 1, 4, 8, 5, 2, 3, 9, 6, 7, 10, 11};
  CHECK(banker_ordering(g) == banker);
  CHECK(profile(g, banker) == 28);
  CHECK(half_bandwidth(g, banker) == 4);
  // CM from 0 by hand (new neighbours by degree, then index): 0 | 1 4 | 2 5 | 8 | 3 6 | 9 | 7 |
  // 10 | 11, reversed. Row by row 0 1 2 2 3 3 3 4 4 3 3 2: profile 30, bandwidth 4.
  const std::vector<int> rcm{11, 10, 7, 9, 6, 3, 8, 5, 2, 4, 1, 0};
  CHECK(reverse_cuthill_mckee_ordering(g) == rcm);
  CHECK(profile(g, rcm) == 30);
  CHECK(half_bandwidth(g, rcm) == 4);
  // Banker is no worse than RCM here, and the exhaustive minimum shows it is optimal.
  CHECK(profile(g, banker) <= profile(g, rcm));
  CHECK(minimum_profile(g) == 28);
}

TEST_CASE("Two components are ordered one after the other", "[ordering]") {
  // Path 0-2-4 and triangle 1-3-5. Natural: rows 1: 0, 2: 2, 3: 2, 4: 2, 5: 4 -> 10.
  const UnknownGraph g(6, {{0, 2}, {2, 4}, {1, 3}, {3, 5}, {1, 5}});
  REQUIRE(g.components() == std::vector<std::vector<int>>{{0, 2, 4}, {1, 3, 5}});
  CHECK(profile(g, natural_ordering(6)) == 10);
  CHECK(half_bandwidth(g, natural_ordering(6)) == 4);
  // Each block alone: the path 1+1, the triangle 0+1+2; no row reaches into the other block.
  CHECK(banker_ordering(g) == std::vector<int>{0, 2, 4, 1, 3, 5});
  CHECK(reverse_cuthill_mckee_ordering(g) == std::vector<int>{4, 2, 0, 5, 3, 1});
  for (const auto& perm : {banker_ordering(g), reverse_cuthill_mckee_ordering(g)}) {
    CHECK(is_permutation(perm));
    CHECK(profile(g, perm) == 5);
    CHECK(half_bandwidth(g, perm) == 2);
  }
  CHECK(minimum_profile(g) == 5);
}

TEST_CASE("An isolated node and the empty graph", "[ordering]") {
  const UnknownGraph single(1, {});
  CHECK(banker_ordering(single) == std::vector<int>{0});
  CHECK(reverse_cuthill_mckee_ordering(single) == std::vector<int>{0});
  CHECK(pseudo_peripheral_node(single, std::vector<int>{0}) == 0);
  CHECK(profile(single, std::vector<int>{0}) == 0);
  CHECK(half_bandwidth(single, std::vector<int>{0}) == 0);
  CHECK(lower_nonzeros(single) == 1);

  // Node 0 isolated before the path 1-2-3: its own block, first.
  const UnknownGraph g(4, {{1, 2}, {2, 3}});
  CHECK(banker_ordering(g) == std::vector<int>{0, 1, 2, 3});
  CHECK(reverse_cuthill_mckee_ordering(g) == std::vector<int>{0, 3, 2, 1});
  CHECK(profile(g, banker_ordering(g)) == 2);

  for (const UnknownGraph& empty : {UnknownGraph(), UnknownGraph(0, {})}) {
    CHECK(empty.size() == 0);
    CHECK(empty.components().empty());
    CHECK(banker_ordering(empty).empty());
    CHECK(reverse_cuthill_mckee_ordering(empty).empty());
    CHECK(natural_ordering(0).empty());
    CHECK(profile(empty, std::vector<int>{}) == 0);
    CHECK(half_bandwidth(empty, std::vector<int>{}) == 0);
    CHECK(lower_nonzeros(empty) == 0);
  }
  CHECK_THROWS_AS(pseudo_peripheral_node(single, std::vector<int>{}), std::invalid_argument);
  CHECK_THROWS_AS(pseudo_peripheral_node(single, std::vector<int>{1}), std::invalid_argument);
}

TEST_CASE("Pseudo-peripheral node moves off a central start", "[ordering]") {
  // Path 1-2-3-4-5 with 0 hanging from 3. Start 0 (degree 1, smallest index): levels
  // {0} {3} {2,4} {1,5}, eccentricity 3. Last level: 1 and 5 have degree 1 -> 1: levels
  // {1} {2} {3} {0,4} {5}, eccentricity 4 > 3 -> root 1. Last level {5}: eccentricity 4, not
  // more -> 1, an end of a diameter.
  const UnknownGraph g(6, {{0, 3}, {1, 2}, {2, 3}, {3, 4}, {4, 5}});
  CHECK(pseudo_peripheral_node(g, g.components().front()) == 1);
}

TEST_CASE("Banker's rules: the fast implementation equals a literal one on random graphs",
          "[ordering]") {
  for (unsigned seed = 1; seed <= 40; ++seed) {
    const int n = 5 + static_cast<int>(seed % 30);
    const UnknownGraph g = random_graph(n, static_cast<int>(seed % 3 + 1) * n / 2, seed);
    INFO("seed " << seed);
    CHECK(banker_ordering(g) == naive_banker(g));
    CHECK(is_permutation(reverse_cuthill_mckee_ordering(g)));
  }
}

TEST_CASE("Every method keeps profile at or above the exhaustive minimum", "[ordering]") {
  for (unsigned seed = 100; seed < 110; ++seed) {
    const UnknownGraph g = random_graph(12, 18, seed);
    const std::int64_t minimum = minimum_profile(g);
    INFO("seed " << seed);
    for (const auto& perm :
         {banker_ordering(g), reverse_cuthill_mckee_ordering(g), natural_ordering(12)}) {
      REQUIRE(is_permutation(perm));
      CHECK(profile(g, perm) >= minimum);
    }
  }
}

TEST_CASE("The graph of a normal matrix equals the graph of its observations", "[ordering]") {
  // N = A'A for observations involving {0,1,4}, {2,3}, {3,4}: the pattern of N is the union of
  // the observations' cliques.
  const std::vector<std::vector<int>> rows{{0, 1, 4}, {2, 3}, {3, 4}};
  std::vector<Eigen::Triplet<double>> t;
  for (int r = 0; r < 3; ++r)
    for (const int u : rows[r]) t.emplace_back(r, u, 1.0 + u);
  Eigen::SparseMatrix<double> a(3, 5);
  a.setFromTriplets(t.begin(), t.end());
  const Eigen::SparseMatrix<double> n = a.transpose() * a;
  const UnknownGraph from_matrix(n);
  const UnknownGraph from_rows(5, rows);
  REQUIRE(from_matrix.size() == 5);
  for (int v = 0; v < 5; ++v)
    CHECK(std::vector<int>(from_matrix.neighbours(v).begin(), from_matrix.neighbours(v).end()) ==
          std::vector<int>(from_rows.neighbours(v).begin(), from_rows.neighbours(v).end()));
  CHECK(from_matrix.edge_count() == 5);  // 0-1 0-4 1-4 2-3 3-4
}

TEST_CASE("Arizona-like adjustment: Banker no worse than RCM, below natural", "[ordering]") {
  using test::RowShape;
  const auto aaa =
      test::arizona_unknowns(*SchemeCode::parse("AAA"), RowShape::AllCoordinatesAllParameters);
  const UnknownGraph g = aaa.graph();
  // 24 stations x 3 + 36 legs x 9 parameters.
  REQUIRE(g.size() == 72 + 324);
  // Edges by hand: 24 x 3 within a station; 23 station pairs along the L x 9; every leg's 9
  // parameters with the coordinates of its arm (20 east-west legs x 39 x 9, 16 north-south
  // legs x 36 x 9); 36 cliques of 9 parameters (36 edges each): 72 + 207 + 12204 + 1296.
  CHECK(g.edge_count() == 13779);
  CHECK(lower_nonzeros(g) == 396 + 13779);

  const auto dca =
      test::arizona_unknowns(*SchemeCode::parse("DCA"), RowShape::AllCoordinatesAllParameters);
  // S1, S4 per day (2 x 9), S2 S5 S7 S8 per direction-day (4 x 18), S3 S6 S9 per leg (3 x 36).
  REQUIRE(dca.size == 72 + 18 + 72 + 108);

  for (const auto& unknowns : {aaa, dca}) {
    const UnknownGraph graph = unknowns.graph();
    const auto banker = banker_ordering(graph);
    const auto rcm = reverse_cuthill_mckee_ordering(graph);
    REQUIRE(is_permutation(banker));
    REQUIRE(is_permutation(rcm));
    CHECK(profile(graph, banker) <= profile(graph, rcm));
    CHECK(profile(graph, banker) < profile(graph, natural_ordering(graph.size())));
    CHECK(profile(graph, banker) >= graph.edge_count());  // every edge lies inside the envelope
  }
}

TEST_CASE("Arizona-like adjustment with eq. 3.2 rows: Banker no worse than RCM, both below natural",
          "[ordering]") {
  // The parameters of eq. 3.2 rows are hubs adjacent to their whole arm: the case that made a
  // front-only Banker lose to RCM (profile_ordering.hpp).
  for (const char* code : {"AAA", "DCA"}) {
    const UnknownGraph g =
        test::arizona_unknowns(*SchemeCode::parse(code), test::RowShape::Equation32).graph();
    const std::int64_t natural = profile(g, natural_ordering(g.size()));
    INFO(code);
    CHECK(2 * profile(g, banker_ordering(g)) < natural);
    CHECK(2 * profile(g, reverse_cuthill_mckee_ordering(g)) < natural);
    CHECK(profile(g, banker_ordering(g)) <= profile(g, reverse_cuthill_mckee_ordering(g)));
  }
}

namespace {

/// A network of traverse lines over a rows x columns grid of stations: every grid row and
/// every grid column is a double run (two legs), each leg with its own nine parameters (AAA),
/// each observation between consecutive stations involving their 6 coordinates and the leg's
/// 9 parameters.
UnknownGraph line_grid_unknowns(int rows, int columns) {
  const int stations = rows * columns;
  int next_parameter = 3 * stations;
  std::vector<std::vector<int>> observations;
  auto traverse = [&](const std::vector<int>& line) {
    for (int leg = 0; leg < 2; ++leg) {
      const int first = next_parameter;
      next_parameter += 9;
      for (std::size_t r = 0; r + 1 < line.size(); ++r) {
        std::vector<int> row;
        for (const int s : {line[r], line[r + 1]})
          for (int c = 0; c < 3; ++c) row.push_back(3 * s + c);
        for (int p = 0; p < 9; ++p) row.push_back(first + p);
        observations.push_back(std::move(row));
      }
    }
  };
  for (int r = 0; r < rows; ++r) {
    std::vector<int> line;
    for (int c = 0; c < columns; ++c) line.push_back(columns * r + c);
    traverse(line);
  }
  for (int c = 0; c < columns; ++c) {
    std::vector<int> line;
    for (int r = 0; r < rows; ++r) line.push_back(columns * r + c);
    traverse(line);
  }
  return UnknownGraph(next_parameter, observations);
}

void print_statistics(const char* name, const UnknownGraph& g) {
  const auto natural = natural_ordering(g.size());
  const auto banker = banker_ordering(g);
  const auto rcm = reverse_cuthill_mckee_ordering(g);
  std::cout << name << ": n " << g.size() << ", lower non-zeros " << lower_nonzeros(g) << "\n";
  auto line = [&](const char* method, const std::vector<int>& perm) {
    std::cout << "  " << method << " profile " << profile(g, perm) << " half-bandwidth "
              << half_bandwidth(g, perm) << "\n";
  };
  line("NATURAL        ", natural);
  line("BANKER         ", banker);
  line("BANKER reversed", reversed(banker));
  line("RCM            ", rcm);
  line("CM (forward)   ", reversed(rcm));
}

template <typename F>
double seconds(F&& f) {
  const auto start = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

TEST_CASE("Profiles and timings of the orderings (measurement, prints)", "[.bench]") {
  using test::RowShape;
  for (const char* code : {"AAA", "DCA", "FFF", "BBB"}) {
    for (const auto shape : {RowShape::AllCoordinatesAllParameters, RowShape::Equation32}) {
      const auto g = test::arizona_unknowns(*SchemeCode::parse(code), shape).graph();
      const std::string name = std::string("Arizona ") + code +
                               (shape == RowShape::Equation32 ? " eq. 3.2 rows" : " full rows");
      print_statistics(name.c_str(), g);
    }
  }
  print_statistics("grid 3x4", grid_graph(3, 4));
  print_statistics("grid 10x10", grid_graph(10, 10));
  print_statistics("grid 7x30", grid_graph(7, 30));
  print_statistics("star 6", star_graph(6));
  print_statistics("lines 5x8", line_grid_unknowns(5, 8));

  UnknownGraph big;
  const double build = seconds([&] { big = line_grid_unknowns(50, 100); });
  std::cout << "line grid 50 x 100 stations: n " << big.size() << ", edges " << big.edge_count()
            << ", graph built in " << build << " s\n";
  std::vector<int> perm;
  const double t_banker = seconds([&] { perm = banker_ordering(big); });
  std::cout << "  BANKER " << t_banker << " s, profile " << profile(big, perm) << " half-bandwidth "
            << half_bandwidth(big, perm) << "; reversed " << profile(big, reversed(perm)) << "\n";
  const double t_rcm = seconds([&] { perm = reverse_cuthill_mckee_ordering(big); });
  std::cout << "  RCM    " << t_rcm << " s, profile " << profile(big, perm) << " half-bandwidth "
            << half_bandwidth(big, perm) << "; reversed " << profile(big, reversed(perm)) << "\n";
  perm = natural_ordering(big.size());
  std::int64_t p = 0;
  const double t_profile = seconds([&] { p = profile(big, perm); });
  std::cout << "  NATURAL profile " << p << " half-bandwidth " << half_bandwidth(big, perm)
            << " (profile computed in " << t_profile << " s)\n";
  const double t_pp = seconds([&] {
    const auto components = big.components();
    (void)pseudo_peripheral_node(big, components.front());
  });
  std::cout << "  components + pseudo-peripheral node " << t_pp << " s\n";
}
