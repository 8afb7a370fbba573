#pragma once
/// \file refined_solve.hpp
/// The Gauss-Newton corrections after the first without factorising N again: N changes little
/// from one iteration to the next (the rows of eq. 3.2 depend on the unknowns through the
/// parameters' products with coordinate differences), so the factor of an earlier iteration's N
/// is a preconditioner whose conjugate gradients converge in a few steps, each one forward and
/// one back substitution, where a factorisation of a large network costs hundreds of them.
///
/// The systems are those the solver factors, scaled to a unit diagonal (normal_equations.hpp):
/// S1 = D1 N1 D1 now, S0 = D0 N0 D0 factored. In S1's coordinates N0 is E S0 E with
/// E = D1 D0^-1, so the preconditioner is z = E^-1 S0^-1 E^-1 r.

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <optional>

#include "inertc/solve/solver.hpp"

namespace inertc {

/// How refined_solve() stops: the relative residual ||S1 y - b|| / ||b|| it must reach, and
/// the steps it may take before it gives up (its caller then factorises S1).
struct RefinedSolveLimits {
  double relative_residual = 1e-14;
  int steps = 12;
};

/// What refined_solve() found.
struct RefinedSolve {
  Eigen::VectorXd solution;  ///< y with S1 y = b (scaled coordinates)
  int steps = 0;             ///< conjugate-gradient steps (each one solve with the factor)
  double relative_residual = 0.0;
};

/// y with S1 y = b by conjugate gradients (Eigen's ConjugateGradient) preconditioned with
/// `factored`, the factor of S0 = D0 N0 D0; `upper` is S1's upper triangle, `scale_now` D1 and
/// `scale_factored` D0. None when the limits are not met.
[[nodiscard]] std::optional<RefinedSolve> refined_solve(const Eigen::SparseMatrix<double>& upper,
                                                        const Eigen::VectorXd& b,
                                                        const CholeskySolver& factored,
                                                        const Eigen::VectorXd& scale_now,
                                                        const Eigen::VectorXd& scale_factored,
                                                        const RefinedSolveLimits& limits = {});

}  // namespace inertc
