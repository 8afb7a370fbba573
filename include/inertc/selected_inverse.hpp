#pragma once
/// \file selected_inverse.hpp
/// Entries of the inverse of a sparse symmetric positive definite matrix on the pattern of its
/// Cholesky factor (Takahashi, Fagan and Chen 1973), without forming the dense inverse.
/// With P N P' = L L' and Z = (P N P')^-1 = L'^-1 L^-1, for every column j, from the last:
///   Z_ij = -(1/L_jj) sum_{k > j, k in struct L_*j} Z_ik L_kj   (i > j in struct L_*j)
///   Z_jj = 1/L_jj^2 - (1/L_jj) sum_{k > j, k in struct L_*j} Z_kj L_kj
/// which needs only entries of Z on the pattern of L (a chordal pattern). That gives every
/// entry of N^-1 on the pattern of L + L': the variances (eq. 3.10), a Q a' for every
/// observation row (whose unknowns are coupled in N, hence in L), and 2x2 station blocks.

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <optional>
#include <vector>

#include "inertc/ordering.hpp"

namespace inertc {

class SelectedInverse {
 public:
  SelectedInverse() = default;
  /// \param factor the Cholesky factor L of P N P' (lower triangle, columns sorted, diagonal
  ///        first), \param permutation CHOLMOD's perm: row k of P N P' is row perm[k] of N.
  SelectedInverse(const Eigen::SparseMatrix<double>& factor, Permutation permutation);

  [[nodiscard]] int size() const { return static_cast<int>(z_.cols()); }
  /// (N^-1)_ij for original unknowns i, j, if it lies on the pattern of L + L'.
  [[nodiscard]] std::optional<double> entry(int i, int j) const;
  /// (N^-1)_ij; throws std::out_of_range outside the pattern.
  [[nodiscard]] double at(int i, int j) const;
  /// diag(N^-1), in the original order.
  [[nodiscard]] Eigen::VectorXd diagonal() const;
  /// Column j of N^-1 in the original order, by a forward and a back substitution with the
  /// factor (N^-1 e_j): for the entries off the pattern, at O(nonzeros of L) per column and
  /// without a dense inverse.
  [[nodiscard]] Eigen::VectorXd column(int j) const;

 private:
  Eigen::SparseMatrix<double> factor_;  ///< L, kept for column()
  Eigen::SparseMatrix<double> z_;       ///< lower triangle of (P N P')^-1 on the pattern of L
  Permutation perm_;
  std::vector<int> position_;  ///< inverse of perm_: permuted index of each original unknown
};

}  // namespace inertc
