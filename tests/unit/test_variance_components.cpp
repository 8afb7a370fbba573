// The variance-component estimation's adjustments: its iterations skip the pairs of unknowns
// only the reading tests need, its last adjustment has them, and the factors it ends with are a
// fixed point of adjustments made in full.

#include <catch2/catch.hpp>
#include <cmath>
#include <map>

#include "inertc/adjustment/adjustment.hpp"
#include "inertc/quality/variance_components.hpp"
#include "inertc/simulator/simulator.hpp"

using namespace inertc;

namespace {

// Per component: V'PV over the inertial differences and the sum of their redundancy numbers,
// summed here from the residuals (a second computation of what the estimation sums).
std::map<Component, std::pair<double, double>> component_sums(const AdjustmentResult& result) {
  std::map<Component, std::pair<double, double>> sums;
  for (std::size_t i = 0; i < result.observations.size(); ++i) {
    const Observation& o = result.observations[i];
    if (o.kind != ObservationKind::InertialDifference) continue;
    const double v = result.residuals[i].residual;
    sums[o.component].first += result.weights[i] * v * v;
    sums[o.component].second += result.residuals[i].redundancy;
  }
  return sums;
}

}  // namespace

TEST_CASE("VCE's last adjustment carries the reading tests' pairs and is a fixed point",
          "[variance]") {
  SimulationOptions options;
  options.seed = 703;
  options.deck_scheme = "DCA";
  options.component_noise = {0.10, 0.20, 0.30};
  Deck deck = simulate(options).deck;
  deck.options.vce = VarianceGrouping::Component;
  const VarianceEstimation e = estimate_variance_components(deck, adjust(deck));
  REQUIRE(e.converged);
  REQUIRE(e.iterations > 1);
  // The reading tests and the snooping take their cofactors from this adjustment: its pattern
  // holds every reading's pairs.
  for (const std::vector<int>& coupling : reading_couplings(e.final.observations))
    CHECK(e.final.cofactors.holds(coupling));

  // Adjusted again in full with the factors estimated, each component's V'PV over its
  // redundancy equals the a-priori variance of unit weight: the estimation has converged
  // (to its criterion of 1e-4), whichever pattern its iterations factored.
  const AdjustmentResult full = adjust_with(deck, e.model);
  const auto sums = component_sums(full);
  REQUIRE(sums.size() == 3);
  // Noise 0.2 and 0.3 m against 0.1 m a priori: factors of about 4 and 9, applied.
  for (const VarianceComponent& c : e.components)
    if (c.group.component != Component::Latitude) CHECK(c.applied);
  for (const VarianceComponent& c : e.components) {
    INFO("component " << static_cast<int>(c.group.component));
    const auto& s = sums.at(c.group.component);
    if (c.applied) {
      CHECK(s.first / s.second / deck.options.variance == Approx(1.0).margin(2e-4));
    } else {
      // Held at 1: its own ratio is whatever the data give, within the test's acceptance.
      CHECK(e.model.factors.at(c.group) == 1.0);
      CHECK_FALSE(factor_differs_from_one(s.first / s.second / deck.options.variance, s.second,
                                          deck.options.alpha));
    }
  }
  // And it is the estimation's own last adjustment, value for value.
  CHECK(full.vtpv == Approx(e.final.vtpv).epsilon(1e-12));
  for (Eigen::Index k = 0; k < full.values.size(); ++k)
    CHECK(full.values[k] == Approx(e.final.values[k]).epsilon(1e-12).margin(1e-15));
}

TEST_CASE("A variance factor is applied only where it differs from 1 at ALPHA", "[variance]") {
  // chi-square(100) quantiles, from the tables (Abramowitz and Stegun 26.4): 74.2219 at 0.025,
  // 129.5612 at 0.975. f r with r = 100 outside [74.2219, 129.5612] differs from 1 at 0.05.
  CHECK_FALSE(factor_differs_from_one(0.75, 100.0, 0.05));
  CHECK(factor_differs_from_one(0.74, 100.0, 0.05));
  CHECK_FALSE(factor_differs_from_one(1.29, 100.0, 0.05));
  CHECK(factor_differs_from_one(1.30, 100.0, 0.05));
  CHECK_FALSE(factor_differs_from_one(1.0, 100.0, 0.05));
  // Too little redundancy to estimate: never applied.
  CHECK_FALSE(factor_differs_from_one(9.0, 0.4, 0.05));
}
