#include "inertc/report/json_writer.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <numbers>
#include <optional>
#include <string>

#include "inertc/adjustment/accuracy.hpp"
#include "inertc/adjustment/adjustment.hpp"
#include "inertc/adjustment/adjustment_report.hpp"
#include "inertc/adjustment/correlations.hpp"
#include "inertc/deck/angle.hpp"
#include "inertc/deck/observation_model.hpp"
#include "inertc/deck/version.hpp"
#include "inertc/report/json_quality.hpp"
#include "inertc/report/json_search.hpp"
#include "inertc/results/run_results.hpp"
#include "inertc/solve/ordering_report.hpp"
#include "inertc/study/study.hpp"

namespace inertc {

namespace {

std::string kind_name(ObservationKind kind) {
  switch (kind) {
    case ObservationKind::InertialDifference:
      return "inertial_difference";
    case ObservationKind::HeldCoordinate:
      return "held_coordinate";
    case ObservationKind::ParameterWeight:
      return "parameter_weight";
  }
  return {};
}

// An unknown as fields, beside its words (describe_unknown), so that a script need not parse
// them: a station coordinate by SSN and component, a parameter by category 1-9 and number.
Json unknown_json(const Deck& deck, const UnknownIndex& index, int unknown) {
  if (unknown < 0 || unknown >= index.size()) return nullptr;
  const Unknown& u = index[unknown];
  if (u.kind == Unknown::Kind::StationCoordinate)
    return {{"kind", "coordinate"},
            {"ssn", deck.network.stations[u.station].ssn},
            {"component", to_string(u.component)}};
  return {{"kind", "parameter"}, {"category", u.category + 1}, {"number", u.number}};
}

// A unit as the model prints it ("RAD/S**2") in the schema's spelling ("rad/s^2"; "1" for a
// pure number).
std::string unit_text(std::string_view printed) {
  std::string unit;
  for (std::size_t i = 0; i < printed.size(); ++i) {
    if (printed.compare(i, 2, "**") == 0) {
      unit += '^';
      ++i;
    } else {
      unit += static_cast<char>(std::tolower(static_cast<unsigned char>(printed[i])));
    }
  }
  return unit;
}

Json options_json(const Options& o) {
  Json print = Json::array();
  for (const PrintSection s : o.print) print.push_back(to_string(s));
  return {{"sd_latitude_m", o.sd_latitude},
          {"sd_longitude_m", o.sd_longitude},
          {"sd_height_m", o.sd_height},
          {"variance", o.variance},
          {"max_iterations", o.max_iterations},
          {"converge_m", o.converge},
          {"alpha", o.alpha},
          {"order", to_string(o.ordering)},
          {"model", to_string(o.model)},
          {"t0", to_string(o.t0)},
          {"print", print},
          {"numbers", to_string(o.numbering)},
          {"confidence", o.confidence},
          {"ellipses", to_string(o.ellipses)}};
}

Json allocation_json(const Deck& deck) {
  Json counts = Json::array();
  for (int c = 0; c < kCategories; ++c) counts.push_back(deck.allocation.count(c));
  return {{"scheme", deck.scheme_code()},
          {"source", deck.allocation_source == AllocationSource::Controls ? "control records"
                     : deck.allocation_source == AllocationSource::Scheme ? "*AS*"
                                                                          : "default"},
          {"parameters_per_category", counts},
          {"parameters", deck.allocation.total()}};
}

Json chi_square_json(const std::optional<ChiSquareTest>& test) {
  if (!test) return nullptr;
  return {{"statistic", test->statistic},
          {"df", test->df},
          {"lower", test->lower},
          {"upper", test->upper},
          {"alpha", test->alpha},
          {"accepted", test->accepted},
          {"one_sided_upper", test->one_sided_upper},
          {"one_sided_accepted", test->one_sided_accepted}};
}

// The large arrays of an adjustment, one row at a time: the rows are made, written and freed
// one by one when the document is streamed (JsonStream).
template <typename Rows, typename Row>
void put_rows(JsonSink& sink, std::string_view key, const Rows& rows, Row row) {
  sink.open_array(key);
  for (const auto& r : rows) sink.put(row(r));
  sink.close();
}

// The largest arrays, whose rows are written member by member (put_row opens, fills and closes
// each): a row made as a Json of its own (an ordered map of its members, allocated, filled,
// written and freed) took about half the time of writing a 100 x 100 grid's JSON.
template <typename Rows, typename PutRow>
void stream_rows(JsonSink& sink, std::string_view key, const Rows& rows, PutRow put_row) {
  sink.open_array(key);
  for (const auto& r : rows) put_row(sink, r);
  sink.close();
}

Json iteration_json(const Deck& deck, const AdjustmentResult& result, const IterationRecord& r) {
  return {{"number", r.number},
          {"largest_correction_m", r.largest_correction},
          {"largest_unknown", describe_unknown(deck, result.unknowns, r.largest_unknown)},
          {"largest_unknown_id", unknown_json(deck, result.unknowns, r.largest_unknown)},
          {"vtpv", r.vtpv},
          {"degrees_of_freedom", r.degrees_of_freedom},
          {"variance_of_unit_weight", value_or_null(r.variance_of_unit_weight)}};
}

Json station_json(const AdjustedStation& s) {
  return {{"ssn", s.ssn},
          {"name", s.name},
          {"latitude_deg", degrees(s.latitude)},
          {"longitude_deg", degrees(s.longitude)},
          {"elevation_m", s.elevation},
          {"shift_north_m", s.shift_north},
          {"shift_east_m", s.shift_east},
          {"shift_up_m", s.shift_up},
          {"sd_north_m", s.sd_north},
          {"sd_east_m", s.sd_east},
          {"sd_up_m", s.sd_up},
          {"held", s.held},
          {"new", s.is_new}};
}

Json parameter_json(const ObservationModel& model, const AdjustedParameter& p) {
  return {{"category", p.category + 1},
          {"number", p.number},
          {"unit", unit_text(model.term(p.category).unit)},
          {"value", p.value},
          {"sd", p.sd},
          {"value_over_sd", value_or_null(p.normalized())},
          {"legs", p.legs}};
}

void put_residual(JsonSink& sink, const ObservationReport& o) {
  sink.open_object();
  sink.put("number", o.number);
  sink.put("kind", kind_name(o.kind));
  sink.put("leg", value_or_null(o.leg));
  sink.put("from", value_or_null(o.from));
  sink.put("to", value_or_null(o.to));
  if (o.kind == ObservationKind::ParameterWeight) {
    sink.put("component", "parameter");
    sink.put("category", o.category + 1);
    sink.put("parameter", o.parameter);
  } else {
    sink.put("component", to_string(o.component));
  }
  sink.put("v", o.v);
  sink.put("sd_v", o.sd_v);
  sink.put("v_over_sd", value_or_null(o.v_over_sd));
  sink.put("redundancy", o.redundancy);
  sink.put("deck_line", o.line);
  sink.close();
}

Json scheme_json(const StudyRow& r) {
  Json j;
  j["scheme"] = r.code;
  j["degrees_of_freedom"] = r.degrees_of_freedom;
  j["vtpv"] = r.vtpv;
  j["variance_of_unit_weight"] = value_or_null(r.variance_of_unit_weight);
  j["chi_square_accepted"] = r.chi_square ? Json(r.chi_square->accepted) : Json(nullptr);
  j["min_ratio_shift"] = nullptr;
  if (r.min_shift && !r.min_shift->ratio.unbounded())
    j["min_ratio_shift"] = r.min_shift->ratio.denominator;
  if (r.failed) j["failure"] = r.failure;
  return j;
}

Json json_ratio(RelativeAccuracy accuracy) {
  if (accuracy.unbounded()) return nullptr;
  return accuracy.denominator;
}

Json poorly_determined_json(const Deck& deck, const AdjustmentResult& result,
                            const PoorlyDetermined& p) {
  return {{"unknown", p.description},
          {"unknown_id", unknown_json(deck, result.unknowns, p.unknown)},
          {"determinacy", p.determinacy},
          {"pivot_ratio", p.pivot_ratio}};
}

void put_line_accuracy(JsonSink& sink, const Deck& deck, const LineResult& r) {
  const LineAccuracy& a = r.accuracy;
  sink.open_object();
  sink.put("from", deck.network.stations[r.line.from].ssn);
  sink.put("to", deck.network.stations[r.line.to].ssn);
  sink.put("length_m", a.length);
  sink.put("sd_m", a.sd);
  sink.put("ratio_propagated", json_ratio(a.propagated));
  sink.put("shift_m", a.shift);
  sink.put("ratio_shift", json_ratio(a.from_shift));
  sink.put("three_sigma_m", a.three_sigma);
  sink.put("sd_posterior_m", a.sd_posterior);
  sink.put("ratio_propagated_posterior", json_ratio(a.propagated_posterior));
  sink.close();
}

// The members of adjustment_json(), into the object open in `sink`.
void put_adjustment(JsonSink& sink, const Deck& deck, const AdjustmentResult& result) {
  const ObservationCounts counts = count_observations(result);
  sink.put("scheme", deck.scheme_code());
  sink.put("converged", result.converged);
  sink.put("iterations", result.iterations.size());
  sink.put("observations", result.observation_count());
  sink.put("observation_counts", {{"inertial_differences", counts.inertial_differences},
                                  {"held_coordinates", counts.held_coordinates},
                                  {"parameter_weights", counts.parameter_weights}});
  sink.put("unknowns", result.unknown_count());
  sink.put("unknown_counts", {{"coordinates", result.unknowns.station_unknowns()},
                              {"parameters", result.unknowns.parameter_unknowns()}});
  sink.put("degrees_of_freedom", result.degrees_of_freedom);
  sink.put("vtpv", result.vtpv);
  sink.put("a_priori_variance", result.a_priori_variance);
  sink.put("variance_of_unit_weight", value_or_null(result.variance_of_unit_weight));
  sink.put("chi_square", chi_square_json(result.chi_square));
  put_rows(sink, "iteration_log", result.iterations,
           [&](const IterationRecord& r) { return iteration_json(deck, result, r); });
  put_rows(sink, "stations", adjusted_stations(deck, result), station_json);
  const ObservationModel& model = observation_model(deck.options.model);
  put_rows(sink, "parameters", adjusted_parameters(deck, result),
           [&](const AdjustedParameter& p) { return parameter_json(model, p); });
  stream_rows(sink, "residuals", observation_reports(deck, result), put_residual);
  put_rows(sink, "poorly_determined", result.poorly_determined,
           [&](const PoorlyDetermined& p) { return poorly_determined_json(deck, result, p); });
}

// The members of add_accuracy_json(), into the object open in `sink`.
void put_accuracy(JsonSink& sink, const Deck& deck, const AccuracyAnalysis& analysis) {
  stream_rows(sink, "length_relative_accuracies", analysis.lines,
              [&](JsonSink& out, const LineResult& r) { put_line_accuracy(out, deck, r); });
  if (!analysis.summary) {
    sink.put("min_ratio_propagated", nullptr);
    sink.put("min_ratio_shift", nullptr);
    sink.put("fgcc_class", nullptr);
    return;
  }
  const AccuracySummary& s = *analysis.summary;
  const auto line_of = [&](const MinimumAccuracy& m) {
    const Line& line = analysis.lines[m.line].line;
    return Json{{"from", deck.network.stations[line.from].ssn},
                {"to", deck.network.stations[line.to].ssn},
                {"fgcc_class", std::string(m.fgcc.words())}};
  };
  sink.put("min_ratio_propagated", json_ratio(s.propagated.accuracy));
  sink.put("min_ratio_shift", json_ratio(s.from_shift.accuracy));
  sink.put("min_ratio_propagated_posterior", json_ratio(s.propagated_posterior.accuracy));
  sink.put("min_propagated_line", line_of(s.propagated));
  sink.put("min_shift_line", line_of(s.from_shift));
  const MinimumAccuracy& worst =
      s.from_shift.accuracy < s.propagated.accuracy ? s.from_shift : s.propagated;
  sink.put("fgcc_class", std::string(worst.fgcc.words()));
}

// study_json() as it is produced.
void put_study(JsonSink& sink, const Study& study) {
  sink.open_object();
  put_rows(sink, "schemes", study.rows, scheme_json);
  put_rows(sink, "f_tests", study.comparisons, [&](const StudyComparison& k) {
    return Json{{"fine", study.rows[k.fine].code},
                {"coarse", study.rows[k.coarse].code},
                {"statistic", k.test.statistic},
                {"probability", k.test.probability}};
  });
  sink.put("preferred",
           study.preferred.scheme ? Json(study.rows[*study.preferred.scheme].code) : Json());
  put_rows(sink, "indistinguishable", study.preferred.indistinguishable,
           [&](std::size_t i) { return Json(study.rows[i].code); });
  sink.put("nesting", study.basis == NestingBasis::Allocations ? "allocations" : "letters");
  // The confidence set of the study's finest scheme (null: failed or not nested in it).
  sink.put("confidence_set_finest", study.finest ? Json(study.rows[*study.finest].code) : Json());
  put_rows(sink, "in_confidence_set", study.in_confidence_set,
           [](const std::optional<bool>& in) { return value_or_null(in); });
  sink.close();
}

}  // namespace

Json deck_json(const Deck& deck) {
  const Network& n = deck.network;
  const Ellipsoid& e = deck.ellipsoid;
  return {{"title", deck.title},
          {"ellipsoid",
           {{"name", e.name()}, {"a_m", e.a()}, {"inverse_flattening", e.inverse_flattening()}}},
          {"stations", n.stations.size()},
          {"known_stations", n.known_station_count()},
          {"new_stations", n.new_station_count()},
          {"held_stations", n.held.size()},
          {"legs", n.legs.size()},
          {"runs", n.runs.size()},
          {"allocation", allocation_json(deck)},
          {"options", options_json(deck.options)}};
}

Json adjustment_json(const Deck& deck, const AdjustmentResult& result) {
  JsonTree tree;
  tree.open_object();
  put_adjustment(tree, deck, result);
  tree.close();
  return tree.take();
}

void add_accuracy_json(Json& adjustment, const Deck& deck, const AccuracyAnalysis& analysis) {
  JsonTree tree;
  tree.open_object();
  put_accuracy(tree, deck, analysis);
  tree.close();
  Json members = tree.take();
  for (auto it = members.begin(); it != members.end(); ++it)
    adjustment[it.key()] = std::move(it.value());
}

Json correlations_json(const Deck& deck, const AdjustmentResult& result,
                       const ParameterCorrelations& correlations) {
  Json blocks = Json::array();
  for (const CorrelationBlock& block : correlations.blocks) {
    Json labels = Json::array(), legs = Json::array(), matrix = Json::array();
    for (int u : block.unknowns) labels.push_back(parameter_label(result.unknowns, u));
    for (std::size_t leg : block.legs) legs.push_back(deck.network.legs[leg].number);
    for (Eigen::Index a = 0; a < block.matrix.rows(); ++a) {
      Json row = Json::array();
      for (Eigen::Index b = 0; b < block.matrix.cols(); ++b) row.push_back(block.matrix(a, b));
      matrix.push_back(std::move(row));
    }
    blocks.push_back({{"parameters", labels}, {"legs", legs}, {"matrix", matrix}});
  }
  return {{"full", correlations.full}, {"blocks", blocks}};
}

Json ordering_json(const OrderingReport& report, bool print_time) {
  Json j;
  j["method"] = report.method;
  j["unknowns"] = report.unknowns;
  j["nonzeros"] = report.nonzeros;
  j["profile"] = {{"before", report.profile_before}, {"after", report.profile_after}};
  j["half_bandwidth"] = {{"before", report.bandwidth_before}, {"after", report.bandwidth_after}};
  j["factor_nonzeros"] = report.factor_nonzeros;
  if (report.covariance_factor_nonzeros)
    j["covariance_factor"] = {{"method", report.covariance_ordering},
                              {"factor_nonzeros", *report.covariance_factor_nonzeros}};
  if (!report.candidates.empty()) {
    j["requested"] = report.requested;
    Json candidates = Json::array();
    for (const OrderingCandidate& c : report.candidates)
      // Counts, which CHOLMOD's analysis gives as doubles: integers in the JSON (8659, not
      // 8659.0), exact below 2^53.
      candidates.push_back({{"method", c.name},
                            {"factor_nonzeros", std::llround(c.factor_nonzeros)},
                            {"flops", std::llround(c.flops)}});
    j["candidates"] = candidates;
  }
  if (report.profile_banker && report.bandwidth_banker)
    j["banker"] = {{"profile", *report.profile_banker},
                   {"half_bandwidth", *report.bandwidth_banker}};
  if (print_time) j["seconds"] = report.seconds;
  return j;
}

Json study_json(const Study& study) {
  JsonTree tree;
  put_study(tree, study);
  return tree.take();
}

/// `plan`: the design's propagated minimum and class, the simulations and the classes reached.
Json plan_json(const AccuracyAnalysis& design, const SurveyPlan& plan) {
  Json j;
  j["readings"] = plan.readings_given ? "given" : "noise-free";
  j["min_ratio_propagated"] = nullptr;
  j["fgcc_class"] = nullptr;
  if (design.summary) {
    const RelativeAccuracy a = design.summary->propagated.accuracy;
    if (!a.unbounded()) j["min_ratio_propagated"] = a.denominator;
    j["fgcc_class"] = std::string(design.summary->propagated.fgcc.words());
  }
  j["error_model"] = plan.error_model;
  j["simulations"] = Json::array();
  for (const SimulatedSurvey& s : plan.simulations) {
    Json k;
    k["seed"] = s.seed;
    k["adjusted"] = s.adjusted;
    if (!s.adjusted) k["failure"] = s.failure;
    k["converged"] = s.converged;
    k["variance_of_unit_weight"] =
        s.variance_of_unit_weight ? Json(*s.variance_of_unit_weight) : Json();
    k["chi_square_accepted"] = s.chi_square_accepted ? Json(*s.chi_square_accepted) : Json();
    k["min_ratio_shift"] = s.min_ratio_shift && !s.min_ratio_shift->unbounded()
                               ? Json(s.min_ratio_shift->denominator)
                               : Json();
    k["fgcc_class"] = std::string(s.fgcc_class.words());
    j["simulations"].push_back(std::move(k));
  }
  j["classes"] = Json::array();
  for (const ClassReached& c : plan.classes)
    j["classes"].push_back({{"fgcc_class", std::string(c.fgcc_class.words())},
                            {"predicted", c.predicted},
                            {"simulated", c.surveys}});
  return j;
}

// The level and variance of unit weight of error_ellipses and relative_ellipses (1.2).
Json confidence_json(const ConfidenceLevel& level) {
  return {{"confidence", level.probability},
          {"variance", variance_name(level)},
          {"variance_of_unit_weight", level.unit_variance},
          {"degrees_of_freedom", level.a_posteriori() ? Json(level.degrees_of_freedom) : Json()},
          {"ellipse_factor", level.ellipse_factor()},
          {"interval_factor", level.interval_factor()},
          {"a_posteriori_unavailable", level.a_posteriori_unavailable}};
}

// FGDC-STD-007.2-1998, beside the FGCC classes of "accuracy" (fgdc_accuracy.hpp).
Json fgdc_accuracy_json(const FgdcAccuracies& a) {
  Json stations = Json::array();
  for (const FgdcStationAccuracy& s : a.stations)
    stations.push_back(
        {{"ssn", s.ssn}, {"network_cm", s.network_cm}, {"local_cm", value_or_null(s.local_cm)}});
  Json lines = Json::array();
  for (const FgdcLineAccuracy& l : a.lines)
    lines.push_back({{"from", l.from_ssn}, {"to", l.to_ssn}, {"local_cm", l.local_cm}});
  return {{"standard", "FGDC-STD-007.2-1998"},
          {"confidence", 0.95},
          {"unit", "cm"},
          {"stations", std::move(stations)},
          {"lines", std::move(lines)}};
}

namespace {

// The adjustment without the far readings, made when the deck as read did not converge
// (FarReadingTrial), and each of them tested back in. A reading's test members are null when
// no test was made (the trial did not converge) or the reading is not testable.
Json far_reading_trial_json(const FarReadingTrial& t) {
  const bool tested = !t.tests.empty();
  Json readings = Json::array();
  for (std::size_t k = 0; k < t.readings.size(); ++k) {
    const FarReadingTrial::Reading& x = t.readings[k];
    const ReadingTest* test = k < t.tests.size() ? &t.tests[k] : nullptr;
    const bool has_statistic = test && test->testable;
    const bool kept_out =
        std::find(t.kept_out.begin(), t.kept_out.end(), x.line) != t.kept_out.end();
    readings.push_back({{"deck_line", x.line},
                        {"sequence", x.sequence},
                        {"ssn", x.ssn},
                        {"leg", x.leg_number},
                        {"testable", test ? Json(test->testable) : Json()},
                        {"statistic", has_statistic ? Json(test->statistic) : Json()},
                        {"critical_value", tested ? Json(t.level.critical_q) : Json()},
                        {"rejected", has_statistic ? Json(test->rejected) : Json()},
                        {"kept_out", kept_out}});
  }
  const bool made = t.failure.empty();
  return {{"deck_as_read_converged", false},
          {"iterations_as_read", t.deck_iterations},
          {"converged_without", t.converged},
          {"iterations_without", made ? Json(t.iterations) : Json()},
          {"failure", made ? Json() : Json(t.failure)},
          {"alpha_reading", tested ? Json(t.level.alpha_q) : Json()},
          {"adopted", t.adopted},
          {"put_back_failed", t.put_back_failed.empty() ? Json() : Json(t.put_back_failed)},
          {"readings", std::move(readings)}};
}

}  // namespace

namespace {

// The whole document of a run, member by member; the large arrays row by row.
void put_results(JsonSink& sink, const Deck& deck, const RunResults& results, bool print_times) {
  const AdjustmentResult& main = results.adjustment;
  sink.open_object();
  const Json head = document_head();
  for (auto it = head.begin(); it != head.end(); ++it) sink.put(it.key(), it.value());
  sink.put("deck", deck_json(deck));
  sink.open_array("adjustments");
  sink.open_object();
  put_adjustment(sink, deck, main);
  put_accuracy(sink, deck, results.accuracy);
  if (results.correlations.has_value())
    sink.put("correlations", correlations_json(deck, main, *results.correlations));
  sink.put("ordering", ordering_json(main.ordering_report, print_times));
  sink.put("ellipses", confidence_json(results.confidence));
  sink.key("error_ellipses");
  put_error_ellipses(sink, results.station_quality);
  sink.key("relative_ellipses");
  put_relative_ellipses(sink, results.relative_quality);
  sink.put("fgdc_accuracy", fgdc_accuracy_json(results.fgdc));
  if (results.projected) {
    const ProjectedCoordinates& p = *results.projected;
    sink.open_object("projected_coordinates");
    sink.put("crs", p.crs);
    sink.put("name", p.name);
    sink.put("unit", p.unit);
    sink.put("operation", p.operation);
    sink.open_array("stations");
    for (std::size_t k = 0; k < p.positions.size() && k < results.station_quality.size(); ++k)
      sink.put({{"ssn", results.station_quality[k].ssn},
                {"easting", p.positions[k].easting},
                {"northing", p.positions[k].northing},
                {"convergence_deg", p.positions[k].convergence_deg},
                {"scale_factor", p.positions[k].scale_factor}});
    sink.close();
    sink.close();
  }
  sink.put("closures", closures_json(results.checks));
  sink.put("run_comparisons", run_comparisons_json(results.checks));
  put_rows(sink, "geometry", results.geometry,
           [](const CollinearHeldStations& note) { return Json(note.words); });
  if (results.blunders.has_value()) {
    sink.key("blunder_detection");
    put_blunder_detection(sink, deck, *results.blunders);
    sink.key("reliability");
    put_reliability(sink, *results.blunders);
    sink.put("external_reliability", external_reliability_json(*results.blunders));
  }
  if (results.robust.has_value()) sink.put("robust", robust_json(*results.robust));
  if (results.variance_components.has_value())
    sink.put("variance_components", variance_components_json(*results.variance_components));
  sink.close();  // the adjustment
  sink.close();  // "adjustments"
  if (results.study.has_value()) {
    sink.key("study");
    put_study(sink, *results.study);
  }
  sink.put("warnings", warnings_json(results.checks.warnings));
  put_rows(sink, "unobserved_stations", results.checks.unobserved,
           [](int ssn) { return Json(ssn); });
  if (results.without_far_readings)
    sink.put("far_reading_trial", far_reading_trial_json(*results.without_far_readings));
  if (results.plan.has_value()) sink.put("plan", plan_json(results.accuracy, *results.plan));
  if (results.search.has_value()) sink.put("search", search_json(*results.search));
  sink.close();
}

}  // namespace

Json results_json(const Deck& deck, const RunResults& results, bool print_times) {
  JsonTree tree;
  put_results(tree, deck, results, print_times);
  return tree.take();
}

void write_results_json(std::ostream& out, const Deck& deck, const RunResults& results,
                        bool print_times) {
  JsonStream stream(out);
  put_results(stream, deck, results, print_times);
  stream.finish();
}

Json document_head() {
  return {
      {"program", "inertc"}, {"version", INERTC_VERSION}, {"format_version", kJsonFormatVersion}};
}

Json compare_json(const Study& study) {
  Json document = document_head();
  document["study"] = study_json(study);
  return document;
}

void write_json(std::ostream& out, const Json& document) {
  JsonStream stream(out);
  stream.put(document);
  stream.finish();
}

}  // namespace inertc
