#pragma once
/// \file unknown_graph.hpp
/// The adjacency graph of the unknowns of an adjustment (thesis §4.1): the unknowns are the
/// nodes, and two unknowns are adjacent when some observation involves both, i.e. when the
/// normal matrix has a structural non-zero at (i, j). Profile-reducing orderings
/// (profile_ordering.hpp) work on this graph only, never on numerical values.

#include <Eigen/SparseCore>
#include <cstdint>
#include <span>
#include <vector>

namespace inertc {

/// An undirected graph without loops on nodes 0..size()-1, stored as sorted adjacency lists
/// so that every traversal, and so every ordering built on it, is deterministic.
class UnknownGraph {
 public:
  /// The graph of no unknowns.
  UnknownGraph() = default;

  /// The graph of a symmetric sparsity pattern: every stored entry (i, j), i != j, makes i and
  /// j adjacent. The upper triangle, the lower triangle or both may be stored (the union is
  /// taken); the values, even stored zeros, are ignored, because the pattern is structural.
  /// Throws std::invalid_argument when the matrix is not square.
  explicit UnknownGraph(const Eigen::SparseMatrix<double>& pattern);

  /// The graph of `size` unknowns and observations, each given by the indices of the unknowns
  /// it involves: all pairs of one observation are adjacent (the observation's outer product
  /// A_i' p_i A_i fills that block of the normal matrix, eq. 3.5). Repeated indices are allowed.
  /// Throws std::invalid_argument when an index is outside 0..size-1 or size is negative.
  UnknownGraph(int size, const std::vector<std::vector<int>>& observations);

  /// The graph of a pattern in compressed-column form without values (CHOLMOD's and
  /// Eigen's layout): the row indices of column j are row_indices[column_starts[j] ..
  /// column_starts[j+1]). Either triangle or both, as for the sparse-matrix constructor.
  /// Throws std::invalid_argument when column_starts does not have size + 1 non-decreasing
  /// entries from 0 to row_indices.size(), or a row index is outside 0..size-1.
  [[nodiscard]] static UnknownGraph from_compressed_columns(int size,
                                                            std::span<const int> column_starts,
                                                            std::span<const int> row_indices);

  [[nodiscard]] int size() const { return static_cast<int>(offsets_.size()) - 1; }
  /// The neighbours of `node`, in increasing order, without `node` itself.
  [[nodiscard]] std::span<const int> neighbours(int node) const {
    return {adjacency_.data() + offsets_[node],
            static_cast<std::size_t>(offsets_[node + 1] - offsets_[node])};
  }
  [[nodiscard]] int degree(int node) const { return offsets_[node + 1] - offsets_[node]; }
  /// Number of edges (unordered adjacent pairs).
  [[nodiscard]] std::int64_t edge_count() const {
    return static_cast<std::int64_t>(adjacency_.size()) / 2;
  }

  /// The connected components, each as its nodes in increasing order, the components in
  /// increasing order of their smallest node. An isolated node is a component of its own.
  [[nodiscard]] std::vector<std::vector<int>> components() const;

 private:
  /// Builds the adjacency lists of `size` nodes: for_each_edge(add) calls add(a, b) for every
  /// adjacent pair, a != b, once or more, in either order; it is called twice (count, place).
  template <class ForEachEdge>
  void build(int size, ForEachEdge for_each_edge);
  /// Sorts each node's list and removes repeats, closing the gaps (offsets_ move down).
  void sort_and_deduplicate();

  std::vector<int> offsets_{
      0};  ///< size() + 1 entries; node v's list is [offsets_[v], offsets_[v+1])
  std::vector<int> adjacency_;
};

}  // namespace inertc
