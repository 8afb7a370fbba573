// The allocation search's screening (allocation_search.hpp) against independent computations:
// the scheme's own normal equations formed densely at the same linearisation point (no Schur
// complement, no aggregation), and the rigorous Gauss-Newton adjustment.

#include <Eigen/Dense>
#include <catch2/catch.hpp>
#include <set>

#include "inertc/adjustment/adjustment.hpp"
#include "inertc/simulator/simulator.hpp"
#include "inertc/solve/observation_equations.hpp"
#include "inertc/study/allocation_search.hpp"
#include "inertc/study/study.hpp"

using namespace inertc;

namespace {

Simulation simulated(const std::string& truth, std::uint64_t seed) {
  SimulationOptions o;
  o.seed = seed;
  o.noise = 0.1;
  o.truth_scheme = *SchemeCode::parse(truth);
  o.truth_scheme_text = truth;
  o.deck_scheme = truth;
  return simulate(o);
}

std::vector<double> station_values(const AdjustmentResult& r) {
  return {r.values.data(), r.values.data() + r.unknowns.station_unknowns()};
}

// V'PV of one Gauss-Newton step from (stations, zero parameters), from the scheme's dense
// normal equations: L'PL - b'N^-1 b.
double dense_linearised_vtpv(const Deck& deck, const SchemeCode& scheme,
                             const std::vector<double>& stations) {
  const Deck copy = scheme_deck(deck, scheme);
  const UnknownIndex index(copy.network.stations.size(), copy.allocation);
  const std::vector<Observation> obs = observations(copy, index);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(index.size());
  for (std::size_t k = 0; k < stations.size(); ++k) x[static_cast<Eigen::Index>(k)] = stations[k];
  Eigen::MatrixXd n = Eigen::MatrixXd::Zero(index.size(), index.size());
  Eigen::VectorXd b = Eigen::VectorXd::Zero(index.size());
  double ltpl = 0.0;
  for (const Observation& o : obs) {
    const LinearisedRow row = linearise(o, x);
    const double p = weight(o, copy.options.variance);
    const double l = row.value - o.observed;
    ltpl += p * l * l;
    for (int a = 0; a < row.size; ++a) {
      b[row.unknowns[a]] -= p * row.partials[a] * l;
      for (int c = 0; c < row.size; ++c)
        n(row.unknowns[a], row.unknowns[c]) += p * row.partials[a] * row.partials[c];
    }
  }
  const Eigen::VectorXd d = n.diagonal().cwiseSqrt().cwiseInverse();
  const Eigen::MatrixXd scaled = d.asDiagonal() * n * d.asDiagonal();
  const Eigen::VectorXd sb = d.cwiseProduct(b);
  return ltpl - sb.dot(scaled.ldlt().solve(sb));
}

}  // namespace

TEST_CASE("search indices are base-6 numbers with S1 most significant", "[search]") {
  CHECK(search_index(*SchemeCode::parse("AAAAAAAAA")) == 0);
  CHECK(search_index(*SchemeCode::parse("AAAAAAAAB")) == 1);
  CHECK(search_index(*SchemeCode::parse("BAAAAAAAA")) == 1679616);  // 6^8
  CHECK(search_index(*SchemeCode::parse("FFFFFFFFF")) == kSearchSpaceSize - 1);
  for (std::uint64_t i : {0ull, 7ull, 123456ull, 10077695ull})
    CHECK(search_index(scheme_at(i)) == i);
  CHECK(nine_letter_code(*SchemeCode::parse("DCA")) == "DCADCACCA");
}

TEST_CASE("shard slices cover the space once, in order", "[search]") {
  for (int n : {1, 4, 7}) {
    std::uint64_t next = 0;
    for (int k = 1; k <= n; ++k) {
      const SearchSlice s = shard_slice(k, n);
      CHECK(s.first == next);
      CHECK(s.last > s.first);
      next = s.last;
    }
    CHECK(next == kSearchSpaceSize);
  }
  CHECK_THROWS_AS(shard_slice(0, 4), std::invalid_argument);
  CHECK_THROWS_AS(shard_slice(5, 4), std::invalid_argument);
}

TEST_CASE("BIC and AIC follow their definitions", "[search]") {
  // n = 100, DF = 90 (u = 10), V'PV = 50: n ln(0.5) + u ln n, n ln(0.5) + 2u.
  CHECK(bic(50.0, 100, 90) == Approx(100 * std::log(0.5) + 10 * std::log(100.0)));
  CHECK(aic(50.0, 100, 90) == Approx(100 * std::log(0.5) + 20.0));
}

TEST_CASE("screened V'PV equals the scheme's own linearised normal equations", "[search]") {
  const Simulation sim = simulated("DCADBFCEA", 11);
  const AdjustmentResult main = adjust(sim.deck);
  REQUIRE(main.converged);
  const std::vector<double> stations = station_values(main);
  const AllocationScreen screen(sim.deck, stations);
  for (const char* code : {"AAAAAAAAA", "DCADBFCEA", "DCADCACCA", "FFFFFFFFF", "BEDCFABAE",
                           "CCCCCCCCC", "EEEEEEEEE", "ABCDEFABC"}) {
    const SchemeCode scheme = *SchemeCode::parse(code);
    const ScreenedScheme s = screen.screen(scheme);
    INFO(code);
    REQUIRE_FALSE(s.singular);
    const Deck copy = scheme_deck(sim.deck, scheme);
    CHECK(s.parameters == copy.allocation.total());
    const double dense = dense_linearised_vtpv(sim.deck, scheme, stations);
    CHECK(s.vtpv == Approx(dense).epsilon(1e-8));
  }
}

TEST_CASE("screened V'PV agrees with the rigorous adjustment to 1e-6", "[search]") {
  const Simulation sim = simulated("DCADBFCEA", 12);
  const AdjustmentResult main = adjust(sim.deck);
  REQUIRE(main.converged);
  const AllocationScreen screen(sim.deck, station_values(main));
  for (const char* code : {"DCADBFCEA", "AAAAAAAAA", "DCADCACCA", "FFFFFFFFF", "BBBBBBBBB"}) {
    const SchemeCode scheme = *SchemeCode::parse(code);
    const ScreenedScheme s = screen.screen(scheme);
    const AdjustmentResult exact = adjust(scheme_deck(sim.deck, scheme));
    INFO(code << " screened " << s.vtpv << " exact " << exact.vtpv);
    REQUIRE(exact.converged);
    CHECK(s.degrees_of_freedom == exact.degrees_of_freedom);
    CHECK(s.vtpv == Approx(exact.vtpv).epsilon(1e-6));
  }
}

TEST_CASE("the tree walk gives each scheme's V'PV as its own screening does", "[search]") {
  const Simulation sim = simulated("DCA", 13);
  const AdjustmentResult main = adjust(sim.deck);
  const AllocationScreen screen(sim.deck, station_values(main));
  // A slice across a boundary of the third category.
  const SearchSlice slice{46656 * 3 - 40, 46656 * 3 + 40};
  std::uint64_t expected = slice.first;
  screen.screen_all(slice, [&](const ScreenedScheme& s) {
    REQUIRE(search_index(s.scheme) == expected);
    ++expected;
    const ScreenedScheme one = screen.screen(s.scheme);
    REQUIRE(one.singular == s.singular);
    if (!s.singular) CHECK(s.vtpv == Approx(one.vtpv).epsilon(1e-12));
  });
  CHECK(expected == slice.last);
}
