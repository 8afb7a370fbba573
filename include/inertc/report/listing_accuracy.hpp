#pragma once
/// \file listing_accuracy.hpp
/// Listing sections 9 (length relative accuracies, thesis §3.3.3, Table 3) and 10 (correlations
/// of the system parameters, Appendix 4).

#include <string>

#include "inertc/deck/deck.hpp"
#include "inertc/report/listing.hpp"

namespace inertc {

struct AccuracyAnalysis;       // accuracy.hpp
struct AdjustmentResult;       // adjustment.hpp
struct ParameterCorrelations;  // correlations.hpp

/// Section 9: per line (from, to), geodesic length, propagated sd and 1:a, length shift
/// (adjusted minus preliminary) and 1:a, 3 sigma-hat; then the minimum of each ratio, its line
/// and the FGCC order and class it reaches. Metres throughout.
void write_length_accuracies(Listing& listing, const Deck& deck, const AccuracyAnalysis& analysis);

/// Section 10: the correlation coefficients of the system parameters, upper triangle in
/// E-notation as in Appendix 4, in panels of columns that fit the page.
void write_correlations(Listing& listing, const Deck& deck, const AdjustmentResult& result,
                        const ParameterCorrelations& correlations);

}  // namespace inertc
