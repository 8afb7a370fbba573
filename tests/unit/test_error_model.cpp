// The error model of the simulator (error_model.hpp): each process checked against what it
// promises, from many draws, and the `ideal` model shown to change nothing.
#include <catch2/catch.hpp>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <numbers>
#include <set>
#include <sstream>

#include "inertc/deck/deck_writer.hpp"
#include "inertc/simulator/error_model.hpp"
#include "inertc/simulator/simulator.hpp"

using namespace inertc;

namespace {

/// Sample mean and variance.
std::pair<double, double> moments(const std::vector<double>& x) {
  double mean = 0.0;
  for (double v : x) mean += v;
  mean /= static_cast<double>(x.size());
  double var = 0.0;
  for (double v : x) var += (v - mean) * (v - mean);
  return {mean, var / static_cast<double>(x.size() - 1)};
}

/// Only the named process switched on, at the given magnitude.
ErrorModel only(const std::string& key, double value) {
  ErrorModel m;
  m.name = "test";
  set_error_magnitude(m, key, value);
  return m;
}

SimulationOptions arizona_with(const ErrorModel& errors, std::uint64_t seed = 7) {
  SimulationOptions o;
  o.seed = seed;
  o.noise = 0.0;
  o.errors = errors;
  return o;
}

}  // namespace

TEST_CASE("The ideal model changes no number of the deck", "[error_model]") {
  SimulationOptions plain;
  plain.seed = 1981;
  SimulationOptions ideal = plain;
  ideal.errors = error_model_by_name("ideal");
  CHECK(deck_text(simulate(plain).deck) == deck_text(simulate(ideal).deck));
  CHECK(truth_json(simulate(plain).truth) == truth_json(simulate(ideal).truth));
  CHECK(nlohmann::json::parse(truth_json(simulate(ideal).truth)).count("errors") == 0);
}

TEST_CASE("Presets and magnitudes are named; bad ones refused", "[error_model]") {
  CHECK(error_model_names() == std::vector<std::string>{"ideal", "thesis"});
  CHECK(error_model_by_name("thesis").name == "thesis");
  CHECK_THROWS_AS(error_model_by_name("litton"), std::invalid_argument);
  ErrorModel m;
  for (const auto& key : error_magnitude_keys()) {
    set_error_magnitude(m, key, 0.25);
    CHECK(error_magnitude(m, key) == 0.25);
  }
  CHECK_THROWS_AS(set_error_magnitude(m, "random_walk_horizontal", -1.0), std::invalid_argument);
  CHECK_THROWS_AS(set_error_magnitude(m, "reading_correlation", 1.0), std::invalid_argument);
  CHECK_THROWS_AS(set_error_magnitude(m, "field_wavelength", 0.0), std::invalid_argument);
  CHECK_THROWS_AS(set_error_magnitude(m, "no_such_key", 1.0), std::invalid_argument);
}

TEST_CASE("The position random walk grows with the time between readings", "[error_model]") {
  // Differences of the Arizona course pooled over seeds, in bins of the time between their
  // readings: the variance of each bin over its mean time is q^2 (sd = q sqrt(dt)).
  const double q = 0.01;
  std::map<int, std::vector<double>> scaled;  // bin of dt (minutes / 5) -> error / sqrt(dt)
  std::vector<double> ratio;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const Simulation sim = simulate(arizona_with(only("random_walk_horizontal", q), seed));
    for (std::size_t l = 0; l < sim.deck.network.legs.size(); ++l) {
      const auto& readings = sim.deck.network.legs[l].readings;
      for (std::size_t k = 1; k < readings.size(); ++k) {
        const double dt = readings[k].time - readings[k - 1].time;
        const auto& e = sim.truth.errors.difference_errors[l][k - 1];
        CHECK(e[2] == 0.0);  // vertical walk off
        ratio.push_back(e[0] / std::sqrt(dt));
        scaled[static_cast<int>(dt / 300.0)].push_back(e[1] / std::sqrt(dt));
      }
    }
  }
  const auto [mean, var] = moments(ratio);
  const double n = static_cast<double>(ratio.size());
  CHECK(std::abs(mean) < 4.0 * q / std::sqrt(n));
  // The variance of a normal sample's variance is 2 sigma^4 / (n - 1).
  CHECK(std::abs(var - q * q) < 4.0 * q * q * std::sqrt(2.0 / (n - 1)));
  for (const auto& [bin, values] : scaled) {
    if (values.size() < 200) continue;
    const double m = static_cast<double>(values.size());
    CHECK(std::abs(moments(values).second - q * q) < 4.0 * q * q * std::sqrt(2.0 / (m - 1)));
  }
}

TEST_CASE("Correlated reading noise: the stated sd and neighbour correlation", "[error_model]") {
  // Reading errors are the running sum of the difference errors from the starting update.
  const double sd = 0.2;
  const double rho = 0.6;
  ErrorModel m = only("reading_noise_north", sd);
  set_error_magnitude(m, "reading_correlation", rho);
  std::vector<double> e0, e1, all;
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    const Simulation sim = simulate(arizona_with(m, seed));
    for (const auto& leg : sim.truth.errors.difference_errors) {
      double reading = 0.0;
      double previous = 0.0;
      for (std::size_t k = 0; k < leg.size(); ++k) {
        CHECK(leg[k][1] == 0.0);
        reading += leg[k][0];
        all.push_back(reading);
        if (k > 0) {
          e0.push_back(previous);
          e1.push_back(reading);
        }
        previous = reading;
      }
    }
  }
  const double n = static_cast<double>(all.size());
  CHECK(std::abs(moments(all).second - sd * sd) < 4.0 * sd * sd * std::sqrt(2.0 / (n - 1)));
  double sxy = 0.0, sxx = 0.0, syy = 0.0;
  for (std::size_t i = 0; i < e0.size(); ++i) {
    sxy += e0[i] * e1[i];
    sxx += e0[i] * e0[i];
    syy += e1[i] * e1[i];
  }
  const double r = sxy / std::sqrt(sxx * syy);
  // The sampling sd of a correlation coefficient is about (1 - rho^2) / sqrt(n).
  CHECK(std::abs(r - rho) < 4.0 * (1.0 - rho * rho) / std::sqrt(static_cast<double>(e0.size())));
}

TEST_CASE("Heading variation: one value per day and axis, its sign the heading's",
          "[error_model]") {
  const Simulation sim = simulate(arizona_with(only("heading_variation_1", 1.0)));
  const auto& legs = sim.deck.network.legs;
  const auto& offsets = sim.truth.errors.leg_offsets;
  REQUIRE(offsets.size() == legs.size());
  std::map<std::pair<long, bool>, double> by_day_axis;
  std::vector<double> s1;
  for (std::size_t i = 0; i < legs.size(); ++i) {
    const double sign =
        legs[i].direction == Direction::North || legs[i].direction == Direction::East ? 1.0 : -1.0;
    const double value = sign * offsets[i][0];
    const auto key = std::pair{legs[i].date.days_since_epoch(), north_south(legs[i].direction)};
    if (auto it = by_day_axis.find(key); it != by_day_axis.end())
      CHECK(value == it->second);
    else
      by_day_axis.emplace(key, value);
    // Group 1 is S1 and S4 only; the others keep the truth scheme's values.
    for (int c : {1, 2, 4, 5, 6, 7, 8}) CHECK(offsets[i][static_cast<std::size_t>(c)] == 0.0);
    CHECK(offsets[i][3] != 0.0);
  }
  CHECK(by_day_axis.size() == 9);  // one axis flown on each of the nine days
}

TEST_CASE("Run and leg variation scatter by the stated multiple of the spreads", "[error_model]") {
  std::vector<double> run_s2, leg_s9;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    ErrorModel m = only("run_variation_2", 2.0);
    set_error_magnitude(m, "leg_variation_3", 0.5);
    const Simulation sim = simulate(arizona_with(m, seed));
    const auto& legs = sim.deck.network.legs;
    for (std::size_t i = 0; i < legs.size(); ++i) {
      if (i % 2 == 1) {
        // Both legs of a run share the run deviate.
        CHECK(sim.truth.errors.leg_offsets[i][1] == sim.truth.errors.leg_offsets[i - 1][1]);
      } else {
        run_s2.push_back(sim.truth.errors.leg_offsets[i][1]);
      }
      leg_s9.push_back(sim.truth.errors.leg_offsets[i][8]);
    }
  }
  const double s2 = 2.0 * parameter_spreads()[1];
  const double s9 = 0.5 * parameter_spreads()[8];
  const double nr = static_cast<double>(run_s2.size());
  const double nl = static_cast<double>(leg_s9.size());
  CHECK(std::abs(moments(run_s2).second - s2 * s2) < 4.0 * s2 * s2 * std::sqrt(2.0 / (nr - 1)));
  CHECK(std::abs(moments(leg_s9).second - s9 * s9) < 4.0 * s9 * s9 * std::sqrt(2.0 / (nl - 1)));
}

TEST_CASE("The position field: stated spread, smooth, the same for every leg at a place",
          "[error_model]") {
  ErrorModel m = only("field_horizontal", 0.3);
  set_error_magnitude(m, "field_wavelength", 20000.0);
  const Simulation sim = simulate(arizona_with(m, 3));
  const PositionField& field = sim.truth.errors.field;
  // Spread over a plane many wavelengths wide, sampled on a grid.
  std::vector<double> north;
  const double lat0 = field.origin_latitude;
  const double lon0 = field.origin_longitude;
  for (int i = 0; i < 200; ++i)
    for (int j = 0; j < 200; ++j)
      north.push_back(field.at(lat0 + i * 2000.0 / field.metres_per_radian_north,
                               lon0 + j * 2000.0 / field.metres_per_radian_east)[0]);
  CHECK(std::sqrt(moments(north).second) == Approx(0.3).epsilon(0.15));
  CHECK(field.at(lat0, lon0)[2] == 0.0);  // vertical amplitude 0
  // Smooth: 100 m apart, the field changes by far less than its spread.
  const double step = 100.0 / field.metres_per_radian_north;
  CHECK(std::abs(field.at(lat0 + step, lon0)[0] - field.at(lat0, lon0)[0]) < 0.03);
  // Every difference carries field(to) - field(from) at the true positions.
  const auto& legs = sim.deck.network.legs;
  for (std::size_t l = 0; l < legs.size(); ++l) {
    for (std::size_t k = 1; k < legs[l].readings.size(); ++k) {
      const int from = legs[l].readings[k - 1].ssn;
      const int to = legs[l].readings[k].ssn;
      const Station* sf = nullptr;
      const Station* st = nullptr;
      for (const auto& s : sim.truth.stations) {
        if (s.ssn == from) sf = &s;
        if (s.ssn == to) st = &s;
      }
      REQUIRE(sf);
      REQUIRE(st);
      const double expected =
          field.at(st->latitude, st->longitude)[0] - field.at(sf->latitude, sf->longitude)[0];
      CHECK(sim.truth.errors.difference_errors[l][k - 1][0] == Approx(expected).margin(1e-12));
    }
  }
}

TEST_CASE("Timing variation stretches intervals by the stated log-normal factor", "[error_model]") {
  const double sd = 0.2;
  std::vector<double> log_ratio;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const Simulation planned = simulate(arizona_with(ErrorModel{}, seed));
    const Simulation varied = simulate(arizona_with(only("timing_variation", sd), seed));
    const auto& a = planned.deck.network.legs;
    const auto& b = varied.deck.network.legs;
    REQUIRE(a.size() == b.size());
    for (std::size_t l = 0; l < a.size(); ++l) {
      CHECK(b[l].readings.front().clock >= a[l].readings.front().clock);
      if (l > 0 && b[l].date == b[l - 1].date)
        CHECK(b[l].readings.front().clock > b[l - 1].readings.back().clock);
      for (std::size_t k = 1; k < a[l].readings.size(); ++k) {
        const double planned_dt = a[l].readings[k].time - a[l].readings[k - 1].time;
        const double varied_dt = b[l].readings[k].time - b[l].readings[k - 1].time;
        CHECK(varied_dt >= 1.0);
        if (planned_dt > 200.0) log_ratio.push_back(std::log(varied_dt / planned_dt));
      }
    }
  }
  const auto [mean, var] = moments(log_ratio);
  const double n = static_cast<double>(log_ratio.size());
  CHECK(std::abs(mean) < 4.0 * sd / std::sqrt(n) + 0.005);  // + rounding to whole seconds
  CHECK(std::sqrt(var) == Approx(sd).epsilon(0.1));
}

TEST_CASE("The truth file records the error model and what it drew", "[error_model]") {
  SimulationOptions o = arizona_with(error_model_by_name("thesis"), 11);
  const Simulation sim = simulate(o);
  const auto j = nlohmann::json::parse(truth_json(sim.truth));
  REQUIRE(j.count("errors") == 1);
  const auto& e = j["errors"];
  CHECK(e["model"] == "thesis");
  CHECK(e["leg_parameter_offsets"].size() == sim.deck.network.legs.size());
  CHECK(e["difference_errors_m"].size() == sim.deck.network.legs.size());
  CHECK(e["field"]["waves"]["north"].size() == sim.truth.errors.field.waves[0].size());
  CHECK(e["leg_parameter_offsets"][5][3].get<double>() == sim.truth.errors.leg_offsets[5][3]);
}
