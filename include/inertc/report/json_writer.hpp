#pragma once
/// \file json_writer.hpp
/// `inertc --json FILE`: the results of a run for scripts, the one JSON writer:
/// {"program","version","deck":{...},"adjustments":[{...}],"study":{...}}, a pure function of
/// the deck and the run's results (run_results.hpp). Keys keep their insertion order
/// (nlohmann::ordered_json) so that the same deck gives the same file byte for byte; numbers
/// are written with full precision (shortest form that reads back to the same double).
///
/// Units: degrees for latitude and longitude (longitude positive east), metres for
/// elevations, shifts and standard deviations, eq. 3.2 units for system parameters.
/// Standard deviations use the a-priori variance of unit weight (sigma0^2 Q, eq. 3.10).
///
/// put_results() in json_writer.cpp assembles the document from the parts below, into a
/// JsonSink (json_stream.hpp): a tree for results_json(), the file as it is written for
/// write_results_json(); a new result adds its member there (run_results.hpp says how), and
/// README.md documents it.

#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <type_traits>
#include <vector>

#include "inertc/deck/deck.hpp"
#include "inertc/report/json_stream.hpp"

namespace inertc {

struct AccuracyAnalysis;       // accuracy.hpp
struct AdjustmentResult;       // adjustment.hpp
struct OrderingReport;         // ordering_report.hpp
struct ParameterCorrelations;  // correlations.hpp
struct RunResults;             // run_results.hpp
struct Study;                  // study.hpp

/// The one null rule of every document: a number that is not finite (an unbounded ratio, a
/// bound no test reached) is written as null, as is a member that has no value.
[[nodiscard]] inline Json value_or_null(double value) {
  return std::isfinite(value) ? Json(value) : Json(nullptr);
}
template <typename T>
[[nodiscard]] Json value_or_null(const std::optional<T>& value) {
  if (!value) return nullptr;
  if constexpr (std::is_floating_point_v<T>) return value_or_null(static_cast<double>(*value));
  return Json(*value);
}

/// What the deck holds: title, ellipsoid, counts, allocation, options in force.
[[nodiscard]] Json deck_json(const Deck& deck);

/// One adjustment: scheme, convergence, counts, V'PV, variance of unit weight, the
/// chi-square test (null when DF <= 0), iterations, stations, parameters, residuals and
/// the poorly determined unknowns.
[[nodiscard]] Json adjustment_json(const Deck& deck, const AdjustmentResult& result);

/// The accuracy members of an adjustment's object: "length_relative_accuracies" (one object
/// per line: "from", "to" SSNs, "length_m", "sd_m", "ratio_propagated", "shift_m",
/// "ratio_shift", "three_sigma_m"; an unbounded ratio is null), "min_ratio_propagated",
/// "min_ratio_shift" and "fgcc_class" (the class the smaller of the two minima reaches, in
/// words; each minimum also names its class and line in "min_propagated_line" and
/// "min_shift_line"). Null minima and class without lines.
void add_accuracy_json(Json& adjustment, const Deck& deck, const AccuracyAnalysis& analysis);

/// The correlations: {"full": bool, "blocks": [{"parameters": ["S1-1", ...], "legs": [leg
/// numbers], "matrix": [[...], ...]}]}.
[[nodiscard]] Json correlations_json(const Deck& deck, const AdjustmentResult& result,
                                     const ParameterCorrelations& correlations);

/// "ordering": method, unknowns, nonzeros, profile and half_bandwidth {before, after},
/// factor_nonzeros, and seconds (omitted unless `print_time`).
[[nodiscard]] Json ordering_json(const OrderingReport& report, bool print_time);

/// "study": {"schemes":[{"scheme","degrees_of_freedom","vtpv","variance_of_unit_weight",
/// "chi_square_accepted","min_ratio_shift"}],"f_tests":[{"fine","coarse","statistic",
/// "probability"}],"preferred","indistinguishable","nesting"}. Codes are three letters for a
/// group code, else nine. A value that a row does not have (a failed scheme, a table of prior
/// results) is null; a failed scheme carries "failure" with the reason. "min_ratio_shift" is a
/// of 1:a (null when unbounded or unknown). "preferred" is a code or null; "indistinguishable"
/// lists the codes the F-tests cannot tell from it.
[[nodiscard]] Json study_json(const Study& study);

/// The whole document of a run of a deck: program, version, deck, "adjustments" (the main
/// adjustment: adjustment_json() with the accuracy members, "correlations" when computed and
/// "ordering"), and "study" when the study ran. \param print_times false when the file must
/// not vary (SOURCE_DATE_EPOCH set): "ordering" then has no "seconds".
[[nodiscard]] Json results_json(const Deck& deck, const RunResults& results, bool print_times);

/// The same document written to `out` as it is made (json_stream.hpp), byte for byte
/// write_json(out, results_json(...)) without ever holding it whole: each member, and each row
/// of the large arrays, is made, written and freed in turn, so that the memory it takes is that
/// of its largest member made by another file's builder (blunder_detection's), not the file's.
void write_results_json(std::ostream& out, const Deck& deck, const RunResults& results,
                        bool print_times);

/// The version of the JSON contract, docs/inertc.schema.json, that every document inertc
/// writes carries as "format_version": "MAJOR.MINOR". A member added raises MINOR (readers of
/// the same MAJOR still read the document); a member removed, renamed or changed in meaning or
/// unit raises MAJOR.
inline constexpr const char* kJsonFormatVersion = "1.3";

/// The members every document starts with: "program", "version", "format_version".
[[nodiscard]] Json document_head();

/// The document of `inertc --compare`: program, version and "study".
[[nodiscard]] Json compare_json(const Study& study);

/// Writes `document` indented by two spaces, with a final newline: nlohmann's dump(2), written
/// piece by piece (JsonStream) rather than made into one string first.
void write_json(std::ostream& out, const Json& document);

}  // namespace inertc
