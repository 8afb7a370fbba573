#pragma once
/// \file quality_report.hpp
/// The listing's view (the JSON's: json_quality.hpp) of the blunder tests, the reliability and the
/// variance components (data_snooping.hpp, reading_tests.hpp, variance_components.hpp): pure
/// functions of those results. The listing writers print a section's body; the caller opens the
/// section.

#include <string>

#include "inertc/deck/deck.hpp"
#include "inertc/report/listing.hpp"

namespace inertc {

struct RobustResult;        // robust_estimation.hpp
struct SnoopingResult;      // data_snooping.hpp
struct VarianceEstimation;  // variance_components.hpp

/// A length's change over its length r (ExternalReliability::length_ratio) as section 14
/// prints it: the ratio 1:(1/r) written as section 9 writes its ratios (kListingRatio: truncated,
/// capped at >1:10,000,000); "-" for none (r not positive). The HTML page shows the same words.
[[nodiscard]] std::string length_ratio_text(double ratio);

/// Blunder detection at the reading: the B-method's levels, the suspects of the iterated data
/// snooping with their estimated blunders, what the adjustment without them gives, the largest
/// reading statistics and the differences the w- and tau-tests reject.
void write_blunder_detection(Listing& listing, const Deck& deck, const SnoopingResult& snooping);

/// Section 13A, the robust estimation (ESTIMATOR=HUBER or DANISH): its heading, the weight
/// function and its constant, the iterations and every down-weighted reading (weight, T, the
/// estimated blunder, whether the snooping also names it). Printed after section 13's body, as
/// part of it (a deck without it, ESTIMATOR=LSQ, prints no 13A and section 16 does not list it).
void write_robust_estimation(Listing& listing, const RobustResult& robust);

/// Internal reliability (MDB per reading, 3-D and north/east/up, and per difference) and
/// external reliability (the effect of each reading's undetected MDB).
void write_reliability(Listing& listing, const SnoopingResult& snooping);

/// The variance components: a-priori and estimated standard errors side by side, and whether
/// each factor is applied (it differs from 1 at `alpha`, ALPHA).
void write_variance_components(Listing& listing, const VarianceEstimation& estimation,
                               double alpha);

}  // namespace inertc
