#pragma once
/// \file normal_equations.hpp
/// The normal equations N X = -A'PL of eq. 3.7, assembled sparse, and their scaling to a unit
/// diagonal. The sparsity pattern of N depends only on which unknowns each observation
/// involves, so it is built once and refilled at every iteration.
///
/// Scaling: with D = diag(1/sqrt(N_kk)), the scaled system (D N D) x~ = D b has a unit
/// diagonal and X = D x~. Without it the factorisation mixes radians (~1e-2 per 100 km),
/// metres and drift rates of ~1e-13 rad/s^2, and pivot tests would be meaningless.

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <vector>

#include "inertc/solve/observation_equations.hpp"
#include "inertc/solve/ordering.hpp"

namespace inertc {

class NormalEquations {
 public:
  /// Builds the pattern of N from the observations' row patterns (row_pattern()).
  NormalEquations(const std::vector<Observation>& observations, int unknowns);

  /// Fills N = A'PA and b = -A'PL (eq. 3.7) and the scaled system. One row, weight and
  /// misclosure L = F(X0) - Lb per observation, in the order given to the constructor.
  void assemble(const std::vector<LinearisedRow>& rows, const std::vector<double>& weights,
                const Eigen::VectorXd& misclosure);

  [[nodiscard]] int size() const { return static_cast<int>(matrix_.cols()); }
  /// N, upper triangle, compressed column storage.
  [[nodiscard]] const Eigen::SparseMatrix<double>& matrix() const { return matrix_; }
  /// -A'PL.
  [[nodiscard]] const Eigen::VectorXd& rhs() const { return rhs_; }
  /// D: 1/sqrt(N_kk), or 1 where N_kk is zero (an unknown no observation touches).
  [[nodiscard]] const Eigen::VectorXd& scale() const { return scale_; }
  /// D N D, upper triangle, same pattern as N.
  [[nodiscard]] const Eigen::SparseMatrix<double>& scaled_matrix() const { return scaled_; }
  /// D b.
  [[nodiscard]] Eigen::VectorXd scaled_rhs() const { return scale_.cwiseProduct(rhs_); }
  /// The unknowns whose diagonal N_kk is zero: no observation depends on them.
  [[nodiscard]] std::vector<int> zero_diagonal() const;
  /// The pattern of N for an ordering.
  [[nodiscard]] SparsityPattern pattern() const;

 private:
  Eigen::SparseMatrix<double> matrix_;
  Eigen::SparseMatrix<double> scaled_;
  Eigen::VectorXd rhs_;
  Eigen::VectorXd scale_;
  // Row i's unknowns, sorted, are row_unknowns_[row_start_[i] .. row_start_[i + 1]); its slots,
  // the value index of (unknowns[a], unknowns[b]) for a <= b, row-major, start at
  // row_slots_[slot_start_[i]].
  std::vector<int> row_start_;
  std::vector<int> row_unknowns_;
  std::vector<int> slot_start_;
  std::vector<int> row_slots_;
};

}  // namespace inertc
