#pragma once
// Q = (A'PA)^-1 of a small network inverted densely, from the rows of the normal system at the
// solution: the second method that the sparse cofactors (covariance_factor(), the selected
// inverse and the recurrence off its pattern) are compared with.

#include <Eigen/Dense>
#include <cstddef>
#include <utility>

#include "inertc/adjustment/adjustment.hpp"
#include "inertc/solve/normal_equations.hpp"

namespace inertc::test {

/// The normal equations at the solution of `result`, and their inverse, dense.
struct DenseCofactors {
  NormalEquations normal;
  Eigen::MatrixXd q;
};

inline DenseCofactors dense_cofactors(const AdjustmentResult& result) {
  const LinearisedSystem system = system_at_solution(result);
  const int n = result.unknown_count();
  NormalEquations normal(result.observations, n);
  normal.assemble(system.rows, system.weights, system.misclosures);
  const auto rows = static_cast<Eigen::Index>(system.rows.size());
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(rows, n);
  Eigen::VectorXd p(rows);
  for (std::size_t i = 0; i < system.rows.size(); ++i) {
    const LinearisedRow& row = system.rows[i];
    for (int k = 0; k < row.size; ++k)
      a(static_cast<Eigen::Index>(i), row.unknowns[k]) += row.partials[k];
    p[static_cast<Eigen::Index>(i)] = system.weights[i];
  }
  // Inverted on its unit diagonal: radians, metres and drift rates differ by twenty orders.
  const Eigen::MatrixXd dense = a.transpose() * p.asDiagonal() * a;
  const Eigen::VectorXd d = dense.diagonal().cwiseSqrt().cwiseInverse();
  Eigen::MatrixXd q =
      d.asDiagonal() * (d.asDiagonal() * dense * d.asDiagonal()).inverse() * d.asDiagonal();
  return {std::move(normal), std::move(q)};
}

}  // namespace inertc::test
