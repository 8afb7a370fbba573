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

/// The confidence set of an EXHAUSTIVE search: its rule, size, preferred member, the
/// kParsimonious most parsimonious members with their F-tests and exact V'PV, and the letter
/// table (write_confidence_letters). Part of write_allocation_search.
void write_confidence_set(Listing& listing, const ConfidenceSet& set);
/// The 9 x 6 table of how many members have each letter in each category, with the set's size
/// and preferred member: what the data decide and what they leave open (also on the summary
/// page).
void write_confidence_letters(Listing& listing, const ConfidenceSet& set);

/// Members listed in JSON `schemes` at most (`truncated` says when there are more).
inline constexpr std::size_t kConfidenceSchemesListed = 1000000;
/// {"alpha","count","preferred","schemes":[codes, ascending index],"truncated","letters":
/// [{"category","A".."F"}],"parsimonious":[{"code","parameters","df","vtpv","exact_vtpv","f",
/// "f_probability"}],"finest_exact_vtpv","finest_df","screen_error","largest_screen_error",
/// "undecided","undecided_inside","failed"}.
[[nodiscard]] nlohmann::ordered_json confidence_set_json(const ConfidenceSet& set);

/// {"mode","schemes_screened","singular","best","ranking":[{"code","df","vtpv",
/// "variance_of_unit_weight","bic","aic","f_probability","rejected","exact_vtpv"}],
/// "indistinguishable":[codes],"bic_choice","aic_choice","finest":{row}}. A value a row does not
/// have (no F-test for the finest, no re-adjustment) is null. EXHAUSTIVE adds "confidence_set"
/// (confidence_set_json; null when not computed); SEARCH adds "best_in_confidence_set" and
/// "best_f_test" {"statistic","critical","probability","rejected","exact"}.
[[nodiscard]] nlohmann::ordered_json search_json(const AllocationSearch& search);

}  // namespace inertc
