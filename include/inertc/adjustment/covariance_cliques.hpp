#pragma once
/// \file covariance_cliques.hpp
/// What the sections that read an adjustment's cofactors will ask of them, as groups of unknowns
/// (cliques) for its factor at the solution (AdjustmentOptions::covariance_cliques): every pair
/// of a clique is put on that factor's pattern (with_cliques()), so that the selected inverse
/// gives its cofactor and no section solves for a column per line or per reading, which would
/// make the section's cost grow with the square of the network. The adjustment itself asks for
/// nothing: its caller says what the sections it will print need.

#include <vector>

#include "inertc/adjustment/adjustment.hpp"

namespace inertc {

/// The accuracy analysis' (sections 8 and 9, the relative error ellipses): the latitudes and
/// longitudes of both ends of every directly connected line.
[[nodiscard]] std::vector<std::vector<int>> line_cliques(const Deck& deck,
                                                         const UnknownIndex& index);

/// The correlations' (section 10), with PRINT=CORRELATIONS: all system parameters up to
/// kFullCorrelationLimit of them, else each leg's set; none without.
[[nodiscard]] std::vector<std::vector<int>> correlation_cliques(const Deck& deck,
                                                                const UnknownIndex& index);

/// What a run's sections ask for: the lines', the correlations' and, with `reading_tests`,
/// every reading's blunder test's (reading_couplings(): the reading tests, the data snooping
/// and the reliability then factor nothing of their own).
[[nodiscard]] CovarianceCliques listing_cliques(bool reading_tests);

}  // namespace inertc
