#include "inertc/solve/unknown_graph.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace inertc {

// A counting sort of the edges by node, then each node's short list sorted and made unique in
// place: no list of pairs, no sort of all the edges (O(E log E), once the largest cost of
// ordering a small network). Walking a pattern column by column, a node receives its
// neighbours already in order when one triangle is stored.
template <class ForEachEdge>
void UnknownGraph::build(int size, ForEachEdge for_each_edge) {
  offsets_.assign(static_cast<std::size_t>(size) + 1, 0);
  for_each_edge([&](int a, int b) {
    ++offsets_[static_cast<std::size_t>(a) + 1];
    ++offsets_[static_cast<std::size_t>(b) + 1];
  });
  for (std::size_t v = 1; v < offsets_.size(); ++v) offsets_[v] += offsets_[v - 1];
  adjacency_.resize(static_cast<std::size_t>(offsets_.back()));
  std::vector<int> next(offsets_.begin(), offsets_.end() - 1);
  for_each_edge([&](int a, int b) {
    adjacency_[next[a]++] = b;
    adjacency_[next[b]++] = a;
  });
  sort_and_deduplicate();
}

void UnknownGraph::sort_and_deduplicate() {
  const int nodes = size();
  int kept = 0;
  for (int v = 0; v < nodes; ++v) {
    const auto first = adjacency_.begin() + offsets_[v];
    const auto last = adjacency_.begin() + offsets_[v + 1];
    if (!std::is_sorted(first, last)) std::sort(first, last);
    const auto unique_end = std::unique(first, last);
    offsets_[v] = kept;  // the list moves down over the duplicates removed before it
    for (auto it = first; it != unique_end; ++it) adjacency_[kept++] = *it;
  }
  offsets_[static_cast<std::size_t>(nodes)] = kept;
  adjacency_.resize(static_cast<std::size_t>(kept));
}

UnknownGraph::UnknownGraph(const Eigen::SparseMatrix<double>& pattern) {
  if (pattern.rows() != pattern.cols())
    throw std::invalid_argument("UnknownGraph: the sparsity pattern is " +
                                std::to_string(pattern.rows()) + " x " +
                                std::to_string(pattern.cols()) + ", not square");
  build(static_cast<int>(pattern.rows()), [&](auto add) {
    for (int column = 0; column < pattern.outerSize(); ++column)
      for (Eigen::SparseMatrix<double>::InnerIterator it(pattern, column); it; ++it)
        if (it.row() != column) add(static_cast<int>(it.row()), column);
  });
}

UnknownGraph::UnknownGraph(int size, const std::vector<std::vector<int>>& observations) {
  if (size < 0)
    throw std::invalid_argument("UnknownGraph: negative number of unknowns " +
                                std::to_string(size));
  for (std::size_t k = 0; k < observations.size(); ++k)
    for (const int u : observations[k])
      if (u < 0 || u >= size)
        throw std::invalid_argument("UnknownGraph: observation " + std::to_string(k) +
                                    " involves unknown " + std::to_string(u) + ", expected 0.." +
                                    std::to_string(size - 1));
  build(size, [&](auto add) {
    for (const auto& unknowns : observations)
      for (std::size_t a = 0; a < unknowns.size(); ++a)
        for (std::size_t b = a + 1; b < unknowns.size(); ++b)
          if (unknowns[a] != unknowns[b]) add(unknowns[a], unknowns[b]);
  });
}

UnknownGraph UnknownGraph::from_compressed_columns(int size, std::span<const int> column_starts,
                                                   std::span<const int> row_indices) {
  if (size < 0 || column_starts.size() != static_cast<std::size_t>(size) + 1 ||
      column_starts.front() != 0 ||
      static_cast<std::size_t>(column_starts.back()) != row_indices.size() ||
      !std::is_sorted(column_starts.begin(), column_starts.end()))
    throw std::invalid_argument("UnknownGraph: column starts are not " + std::to_string(size) +
                                " + 1 non-decreasing offsets from 0 to " +
                                std::to_string(row_indices.size()));
  for (int column = 0; column < size; ++column)
    for (int k = column_starts[column]; k < column_starts[column + 1]; ++k)
      if (row_indices[k] < 0 || row_indices[k] >= size)
        throw std::invalid_argument("UnknownGraph: row index " + std::to_string(row_indices[k]) +
                                    " in column " + std::to_string(column) + ", expected 0.." +
                                    std::to_string(size - 1));
  UnknownGraph graph;
  graph.build(size, [&](auto add) {
    for (int column = 0; column < size; ++column)
      for (int k = column_starts[column]; k < column_starts[column + 1]; ++k)
        if (row_indices[k] != column) add(row_indices[k], column);
  });
  return graph;
}

std::vector<std::vector<int>> UnknownGraph::components() const {
  std::vector<std::vector<int>> result;
  std::vector<bool> seen(static_cast<std::size_t>(size()), false);
  for (int start = 0; start < size(); ++start) {
    if (seen[start]) continue;
    std::vector<int> component{start};
    seen[start] = true;
    for (std::size_t head = 0; head < component.size(); ++head)
      for (const int w : neighbours(component[head]))
        if (!seen[w]) {
          seen[w] = true;
          component.push_back(w);
        }
    std::sort(component.begin(), component.end());
    result.push_back(std::move(component));
  }
  return result;
}

}  // namespace inertc
