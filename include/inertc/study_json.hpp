#pragma once
/// \file study_json.hpp
/// The study as JSON: `"study":{"schemes":[...],"f_tests":[...],"preferred":...}` (issue 6).

#include <nlohmann/json.hpp>

#include "inertc/study.hpp"

namespace inertc {

/// {"schemes":[{"scheme","degrees_of_freedom","vtpv","variance_of_unit_weight",
/// "chi_square_accepted","min_ratio_shift"}],"f_tests":[{"fine","coarse","statistic",
/// "probability"}],"preferred"}. Codes are three letters for a group code, else nine. A value
/// that a row does not have (a failed scheme, a table of prior results) is null; a failed
/// scheme carries "failure" with the reason. "min_ratio_shift" is a of 1:a (null when
/// unbounded or unknown). "preferred" is a code or null; "indistinguishable" lists the codes
/// the F-tests cannot tell from it.
[[nodiscard]] nlohmann::ordered_json study_json(const Study& study);

}  // namespace inertc
