#pragma once
/// \file correlations.hpp
/// Correlation coefficients of the system parameters (thesis Appendix 4):
/// r_ij = Q_ij / sqrt(Q_ii Q_jj), Q = (A'PA)^-1 (eq. 3.10; sigma0^2 cancels).
///
/// With few parameters (at most kFullCorrelationLimit) the whole matrix is given, as in
/// Appendix 4. With more, a full matrix would grow with the square of the network and be
/// unreadable, so it is given per parameter set: the parameters one leg uses (at most nine,
/// one per category S1..S9, in category order), each distinct set once with the legs that use
/// it. Legs that share every parameter (scheme A groups) therefore share one block.
/// Entries off the Cholesky factor's pattern are obtained by solving for the columns needed
/// (Cofactors::block), never from a dense inverse.

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "inertc/adjustment/adjustment.hpp"
#include "inertc/deck/deck.hpp"

namespace inertc {

/// The largest number of system parameters for which the full correlation matrix is given.
inline constexpr int kFullCorrelationLimit = 40;

/// A symmetric block of correlation coefficients, unit diagonal.
struct CorrelationBlock {
  std::vector<int> unknowns;      ///< the parameters' unknown indices, row and column order
  std::vector<std::size_t> legs;  ///< per-set blocks: the legs using exactly them; full: empty
  Eigen::MatrixXd matrix;         ///< r_ab, dimensionless, in [-1, 1]
};

struct ParameterCorrelations {
  bool full = true;  ///< one block holding every system parameter
  std::vector<CorrelationBlock> blocks;
  int columns_solved = 0;  ///< cofactor columns solved for entries off the pattern
};

/// Correlations of the unknowns listed, from Q.
[[nodiscard]] CorrelationBlock correlation_block(const AdjustmentResult& result,
                                                 std::vector<int> unknowns,
                                                 int* columns_solved = nullptr);

/// The system parameters' correlations: the full matrix when there are at most `full_limit`
/// parameters, else one block per distinct set of parameters a leg uses (legs using none are
/// left out). No parameters: no blocks.
[[nodiscard]] ParameterCorrelations parameter_correlations(const Deck& deck,
                                                           const AdjustmentResult& result,
                                                           int full_limit = kFullCorrelationLimit);

}  // namespace inertc
