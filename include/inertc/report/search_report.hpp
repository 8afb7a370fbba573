#pragma once
/// \file search_report.hpp
/// The allocation search (allocation_search.hpp) in the listing (part of section 11, after the
/// study's schemes if the deck has both) and as JSON.

#include <nlohmann/json.hpp>

#include "inertc/report/listing.hpp"
#include "inertc/study/allocation_search.hpp"

namespace inertc {

/// The search's rows: the finest scheme first, then the ranking (SEARCH: the steps taken,
/// the best last; EXHAUSTIVE: best first), with DF, screened V'PV, the variance of unit weight,
/// BIC, AIC, the F-test against the finest scheme and its verdict, and the rigorous V'PV of the
/// re-adjusted rows; then the best scheme, the criteria's second opinion and the schemes the
/// F-tests cannot tell from the best. Processor time only when `print_times`.
void write_allocation_search(Listing& listing, const AllocationSearch& search, bool print_times);

/// {"mode","schemes_screened","singular","best","ranking":[{"code","df","vtpv",
/// "variance_of_unit_weight","bic","aic","f_probability","rejected","exact_vtpv"}],
/// "indistinguishable":[codes],"bic_choice","aic_choice","finest":{row}}. A value a row does not
/// have (no F-test for the finest, no re-adjustment) is null.
[[nodiscard]] nlohmann::ordered_json search_json(const AllocationSearch& search);

}  // namespace inertc
