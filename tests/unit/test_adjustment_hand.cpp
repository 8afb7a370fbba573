#include <catch2/catch.hpp>
#include <cmath>

#include "inertc/adjustment/adjustment.hpp"
#include "network_builder.hpp"

using namespace inertc;
using namespace inertc::test;

// Two stations, A (SSN 1) held and B (SSN 2) free, one leg A -> B -> A, every parameter off.
// Each component c is then an independent linear problem in (x_A, u = x_B - x_A):
//   held:  x_A = a,  weight pA = s0^2 / sdA^2
//   diff1: u = d1,   weight p1 = s0^2 / sd1^2
//   diff2: -u = d2,  weight p2 = s0^2 / sd2^2
// (sd in radians: 0.1 m over M or N cos(phi) at the mid-latitude of the pair's readings; the
// held sd over the radius at A's preliminary latitude.) Least squares gives
//   x_A = a,  u = (p1 d1 - p2 d2) / (p1 + p2),  x_B = a + u,
//   V1 = u - d1, V2 = -u - d2, V_held = 0,  V'PV = sum_c p1 V1^2 + p2 V2^2,
//   Q(x_A) = 1/pA, Q(u) = 1/(p1 + p2), cov(x_A, u) = 0, so Q(x_B) = 1/pA + 1/(p1 + p2);
//   n = 9, u = 6, DF = 3;
//   a Q a' of diff1 = Q_AA + Q_BB - 2 Q_AB = 1/(p1+p2), so r1 = p2/(p1+p2), r2 = p1/(p1+p2),
//   r_held = 1 - pA/pA = 0; the sd of V1 is sqrt(s0^2 (1/p1 - 1/(p1+p2))).
TEST_CASE("two stations, one leg, no parameters: the closed-form solution", "[adjustment]") {
  const double phiA = 0.57, lamA = -1.98, hA = 350.0;
  Deck deck;
  deck.options.variance = 2.0;
  deck.network.stations = {make_station(1, phiA, lamA, hA), make_station(2, 0.571, -1.978, 420.0)};
  deck.network.held = {make_held(1, 0.02)};
  Leg leg;
  leg.number = 7;
  leg.run = 1;
  leg.date = {1981, 3, 10};
  const double shown[3][3] = {
      {0.57, -1.98, 350.0}, {0.5710001, -1.9780002, 420.3}, {0.5700004, -1.9799993, 349.9}};
  for (int r = 0; r < 3; ++r)
    leg.readings.push_back(make_reading(r == 1 ? ReadingKind::Mark : ReadingKind::Update,
                                        r == 1 ? 2 : 1, 600.0 * r, shown[r][0], shown[r][1],
                                        shown[r][2]));
  deck.network.legs = {leg};
  build_runs(deck.network);
  deck.allocation = per_leg_allocation(1, kAllOff);

  const AdjustmentResult result = adjust(deck);
  REQUIRE(result.converged);
  CHECK(result.observation_count() == 9);
  CHECK(result.unknown_count() == 6);
  CHECK(result.degrees_of_freedom == 3);

  const Ellipsoid& e = deck.ellipsoid;
  const auto radius = [&](int c, double phi) {
    return c == 0   ? e.meridian_radius(phi)
           : c == 1 ? e.prime_vertical_radius(phi) * std::cos(phi)
                    : 1.0;
  };
  const double held_sd[3] = {0.001, 0.001, 0.02};
  const double a[3] = {phiA, lamA, hA};
  const double s0 = 2.0;
  double vtpv = 0.0;
  for (int c = 0; c < 3; ++c) {
    const double mid1 = 0.5 * (shown[0][0] + shown[1][0]);
    const double mid2 = 0.5 * (shown[1][0] + shown[2][0]);
    const double p1 = s0 / std::pow(0.1 / radius(c, mid1), 2);
    const double p2 = s0 / std::pow(0.1 / radius(c, mid2), 2);
    const double pA = s0 / std::pow(held_sd[c] / radius(c, phiA), 2);
    const double d1 = shown[1][c] - shown[0][c];
    const double d2 = shown[2][c] - shown[1][c];
    const double u = (p1 * d1 - p2 * d2) / (p1 + p2);
    const double tol = c == 2 ? 1e-9 : 1e-15;  // metres, radians
    CHECK(std::abs(result.values[c] - a[c]) < tol);
    CHECK(std::abs(result.values[3 + c] - (a[c] + u)) < tol);
    vtpv += p1 * std::pow(u - d1, 2) + p2 * std::pow(u + d2, 2);
    // Observation order: pair 1 (lat, lon, h), pair 2 (lat, lon, h), held (lat, lon, h).
    CHECK(result.residuals[c].residual == Approx(u - d1).epsilon(1e-9));
    CHECK(result.residuals[3 + c].residual == Approx(-u - d2).epsilon(1e-9));
    CHECK(std::abs(result.residuals[6 + c].residual) < tol);
    CHECK(result.standard_deviations[c] == Approx(std::sqrt(s0 / pA)).epsilon(1e-9));
    CHECK(result.standard_deviations[3 + c] ==
          Approx(std::sqrt(s0 * (1.0 / pA + 1.0 / (p1 + p2)))).epsilon(1e-9));
    CHECK(result.residuals[c].redundancy == Approx(p2 / (p1 + p2)).epsilon(1e-9));
    CHECK(result.residuals[3 + c].redundancy == Approx(p1 / (p1 + p2)).epsilon(1e-9));
    CHECK(std::abs(result.residuals[6 + c].redundancy) < 1e-9);
    CHECK(result.residuals[c].residual_sd ==
          Approx(std::sqrt(s0 * (1.0 / p1 - 1.0 / (p1 + p2)))).epsilon(1e-7));
    CHECK(*result.cofactors.entry(c, 3 + c) == Approx(1.0 / pA).epsilon(1e-9));
  }
  CHECK(result.vtpv == Approx(vtpv).epsilon(1e-9));
  REQUIRE(result.variance_of_unit_weight.has_value());
  CHECK(*result.variance_of_unit_weight == Approx(vtpv / 3.0).epsilon(1e-9));
  REQUIRE(result.chi_square.has_value());
  CHECK(result.chi_square->statistic == Approx(vtpv / s0).epsilon(1e-9));
  CHECK(result.chi_square->df == 3);
  CHECK(result.chi_square->alpha == 0.05);
  // The model is linear: the second iteration's correction is (numerically) nothing.
  REQUIRE(result.iterations.size() == 2);
  CHECK(result.iterations[1].largest_correction < 1e-6);
  // Iteration 1 moves B from its preliminary position to (almost exactly) the solution; the
  // largest correction is the largest of those three moves in metres, radii at B's
  // preliminary latitude.
  const double prelim[3] = {0.571, -1.978, 420.0};
  int largest = -1;
  double metres = 0.0;
  for (int c = 0; c < 3; ++c) {
    const double m = std::abs(result.values[3 + c] - prelim[c]) * radius(c, prelim[0]);
    if (m > metres) metres = m, largest = 3 + c;
  }
  CHECK(result.iterations[0].largest_unknown == largest);
  CHECK(result.iterations[0].largest_correction == Approx(metres).epsilon(1e-6));
}
