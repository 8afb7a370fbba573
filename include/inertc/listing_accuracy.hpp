#pragma once
/// \file listing_accuracy.hpp
/// Listing sections 9 (length relative accuracies, thesis §3.3.3, Table 3) and 10 (correlations
/// of the system parameters, Appendix 4), and the same results for the JSON output.

#include <string>

#include "inertc/accuracy.hpp"
#include "inertc/correlations.hpp"
#include "inertc/json_writer.hpp"
#include "inertc/listing.hpp"

namespace inertc {

/// 1:a as printed: a truncated to an integer with thousands separators ("1:99,999"; truncated,
/// not rounded, so that the number and its FGCC class agree), ">1:10,000,000" for a ratio of
/// 1:10,000,000 or better (sub-millimetre discrepancies: their digits would be rounding noise),
/// "UNBOUNDED" for a zero discrepancy.
[[nodiscard]] std::string ratio_text(RelativeAccuracy accuracy);

/// Section 9: per line (from, to), geodesic length, propagated sd and 1:a, length shift
/// (adjusted minus preliminary) and 1:a, 3 sigma-hat; then the minimum of each ratio, its line
/// and the FGCC order and class it reaches. Metres throughout.
void write_length_accuracies(Listing& listing, const Deck& deck, const AccuracyAnalysis& analysis);

/// Section 9 for an adjustment: analyse_accuracy() and the writer above (a SectionWriter of
/// listing_adjustment.cpp).
void write_length_accuracies(Listing& listing, const Deck& deck, const AdjustmentResult& result);

/// Section 10: the correlation coefficients of the system parameters, upper triangle in
/// E-notation as in Appendix 4, in panels of columns that fit the page.
void write_correlations(Listing& listing, const Deck& deck, const AdjustmentResult& result,
                        const ParameterCorrelations& correlations);

/// Section 10 for an adjustment: parameter_correlations() and the writer above.
void write_correlations(Listing& listing, const Deck& deck, const AdjustmentResult& result);

/// The JSON fields of an adjustment's accuracy analysis: "length_relative_accuracies" (one
/// object per line: "from", "to" SSNs, "length_m", "sd_m", "ratio_propagated", "shift_m",
/// "ratio_shift", "three_sigma_m"; an unbounded ratio is null), "min_ratio_propagated",
/// "min_ratio_shift" and "fgcc_class" (the class the smaller of the two minima reaches, in words;
/// each minimum also names its class and line in "min_propagated_line"/"min_shift_line"). Null
/// minima and class without lines.
void add_accuracy_json(Json& adjustment, const Deck& deck, const AccuracyAnalysis& analysis);

/// What an adjustment's JSON object gets from this stage: the accuracy fields above, always,
/// and "correlations" (correlations_json()) when PRINT=CORRELATIONS asks for section 10.
void add_accuracy_json(Json& adjustment, const Deck& deck, const AdjustmentResult& result);

/// The correlations as JSON: {"full": bool, "blocks": [{"parameters": ["S1-1", ...],
/// "legs": [leg numbers], "matrix": [[...], ...]}]}.
[[nodiscard]] Json correlations_json(const Deck& deck, const AdjustmentResult& result,
                                     const ParameterCorrelations& correlations);

}  // namespace inertc
