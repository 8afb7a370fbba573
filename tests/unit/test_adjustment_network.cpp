#include <Eigen/Dense>
#include <catch2/catch.hpp>
#include <cmath>
#include <numeric>

#include "inertc/adjustment/adjustment.hpp"
#include "network_builder.hpp"

using namespace inertc;
using namespace inertc::test;

namespace {

// Eight stations zig-zagging north over ~70 km, SSN 101..108. Station 106 is a new point.
std::vector<TruePoint> course() {
  std::vector<TruePoint> truth;
  const double dlat[] = {0.0, 0.0016, 0.0013, 0.0019, 0.0011, 0.0017, 0.0014, 0.0018};
  const double dlon[] = {0.0, 0.0009, -0.0011, 0.0004, 0.0013, -0.0007, 0.0010, -0.0012};
  double lat = 0.57, lon = -1.98;
  for (int k = 0; k < 8; ++k) {
    lat += dlat[k];
    lon += dlon[k];
    truth.push_back({101 + k, lat, lon, 300.0 + 25.0 * k + 10.0 * std::sin(k)});
  }
  return truth;
}

// The truth of the system parameters of the forward and reverse legs.
const SystemParameters kForward{2e-5, -3e-5, 4e-13, -1e-5, 5e-5, -2e-13, 12.0, -7.0, 3e-4};
const SystemParameters kReverse{-1.5e-5, 2e-5, -3e-13, 2e-5, -4e-5, 3e-13, -9.0, 6.0, -2e-4};

// A double-run traverse: leg 1 north through 101..108, leg 2 back south; each leg its own
// nine parameters (scheme A); stations 101, 104 and 108 held (three points, §4.3.2).
// Preliminary coordinates of the free stations are off the truth by metres; the new point's
// come from its first reading.
Deck simulated_deck(double noise_sd, unsigned seed, bool held = true) {
  const std::vector<TruePoint> truth = course();
  std::mt19937 rng(seed);
  Deck deck;
  for (std::size_t k = 0; k < truth.size(); ++k) {
    const TruePoint& t = truth[k];
    const bool fixed = k == 0 || k == 3 || k == 7;
    const double off = fixed ? 0.0 : 3.0 + static_cast<double>(k);  // metres
    deck.network.stations.push_back(
        make_station(t.ssn, t.lat + off / 6.37e6, t.lon - off / 5.3e6, t.h + off, k != 5));
  }
  if (held) deck.network.held = {make_held(101), make_held(104), make_held(108)};
  std::vector<int> north(8), south(8);
  std::iota(north.begin(), north.end(), 0);
  std::iota(south.rbegin(), south.rend(), 0);
  const std::vector<double> t_north{0, 700, 1500, 2000, 2900, 3400, 4300, 4800};
  const std::vector<double> t_south{0, 400, 1300, 1700, 2700, 3100, 3800, 4900};
  deck.network.legs = {
      simulate_leg(1, 1, Direction::North, truth, north, t_north, kForward, noise_sd, rng),
      simulate_leg(2, 1, Direction::South, truth, south, t_south, kReverse, noise_sd, rng)};
  deck.network.legs[1].readings.front().clock += 5400.0;
  build_runs(deck.network);
  // The new point is positioned from its first reading.
  Station& fresh = deck.network.stations[5];
  const Reading& first = deck.network.legs[0].readings[5];
  fresh.latitude = first.latitude;
  fresh.longitude = first.longitude;
  fresh.elevation = first.elevation;
  deck.allocation = per_leg_allocation(2, kAllOn);
  return deck;
}

// The course bent only slightly off a straight line: S1 and S2 (and S4, S5, S7, S8) become
// nearly inseparable, their determinacies small but not singular.
Deck bent_deck() {
  Deck deck = simulated_deck(0.0, 1);
  const auto bend = [](double lat) {
    return -1.98 + 0.5 * (lat - 0.57) + 2e-6 * std::sin(900.0 * (lat - 0.57));
  };
  for (Station& s : deck.network.stations) s.longitude = bend(s.latitude);
  for (Leg& leg : deck.network.legs)
    for (Reading& r : leg.readings) r.longitude = bend(r.latitude);
  return deck;
}

// N = sum of p a a' over the observation rows at the adjusted values, dense.
Eigen::MatrixXd dense_normal_matrix(const AdjustmentResult& result, double variance) {
  Eigen::MatrixXd n = Eigen::MatrixXd::Zero(result.unknown_count(), result.unknown_count());
  for (const Observation& o : result.observations) {
    const LinearisedRow row = linearise(o, result.values);
    const double p = weight(o, variance);
    for (int a = 0; a < row.size; ++a)
      for (int b = 0; b < row.size; ++b)
        n(row.unknowns[a], row.unknowns[b]) += p * row.partials[a] * row.partials[b];
  }
  return n;
}

}  // namespace

TEST_CASE("noise-free simulated traverse: the adjustment recovers the truth", "[adjustment]") {
  const Deck deck = simulated_deck(0.0, 1);
  const AdjustmentResult result = adjust(deck, {.ordering = cholmod_amd_ordering()});
  REQUIRE(result.converged);
  CHECK(result.unknown_count() == 24 + 18);
  CHECK(result.observation_count() == 2 * 7 * 3 + 9);
  CHECK(result.degrees_of_freedom == 9);
  const std::vector<TruePoint> truth = course();
  const UnknownIndex& index = result.unknowns;
  // Metres (a radian taken as M), i.e. about 1e-14 rad: far below any listing's digits.
  for (std::size_t s = 0; s < truth.size(); ++s) {
    const double m = deck.ellipsoid.meridian_radius(truth[s].lat);
    CHECK(std::abs(result.values[index.station(s, Component::Latitude)] - truth[s].lat) * m < 1e-7);
    CHECK(std::abs(result.values[index.station(s, Component::Longitude)] - truth[s].lon) * m <
          1e-7);
    CHECK(std::abs(result.values[index.station(s, Component::Elevation)] - truth[s].h) < 1e-7);
  }
  for (int c = 0; c < 9; ++c) {
    CHECK(result.values[index.parameter(c, 1)] == Approx(kForward[c]).epsilon(1e-6));
    CHECK(result.values[index.parameter(c, 2)] == Approx(kReverse[c]).epsilon(1e-6));
  }
  CHECK(result.vtpv < 1e-12);
}

TEST_CASE("noisy simulated traverse: convergence, redundancies sum to DF", "[adjustment]") {
  const Deck deck = simulated_deck(0.1, 42);
  const AdjustmentResult result = adjust(deck, {.ordering = cholmod_amd_ordering()});
  REQUIRE(result.converged);
  CHECK(result.iterations.size() >= 2);
  CHECK(result.iterations.back().largest_correction < deck.options.converge);
  double sum = 0.0;
  for (const ObservationResult& r : result.residuals) {
    CHECK(r.redundancy > -1e-9);
    CHECK(r.redundancy < 1.0 + 1e-9);
    sum += r.redundancy;
  }
  CHECK(sum == Approx(result.degrees_of_freedom).margin(1e-6));
  // V'PV from the residuals as the result lists them.
  double vtpv = 0.0;
  for (std::size_t i = 0; i < result.residuals.size(); ++i)
    vtpv += weight(result.observations[i], 1.0) * std::pow(result.residuals[i].residual, 2);
  CHECK(result.vtpv == Approx(vtpv).epsilon(1e-12));
  CHECK(result.vtpv > 0.0);
  // Least squares: the weighted residuals are orthogonal to the columns of A (A'PV = 0),
  // checked here through the first-order optimality of V'PV along each unknown.
  const auto obs = result.observations;
  for (int k = 0; k < result.unknown_count(); ++k) {
    double gradient = 0.0, norm = 0.0;
    for (std::size_t i = 0; i < obs.size(); ++i) {
      const LinearisedRow row = linearise(obs[i], result.values);
      for (int j = 0; j < row.size; ++j)
        if (row.unknowns[j] == k) {
          gradient += weight(obs[i], 1.0) * row.partials[j] * result.residuals[i].residual;
          norm += weight(obs[i], 1.0) * std::abs(row.partials[j]) *
                  (result.residuals[i].residual_sd + std::abs(result.residuals[i].residual));
        }
    }
    CHECK(std::abs(gradient) <= 1e-6 * norm);
  }
}

TEST_CASE("the solution does not depend on the ordering", "[adjustment]") {
  const Deck deck = simulated_deck(0.1, 7);
  const AdjustmentResult amd = adjust(deck, {.ordering = cholmod_amd_ordering()});
  const AdjustmentResult natural = adjust(deck, {.ordering = natural_ordering()});
  REQUIRE(amd.converged);
  REQUIRE(natural.converged);
  CHECK(amd.ordering_report.method == "AMD");
  CHECK(natural.ordering_report.method == "NATURAL");
  for (int k = 0; k < amd.unknown_count(); ++k) {
    // Same corrections X = Xa - X0 to 1e-9 of their size (or of the unknown's sd).
    const double x_amd = amd.values[k] - amd.initial[k];
    const double x_nat = natural.values[k] - natural.initial[k];
    CHECK(std::abs(x_amd - x_nat) <= 1e-9 * std::max(std::abs(x_amd), amd.standard_deviations[k]));
    CHECK(amd.standard_deviations[k] == Approx(natural.standard_deviations[k]).epsilon(1e-9));
    CHECK(amd.pivot_ratios[k] > 0.0);
  }
  CHECK(amd.vtpv == Approx(natural.vtpv).epsilon(1e-9));
}

TEST_CASE("no held station: the datum defect is named", "[adjustment]") {
  const Deck deck = simulated_deck(0.0, 1, false);
  CHECK_THROWS_WITH(adjust(deck),
                    "no held station: latitude, longitude and elevation of all 8 stations are "
                    "undetermined (datum defect)");
}

TEST_CASE("a group of stations without a held station is named", "[adjustment]") {
  Deck deck = simulated_deck(0.0, 1);
  deck.network.stations.push_back(make_station(900, 0.6, -1.9, 10.0));  // in no leg
  CHECK_THROWS_WITH(adjust(deck), Catch::Contains("no held station among station 900 "
                                                  "(STATION 900): their latitude, longitude and "
                                                  "elevation are undetermined (datum defect)"));
}

TEST_CASE("a parameter no observation determines is named", "[adjustment]") {
  SECTION("allocated but used by no leg") {
    Deck deck = simulated_deck(0.0, 1);
    std::vector<std::array<std::optional<int>, kCategories>> table(2);
    std::array<int, kCategories> counts{};
    for (int c = 0; c < kCategories; ++c) {
      table[0][c] = 1;
      table[1][c] = c == 8 ? 1 : 2;  // S9 parameter 2 exists, but both legs use number 1
      counts[c] = 2;
    }
    deck.allocation = Allocation(table, counts);
    CHECK_THROWS_WITH(adjust(deck),
                      "S9 parameter 2 (no leg) is not determined by the observations");
  }
  SECTION("a leg due north: no longitude change for S2") {
    Deck deck = simulated_deck(0.0, 1);
    for (Leg& leg : deck.network.legs)
      for (Reading& r : leg.readings) r.longitude = -1.98;
    for (Station& s : deck.network.stations) s.longitude = -1.98;
    CHECK_THROWS_WITH(adjust(deck), Catch::Contains("S2 parameter 1 (leg 1) is not determined "
                                                    "by the observations"));
  }
  SECTION("a linear dependence: stations on a straight line, S1 and S2 inseparable") {
    Deck deck = simulated_deck(0.0, 1);
    for (Station& s : deck.network.stations) s.longitude = -1.98 + 0.5 * (s.latitude - 0.57);
    for (Leg& leg : deck.network.legs)
      for (Reading& r : leg.readings) r.longitude = -1.98 + 0.5 * (r.latitude - 0.57);
    try {
      (void)adjust(deck, {.ordering = natural_ordering()});
      FAIL("no AdjustmentError");
    } catch (const AdjustmentError& e) {
      INFO(e.what());
      CHECK_THAT(e.what(), Catch::Contains("S2 parameter 1 (leg 1) is not determined"));
    }
  }
}

TEST_CASE("nearly collinear parameters are listed as poorly determined", "[adjustment]") {
  const Deck deck = bent_deck();
  const AdjustmentResult result = adjust(deck, {.ordering = natural_ordering()});
  REQUIRE_FALSE(result.poorly_determined.empty());
  bool s2 = false;
  for (const PoorlyDetermined& p : result.poorly_determined) {
    CHECK(p.determinacy < kPoorDeterminacy);
    CHECK(p.determinacy >= kSingularPivotRatio);
    CHECK(result.determinacies[p.unknown] == p.determinacy);
    CHECK(result.pivot_ratios[p.unknown] == p.pivot_ratio);
    s2 = s2 || p.description == "S2 parameter 1 (leg 1)";
  }
  CHECK(s2);
  // On the well-bent course of the other tests S2 is determined a hundred times better; yet
  // nine parameters a leg on eight stations stay strongly correlated, below the threshold. The
  // natural order, which eliminates S2 early, hid that: its pivot ratio there is above it.
  const AdjustmentResult regular = adjust(simulated_deck(0.0, 1), {.ordering = natural_ordering()});
  const int s2_1 = regular.unknowns.parameter(1, 1);
  CHECK(result.determinacies[s2_1] < 1e-2 * regular.determinacies[s2_1]);
  CHECK(regular.determinacies[s2_1] < kPoorDeterminacy);
  CHECK(regular.pivot_ratios[s2_1] > kPoorDeterminacy);
}

TEST_CASE("the determinacy is 1/(N_kk (N^-1)_kk) of a dense inverse", "[adjustment]") {
  const Deck deck = bent_deck();
  const AdjustmentResult result = adjust(deck, {.ordering = cholmod_amd_ordering()});
  const Eigen::MatrixXd n = dense_normal_matrix(result, deck.options.variance);
  // Inverted as D (D N D)^-1 D with D = diag(1/sqrt(N_kk)): the same inverse, computed
  // without the 1e26 spread of N's diagonal (metres against drift rates in rad/s^2).
  const Eigen::VectorXd d = n.diagonal().cwiseSqrt().cwiseInverse();
  const Eigen::MatrixXd q =
      d.asDiagonal() * (d.asDiagonal() * n * d.asDiagonal()).inverse() * d.asDiagonal();
  int poor = 0;
  for (int k = 0; k < result.unknown_count(); ++k) {
    INFO("unknown " << k);
    CHECK(result.determinacies[k] == Approx(1.0 / (n(k, k) * q(k, k))).epsilon(1e-6));
    poor += 1.0 / (n(k, k) * q(k, k)) < kPoorDeterminacy;
  }
  CHECK(poor == static_cast<int>(result.poorly_determined.size()));
}

TEST_CASE("*PW* records observe parameters directly", "[adjustment]") {
  const Deck deck = simulated_deck(0.1, 42);
  const AdjustmentResult free = adjust(deck);
  const UnknownIndex& index = free.unknowns;
  SECTION("a weight far tighter than the data pins the parameter to its a-priori value") {
    Deck pinned = deck;
    pinned.weights.push_back({8, 1, 1.0e-4, 1e-12, 0, 60});
    const AdjustmentResult result = adjust(pinned);
    REQUIRE(result.converged);
    CHECK(result.degrees_of_freedom == free.degrees_of_freedom + 1);
    CHECK(std::abs(result.values[index.parameter(8, 1)] - 1.0e-4) < 1e-14);
    CHECK(result.standard_deviations[index.parameter(8, 1)] < 1.01e-12);
    CHECK(result.residuals.back().redundancy == Approx(0.0).margin(1e-6));
    double sum = 0.0;
    for (const ObservationResult& r : result.residuals) sum += r.redundancy;
    CHECK(sum == Approx(result.degrees_of_freedom).margin(1e-6));
  }
  SECTION("a weight far looser than the data, on every S7, changes nothing") {
    Deck loose = deck;
    loose.weights.push_back({6, std::nullopt, 0.0, 1e6, 0, 61});
    const AdjustmentResult result = adjust(loose);
    REQUIRE(result.converged);
    CHECK(result.observation_count() == free.observation_count() + 2);
    for (int k = 0; k < free.unknown_count(); ++k)
      CHECK(std::abs(result.values[k] - free.values[k]) < 1e-6 * free.standard_deviations[k]);
    const std::size_t n = result.residuals.size();
    CHECK(result.residuals[n - 2].redundancy == Approx(1.0).margin(1e-6));
    CHECK(result.residuals[n - 1].redundancy == Approx(1.0).margin(1e-6));
  }
}

TEST_CASE("non-convergence is reported with the last corrections", "[adjustment]") {
  Deck deck = simulated_deck(0.1, 3);
  deck.options.max_iterations = 1;
  const AdjustmentResult result = adjust(deck);
  CHECK_FALSE(result.converged);
  REQUIRE(result.iterations.size() == 1);
  CHECK(result.iterations[0].largest_correction > 1.0);  // preliminary positions metres off
  const std::string message = convergence_failure(deck, result);
  CHECK_THAT(message, Catch::StartsWith("the adjustment did not converge in 1 iterations"));
  CHECK_THAT(message, Catch::Contains("iteration 1: "));
  CHECK_THAT(message, Catch::Contains(" of station 10"));
  deck.options.max_iterations = 10;
  CHECK(convergence_failure(deck, adjust(deck)).empty());
}

TEST_CASE("an allocation derived from a scheme code drives the same adjustment", "[adjustment]") {
  Deck deck = simulated_deck(0.1, 5);
  const AdjustmentResult by_hand = adjust(deck);
  deck.allocation = allocate(*SchemeCode::parse("AAA"), deck.network);  // one set per leg
  const AdjustmentResult by_scheme = adjust(deck);
  CHECK(by_scheme.unknown_count() == by_hand.unknown_count());
  CHECK(by_scheme.vtpv == Approx(by_hand.vtpv).epsilon(1e-12));
  // Scheme B: both legs share one run, hence one set: 9 parameters fewer, 9 more DF, and a
  // V'PV no smaller (B is a constraint of A, §3.3.1).
  deck.allocation = allocate(*SchemeCode::parse("BBB"), deck.network);
  const AdjustmentResult per_run = adjust(deck);
  CHECK(per_run.unknown_count() == by_hand.unknown_count() - 9);
  CHECK(per_run.degrees_of_freedom == by_hand.degrees_of_freedom + 9);
  CHECK(per_run.vtpv >= by_hand.vtpv);
}
