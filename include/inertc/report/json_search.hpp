#pragma once
/// \file json_search.hpp
/// The allocation search (allocation_search.hpp) as JSON: the member "search" of the document
/// of `inertc --json` and of `inertc --compare` with shard tables. The listing's view of the
/// same result is search_report.hpp.

#include <cstddef>

#include "inertc/report/json_writer.hpp"

namespace inertc {

struct AllocationSearch;  // allocation_search.hpp
struct ConfidenceSet;     // confidence_set.hpp

/// Members listed in JSON `schemes` at most (`truncated` says when there are more).
inline constexpr std::size_t kConfidenceSchemesListed = 1000000;
/// {"alpha","count","preferred","schemes":[codes, ascending index],"truncated","letters":
/// [{"category","A".."F"}],"parsimonious":[{"code","parameters","df","vtpv","exact_vtpv","f",
/// "f_probability"}],"finest_exact_vtpv","finest_df","screen_error","largest_screen_error",
/// "undecided","undecided_inside","failed"}.
[[nodiscard]] Json confidence_set_json(const ConfidenceSet& set);

/// {"mode","schemes_screened","singular","best","ranking":[{"code","df","vtpv",
/// "variance_of_unit_weight","bic","aic","f_probability","rejected","exact_vtpv"}],
/// "indistinguishable":[codes],"bic_choice","aic_choice","finest":{row}}. A value a row does not
/// have (no F-test for the finest, no re-adjustment) is null. EXHAUSTIVE adds "confidence_set"
/// (confidence_set_json; null when not computed); SEARCH adds "best_in_confidence_set" and
/// "best_f_test" {"statistic","critical","probability","rejected","exact"}.
[[nodiscard]] Json search_json(const AllocationSearch& search);

}  // namespace inertc
