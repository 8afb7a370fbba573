#include "inertc/unknown_graph.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace inertc {

// A counting sort by the first node, then each node's short list sorted and made unique in
// place. One sort of all the pairs, O(E log E), was the largest cost of ordering a small network.
UnknownGraph::UnknownGraph(FromPairs, int size, std::vector<std::pair<int, int>> directed_pairs) {
  offsets_.assign(static_cast<std::size_t>(size) + 1, 0);
  for (const auto& pair : directed_pairs) ++offsets_[static_cast<std::size_t>(pair.first) + 1];
  for (std::size_t v = 1; v < offsets_.size(); ++v) offsets_[v] += offsets_[v - 1];
  adjacency_.resize(directed_pairs.size());
  std::vector<int> next(offsets_.begin(), offsets_.end() - 1);
  for (const auto& [from, to] : directed_pairs) adjacency_[next[from]++] = to;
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

namespace {

std::vector<std::pair<int, int>> pairs_of_pattern(const Eigen::SparseMatrix<double>& pattern) {
  if (pattern.rows() != pattern.cols())
    throw std::invalid_argument("UnknownGraph: the sparsity pattern is " +
                                std::to_string(pattern.rows()) + " x " +
                                std::to_string(pattern.cols()) + ", not square");
  std::vector<std::pair<int, int>> pairs;
  for (int column = 0; column < pattern.outerSize(); ++column)
    for (Eigen::SparseMatrix<double>::InnerIterator it(pattern, column); it; ++it) {
      const int row = static_cast<int>(it.row());
      if (row == column) continue;
      pairs.emplace_back(row, column);
      pairs.emplace_back(column, row);
    }
  return pairs;
}

std::vector<std::pair<int, int>> pairs_of_observations(
    int size, const std::vector<std::vector<int>>& observations) {
  if (size < 0)
    throw std::invalid_argument("UnknownGraph: negative number of unknowns " +
                                std::to_string(size));
  std::vector<std::pair<int, int>> pairs;
  for (std::size_t k = 0; k < observations.size(); ++k) {
    const auto& unknowns = observations[k];
    for (const int u : unknowns)
      if (u < 0 || u >= size)
        throw std::invalid_argument("UnknownGraph: observation " + std::to_string(k) +
                                    " involves unknown " + std::to_string(u) + ", expected 0.." +
                                    std::to_string(size - 1));
    for (const int u : unknowns)
      for (const int v : unknowns)
        if (u != v) pairs.emplace_back(u, v);
  }
  return pairs;
}

}  // namespace

UnknownGraph::UnknownGraph(const Eigen::SparseMatrix<double>& pattern)
    : UnknownGraph(FromPairs{}, static_cast<int>(pattern.rows()), pairs_of_pattern(pattern)) {}

UnknownGraph::UnknownGraph(int size, const std::vector<std::vector<int>>& observations)
    : UnknownGraph(FromPairs{}, size, pairs_of_observations(size, observations)) {}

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
  // Straight from the columns, without a list of pairs: count each node's entries, then place
  // them. Column by column, a node receives its neighbours in increasing order when one
  // triangle is stored; sort_and_deduplicate mends the order and the repeats of both.
  UnknownGraph graph;
  graph.offsets_.assign(static_cast<std::size_t>(size) + 1, 0);
  for (int column = 0; column < size; ++column)
    for (int k = column_starts[column]; k < column_starts[column + 1]; ++k)
      if (row_indices[k] != column) {
        ++graph.offsets_[static_cast<std::size_t>(row_indices[k]) + 1];
        ++graph.offsets_[static_cast<std::size_t>(column) + 1];
      }
  for (std::size_t v = 1; v < graph.offsets_.size(); ++v)
    graph.offsets_[v] += graph.offsets_[v - 1];
  graph.adjacency_.resize(static_cast<std::size_t>(graph.offsets_.back()));
  std::vector<int> next(graph.offsets_.begin(), graph.offsets_.end() - 1);
  for (int column = 0; column < size; ++column)
    for (int k = column_starts[column]; k < column_starts[column + 1]; ++k) {
      const int row = row_indices[k];
      if (row == column) continue;
      graph.adjacency_[next[row]++] = column;
      graph.adjacency_[next[column]++] = row;
    }
  graph.sort_and_deduplicate();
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
