#include "inertc/report/json_quality.hpp"

#include <utility>

#include "inertc/adjustment/error_ellipse.hpp"
#include "inertc/adjustment/position_quality.hpp"
#include "inertc/deck/observation_model.hpp"
#include "inertc/quality/data_snooping.hpp"
#include "inertc/quality/reading_tests.hpp"
#include "inertc/quality/robust_estimation.hpp"
#include "inertc/quality/variance_components.hpp"

namespace inertc {

namespace {

// The members every ellipse row has, into the row open in `sink`.
void put_ellipse_members(JsonSink& sink, const PositionQuality& q) {
  sink.put("semi_major_m", q.standard.semi_major);
  sink.put("semi_minor_m", q.standard.semi_minor);
  sink.put("azimuth_deg", q.standard.azimuth_degrees());
  // The members named 95 keep their name's level (format 1.1) at every CONFIDENCE; the
  // confidence_* ones are at the level in force (the JSON's ellipses.confidence).
  const ErrorEllipse at95 = q.ellipse_at(0.95);
  sink.put("semi_major_95_m", at95.semi_major);
  sink.put("semi_minor_95_m", at95.semi_minor);
  sink.put("sd_up_m", q.sd_up);
  sink.put("up_95_m", q.up_interval_at(0.95));
  sink.put("confidence_semi_major_m", q.confidence.semi_major);
  sink.put("confidence_semi_minor_m", q.confidence.semi_minor);
  sink.put("confidence_up_m", q.up_interval);
}

// The members that name a reading and say whether it is testable, first in each of its rows.
void put_reading_names(JsonSink& sink, const ReadingTest& t) {
  sink.put("deck_line", t.line);
  sink.put("sequence", t.sequence);
  sink.put("ssn", t.ssn);
  sink.put("leg", t.leg_number);
  sink.put("testable", t.testable);
}

}  // namespace

void put_error_ellipses(JsonSink& sink, const std::vector<StationQuality>& stations) {
  sink.open_array();
  for (const StationQuality& s : stations) {
    sink.open_object();
    sink.put("ssn", s.ssn);
    put_ellipse_members(sink, s.quality);
    Json covariance = Json::array();
    for (int r = 0; r < 3; ++r)
      covariance.push_back(
          {s.quality.covariance(r, 0), s.quality.covariance(r, 1), s.quality.covariance(r, 2)});
    sink.put("covariance_neu_m2", std::move(covariance));
    sink.close();
  }
  sink.close();
}

void put_relative_ellipses(JsonSink& sink, const std::vector<RelativeQuality>& lines) {
  sink.open_array();
  for (const RelativeQuality& r : lines) {
    sink.open_object();
    sink.put("from", r.from_ssn);
    sink.put("to", r.to_ssn);
    put_ellipse_members(sink, r.quality);
    sink.close();
  }
  sink.close();
}

Json closures_json(const DeckChecks& checks) {
  Json list = Json::array();
  for (const LegClosure& c : checks.closures) {
    Json j;
    j["leg"] = c.leg;
    j["ssn"] = c.ssn;
    j["deck_line"] = c.deck_line;
    j["sequence"] = c.sequence;
    j["north_m"] = c.north;
    j["east_m"] = c.east;
    j["up_m"] = c.up;
    j["length_m"] = c.length;
    j["ppm"] = value_or_null(c.ppm);
    list.push_back(std::move(j));
  }
  return list;
}

Json run_comparisons_json(const DeckChecks& checks) {
  Json list = Json::array();
  for (const RunComparison& r : checks.run_comparisons) {
    Json j;
    j["run"] = r.run;
    j["forward_leg"] = r.forward_leg;
    j["reverse_leg"] = r.reverse_leg;
    j["ssn"] = r.ssn;
    j["north_m"] = r.north;
    j["east_m"] = r.east;
    j["up_m"] = r.up;
    list.push_back(std::move(j));
  }
  return list;
}

Json warnings_json(const std::vector<DeckWarning>& warnings) {
  Json list = Json::array();
  for (const DeckWarning& w : warnings) {
    Json j;
    j["kind"] = to_string(w.kind);
    j["deck_line"] = w.deck_line;
    j["sequence"] = w.sequence;
    j["ssn"] = w.ssn;
    j["message"] = w.message;
    list.push_back(std::move(j));
  }
  return list;
}

void put_blunder_detection(JsonSink& sink, const Deck& deck, const SnoopingResult& s) {
  const BMethodLevels& b = s.tests.levels;
  sink.open_object();
  sink.put("alpha0", b.alpha0);
  sink.put("beta0", b.beta0);
  sink.put("lambda0", b.lambda0);
  sink.put("critical_w", b.critical_w);
  sink.put("critical_tau", value_or_null(s.tests.tau_critical));
  sink.put("q", b.q);
  sink.put("alpha_q", b.alpha_q);
  sink.put("critical_q", b.critical_q);
  sink.put("critical_f", value_or_null(s.tests.f_critical));
  sink.put("readings_tested", s.tests.testable_count());
  sink.put("rejected_first_round", s.tests.rejected_count());
  sink.put("expected_rejections", s.tests.expected_rejections());
  sink.put("snoop", to_string(deck.options.snoop));
  Json simulations = nullptr;
  if (s.level.simulations > 0) simulations = s.level.simulations;
  sink.put("level", {{"mode", to_string(s.level.mode)},
                     {"alpha_family", s.level.alpha_family},
                     {"alpha_reading", b.alpha_q},
                     {"readings_tested", s.level.tested},
                     {"per_reading_alpha_q", s.level.per_reading.alpha_q},
                     {"per_reading_critical_q", s.level.per_reading.critical_q},
                     {"simulations", simulations}});
  sink.put("suspect_limit", s.suspect_limit);
  const auto listed = [](const std::vector<Suspect>& rows) {
    Json out = Json::array();
    for (const Suspect& x : rows)
      out.push_back(
          {{"deck_line", x.line},
           {"sequence", x.sequence},
           {"ssn", x.ssn},
           {"leg", x.leg_number},
           {"round", x.round},
           {"statistic", x.statistic},
           {"critical_value", x.critical},
           {"p_value", x.p_value},
           {"p_value_family", x.p_value_family},
           {"f_statistic", value_or_null(x.f_statistic)},
           {"blunder_north_m", x.blunder[0]},
           {"blunder_east_m", x.blunder[1]},
           {"blunder_up_m", x.blunder[2]},
           {"blunder_sd_m",
            {{"north", x.blunder_sd[0]}, {"east", x.blunder_sd[1]}, {"up", x.blunder_sd[2]}}},
           {"left_out", x.left_out}});
    return out;
  };
  sink.put("suspects", listed(s.suspects));
  sink.put("flagged", listed(s.flagged));
  sink.put("stopped", s.stopped.empty() ? Json(nullptr) : Json(s.stopped));
  if (s.cleaned_summary) {
    const CleanedSummary& c = *s.cleaned_summary;
    Json w;
    w["degrees_of_freedom"] = c.degrees_of_freedom;
    w["vtpv"] = c.vtpv;
    w["variance_of_unit_weight"] =
        c.variance_of_unit_weight ? Json(*c.variance_of_unit_weight) : Json(nullptr);
    w["chi_square_accepted"] = c.chi_square ? Json(c.chi_square->accepted) : Json(nullptr);
    sink.put("without_suspects", std::move(w));
  } else {
    sink.put("without_suspects", nullptr);
  }
  // One row per reading and per difference, member by member: no Json is made for a row.
  sink.open_array("readings");
  for (const ReadingTest& t : s.tests.readings) {
    sink.open_object();
    put_reading_names(sink, t);
    sink.put("statistic", t.testable ? Json(t.statistic) : Json(nullptr));
    sink.put("f_statistic", t.testable ? value_or_null(t.f_statistic) : Json(nullptr));
    sink.put("rejected", t.rejected);
    sink.put("blunder_north_m", t.blunder[0]);
    sink.put("blunder_east_m", t.blunder[1]);
    sink.put("blunder_up_m", t.blunder[2]);
    sink.close();
  }
  sink.close();
  sink.open_array("differences");
  for (const DifferenceTest& d : s.tests.differences) {
    sink.open_object();
    sink.put("leg", d.leg_number);
    sink.put("from", d.from_ssn);
    sink.put("to", d.to_ssn);
    sink.put("component", to_string(d.component));
    sink.put("w", value_or_null(d.w));
    sink.put("tau", value_or_null(d.tau));
    sink.put("w_rejected", d.w_rejected);
    sink.put("tau_rejected", d.tau_rejected);
    sink.put("mdb_m", value_or_null(d.mdb));
    sink.close();
  }
  sink.close();
  sink.close();
}

void put_reliability(JsonSink& sink, const SnoopingResult& s) {
  sink.open_array();
  for (std::size_t i = 0; i < s.tests.readings.size(); ++i) {
    const ReadingTest& t = s.tests.readings[i];
    sink.open_object();
    put_reading_names(sink, t);
    if (t.testable) {
      const ExternalReliability& e = s.external.readings[i];
      sink.put("mdb_m", t.mdb);
      sink.put("mdb_north_m", t.mdb_extent[0]);
      sink.put("mdb_east_m", t.mdb_extent[1]);
      sink.put("mdb_up_m", t.mdb_extent[2]);
      sink.put("mdb_vector_m", {t.mdb_vector[0], t.mdb_vector[1], t.mdb_vector[2]});
      sink.put("bias_to_noise_ratio", t.bias_to_noise);
      sink.put("external_coordinate_m", e.coordinate);
      sink.put("external_ssn", e.station_ssn);
      sink.put("external_component", to_string(e.component));
      sink.put("external_length_ratio", e.line ? Json(e.length_ratio) : Json(nullptr));
      sink.put("external_line",
               e.line ? Json({{"from", e.line_from_ssn}, {"to", e.line_to_ssn}}) : Json(nullptr));
    } else {
      sink.put("mdb_m", nullptr);
    }
    sink.close();
  }
  sink.close();
}

Json external_reliability_json(const SnoopingResult& s) {
  const ExternalReliabilities& e = s.external;
  Json out;
  out["option"] = to_string(e.method);
  out["method"] = e.exact ? "exact" : "bound";
  out["testable_readings"] = e.testable;
  out["exact_limit"] = kExactExternalReadings;
  if (!e.exact) {
    out["largest_coordinate_sd_m"] = e.scale.coordinate;
    out["largest_coordinate_sd_ssn"] = e.scale.station_ssn;
    out["largest_coordinate_sd_component"] = to_string(e.scale.component);
    out["largest_length_sd_ratio"] = e.scale.line ? Json(e.scale.length_ratio) : Json(nullptr);
    out["largest_length_sd_line"] =
        e.scale.line ? Json({{"from", e.scale.line_from_ssn}, {"to", e.scale.line_to_ssn}})
                     : Json(nullptr);
  }
  return out;
}

Json variance_components_json(const VarianceEstimation& e) {
  Json out = Json::array();
  for (const VarianceComponent& c : e.components)
    out.push_back({{"group", c.name},
                   {"component", to_string(c.group.component)},
                   {"observations", c.observations},
                   {"redundancy", c.redundancy},
                   {"factor", c.factor},
                   {"factor_sd", c.factor_sd},
                   {"applied", c.applied},
                   {"sd", c.sd_estimated},
                   {"sd_a_priori", c.sd_a_priori}});
  return out;
}

Json robust_json(const RobustResult& r) {
  Json j;
  j["estimator"] = to_string(r.estimator);
  j["critical_q"] = r.critical;
  j["converged"] = r.converged;
  j["stopped"] = r.stopped.empty() ? Json(nullptr) : Json(r.stopped);
  j["readings_tested"] = r.tested;
  j["vtpv"] = r.vtpv;
  Json iterations = Json::array();
  for (const RobustIteration& it : r.iterations)
    iterations.push_back({{"number", it.number},
                          {"down_weighted", it.down_weighted},
                          {"largest_change", it.largest_change},
                          {"vtpv", it.vtpv}});
  j["iterations"] = std::move(iterations);
  Json readings = Json::array();
  for (const RobustReading& x : r.readings)
    readings.push_back({{"deck_line", x.line},
                        {"sequence", x.sequence},
                        {"ssn", x.ssn},
                        {"leg", x.leg_number},
                        {"weight", x.weight},
                        {"statistic", x.statistic},
                        {"blunder_north_m", x.blunder[0]},
                        {"blunder_east_m", x.blunder[1]},
                        {"blunder_up_m", x.blunder[2]},
                        {"also_suspect", x.also_suspect}});
  j["readings"] = std::move(readings);
  const auto ssn_or_null = [](int ssn) { return ssn != 0 ? Json(ssn) : Json(nullptr); };
  j["largest_shift_m"] = {{"horizontal", r.largest_horizontal_shift},
                          {"horizontal_ssn", ssn_or_null(r.largest_horizontal_ssn)},
                          {"vertical", r.largest_vertical_shift},
                          {"vertical_ssn", ssn_or_null(r.largest_vertical_ssn)}};
  return j;
}

}  // namespace inertc
