#pragma once
/// \file ordering_report.hpp
/// What the reordering of the unknowns achieved (listing section 3, JSON "ordering"): the size
/// of the normal matrix, its profile and half-bandwidth in the deck's (natural) order and in
/// the order CHOLMOD factored, and the cost of the factor (thesis §4.1).

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "inertc/solve/ordering.hpp"

namespace inertc {

/// One ordering that ORDER=AUTO analysed, with the cost of its factor (CHOLMOD's symbolic
/// analysis: exact non-zeros of L, without the explicit zeros of the supernodes, and the
/// floating-point operations of the numeric factorisation).
struct OrderingCandidate {
  std::string name;
  double factor_nonzeros = 0.0;
  double flops = 0.0;
};

struct OrderingReport {
  std::string method;               ///< the ordering's name: BANKER, RCM, AMD, METIS, NATURAL
  std::string requested;            ///< the ORDER= asked for: `method`, or AUTO
  int unknowns = 0;                 ///< order of the normal matrix
  std::int64_t nonzeros = 0;        ///< structural non-zeros of its lower triangle, diagonal incl.
  std::int64_t profile_before = 0;  ///< profile in the natural order (profile_ordering.hpp)
  int bandwidth_before = 0;         ///< half-bandwidth in the natural order
  std::int64_t profile_after = 0;   ///< profile in the order CHOLMOD factored
  int bandwidth_after = 0;          ///< half-bandwidth in that order
  long factor_nonzeros = 0;         ///< non-zeros of the Cholesky factor L of the iterations
  /// Wall time to compute the orderings and CHOLMOD's symbolic analyses: the iterations' and,
  /// with covariances, that of the factor at the solution.
  double seconds = 0.0;
  /// The factor at the solution, from which the covariances come (the selected inverse): its
  /// pattern also holds the pairs of unknowns the sections need (adjustment.cpp), so it is
  /// analysed once more, ordered by AMD or METIS of that larger pattern, whichever factor takes
  /// fewer operations. None without covariances.
  std::optional<long> covariance_factor_nonzeros;
  std::string covariance_ordering;  ///< its ordering's name (AMD or METIS)
  /// ORDER=AUTO: every candidate analysed, in the order tried; `method` is the one taken.
  std::vector<OrderingCandidate> candidates;
  /// ORDER=AUTO: the profile and half-bandwidth of Banker's ordering (thesis §4.1's measure),
  /// printed beside those of the ordering taken.
  std::optional<std::int64_t> profile_banker;
  std::optional<int> bandwidth_banker;
};

/// The report of an ordering of `graph` (the graph of N, ordering.hpp's graph_of) by
/// `permutation` (the one CHOLMOD factored, CHOLMOD's convention). factor_nonzeros and seconds
/// are the caller's. Throws std::invalid_argument unless `permutation` is a permutation of
/// graph.size().
[[nodiscard]] OrderingReport ordering_report(const UnknownGraph& graph,
                                             std::span<const int> permutation, std::string method);

}  // namespace inertc
