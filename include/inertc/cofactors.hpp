#pragma once
/// \file cofactors.hpp
/// Blocks of the cofactor matrix Q = (A'PA)^-1 of an adjustment (thesis §3.2, eq. 3.10:
/// covariance sigma0^2 Q) without a dense inverse: an entry on the pattern of the Cholesky
/// factor comes from the selected inverse; a block with entries off the pattern takes the
/// columns it lacks from forward and back substitutions with the factor, one per column, so that
/// the cost stays proportional to the factor's non-zeros times the columns needed.
///
/// Units: those of the unknowns (radians, metres, parameter units of eq. 3.2), squared or mixed.

#include <Eigen/Core>
#include <span>

#include "inertc/adjustment.hpp"

namespace inertc {

/// Column j of Q in the original numbering of the unknowns: D (D N D)^-1 e_j D_j.
[[nodiscard]] Eigen::VectorXd cofactor_column(const AdjustmentResult& result, int j);

/// The cofactors Q_ab of the unknowns listed (a, b index `unknowns`), symmetric. Entries on the
/// factor's pattern come from the selected inverse; for every column with an entry off the
/// pattern the whole column is solved for, and `columns_solved`, when given, counts them.
[[nodiscard]] Eigen::MatrixXd cofactor_block(const AdjustmentResult& result,
                                             std::span<const int> unknowns,
                                             int* columns_solved = nullptr);

}  // namespace inertc
