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

void add_ellipse_members(Json& j, const PositionQuality& q) {
  j["semi_major_m"] = q.standard.semi_major;
  j["semi_minor_m"] = q.standard.semi_minor;
  j["azimuth_deg"] = q.standard.azimuth_degrees();
  // The members named 95 keep their name's level (format 1.1) at every CONFIDENCE; the
  // confidence_* ones are at the level in force (the JSON's ellipses.confidence).
  const ErrorEllipse at95 = q.ellipse_at(0.95);
  j["semi_major_95_m"] = at95.semi_major;
  j["semi_minor_95_m"] = at95.semi_minor;
  j["sd_up_m"] = q.sd_up;
  j["up_95_m"] = q.up_interval_at(0.95);
  j["confidence_semi_major_m"] = q.confidence.semi_major;
  j["confidence_semi_minor_m"] = q.confidence.semi_minor;
  j["confidence_up_m"] = q.up_interval;
}

}  // namespace

Json error_ellipses_json(const std::vector<StationQuality>& stations) {
  Json list = Json::array();
  for (const StationQuality& s : stations) {
    Json j;
    j["ssn"] = s.ssn;
    add_ellipse_members(j, s.quality);
    Json covariance = Json::array();
    for (int r = 0; r < 3; ++r)
      covariance.push_back(
          {s.quality.covariance(r, 0), s.quality.covariance(r, 1), s.quality.covariance(r, 2)});
    j["covariance_neu_m2"] = std::move(covariance);
    list.push_back(std::move(j));
  }
  return list;
}

Json relative_ellipses_json(const std::vector<RelativeQuality>& lines) {
  Json list = Json::array();
  for (const RelativeQuality& r : lines) {
    Json j;
    j["from"] = r.from_ssn;
    j["to"] = r.to_ssn;
    add_ellipse_members(j, r.quality);
    list.push_back(std::move(j));
  }
  return list;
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

Json blunder_detection_json(const Deck& deck, const SnoopingResult& s) {
  const BMethodLevels& b = s.tests.levels;
  Json j;
  j["alpha0"] = b.alpha0;
  j["beta0"] = b.beta0;
  j["lambda0"] = b.lambda0;
  j["critical_w"] = b.critical_w;
  j["critical_tau"] = value_or_null(s.tests.tau_critical);
  j["q"] = b.q;
  j["alpha_q"] = b.alpha_q;
  j["critical_q"] = b.critical_q;
  j["critical_f"] = value_or_null(s.tests.f_critical);
  j["readings_tested"] = s.tests.testable_count();
  j["rejected_first_round"] = s.tests.rejected_count();
  j["expected_rejections"] = s.tests.expected_rejections();
  j["snoop"] = to_string(deck.options.snoop);
  Json simulations = nullptr;
  if (s.level.simulations > 0) simulations = s.level.simulations;
  j["level"] = {{"mode", to_string(s.level.mode)},
                {"alpha_family", s.level.alpha_family},
                {"alpha_reading", b.alpha_q},
                {"readings_tested", s.level.tested},
                {"per_reading_alpha_q", s.level.per_reading.alpha_q},
                {"per_reading_critical_q", s.level.per_reading.critical_q},
                {"simulations", simulations}};
  j["suspect_limit"] = s.suspect_limit;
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
  j["suspects"] = listed(s.suspects);
  j["flagged"] = listed(s.flagged);
  j["stopped"] = s.stopped.empty() ? Json(nullptr) : Json(s.stopped);
  if (s.cleaned_summary) {
    const CleanedSummary& c = *s.cleaned_summary;
    Json w;
    w["degrees_of_freedom"] = c.degrees_of_freedom;
    w["vtpv"] = c.vtpv;
    w["variance_of_unit_weight"] =
        c.variance_of_unit_weight ? Json(*c.variance_of_unit_weight) : Json(nullptr);
    w["chi_square_accepted"] = c.chi_square ? Json(c.chi_square->accepted) : Json(nullptr);
    j["without_suspects"] = std::move(w);
  } else {
    j["without_suspects"] = nullptr;
  }
  Json readings = Json::array();
  for (const ReadingTest& t : s.tests.readings) {
    Json r;
    r["deck_line"] = t.line;
    r["sequence"] = t.sequence;
    r["ssn"] = t.ssn;
    r["leg"] = t.leg_number;
    r["testable"] = t.testable;
    r["statistic"] = t.testable ? Json(t.statistic) : Json(nullptr);
    r["f_statistic"] = t.testable ? value_or_null(t.f_statistic) : Json(nullptr);
    r["rejected"] = t.rejected;
    r["blunder_north_m"] = t.blunder[0];
    r["blunder_east_m"] = t.blunder[1];
    r["blunder_up_m"] = t.blunder[2];
    readings.push_back(std::move(r));
  }
  j["readings"] = std::move(readings);
  Json differences = Json::array();
  for (const DifferenceTest& d : s.tests.differences) {
    differences.push_back({{"leg", d.leg_number},
                           {"from", d.from_ssn},
                           {"to", d.to_ssn},
                           {"component", to_string(d.component)},
                           {"w", value_or_null(d.w)},
                           {"tau", value_or_null(d.tau)},
                           {"w_rejected", d.w_rejected},
                           {"tau_rejected", d.tau_rejected},
                           {"mdb_m", value_or_null(d.mdb)}});
  }
  j["differences"] = std::move(differences);
  return j;
}

Json reliability_json(const SnoopingResult& s) {
  Json out = Json::array();
  for (std::size_t i = 0; i < s.tests.readings.size(); ++i) {
    const ReadingTest& t = s.tests.readings[i];
    Json r;
    r["deck_line"] = t.line;
    r["sequence"] = t.sequence;
    r["ssn"] = t.ssn;
    r["leg"] = t.leg_number;
    r["testable"] = t.testable;
    if (t.testable) {
      const ExternalReliability& e = s.external.readings[i];
      r["mdb_m"] = t.mdb;
      r["mdb_north_m"] = t.mdb_extent[0];
      r["mdb_east_m"] = t.mdb_extent[1];
      r["mdb_up_m"] = t.mdb_extent[2];
      r["mdb_vector_m"] = {t.mdb_vector[0], t.mdb_vector[1], t.mdb_vector[2]};
      r["bias_to_noise_ratio"] = t.bias_to_noise;
      r["external_coordinate_m"] = e.coordinate;
      r["external_ssn"] = e.station_ssn;
      r["external_component"] = to_string(e.component);
      r["external_length_ratio"] = e.line ? Json(e.length_ratio) : Json(nullptr);
      r["external_line"] =
          e.line ? Json({{"from", e.line_from_ssn}, {"to", e.line_to_ssn}}) : Json(nullptr);
    } else {
      r["mdb_m"] = nullptr;
    }
    out.push_back(std::move(r));
  }
  return out;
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
