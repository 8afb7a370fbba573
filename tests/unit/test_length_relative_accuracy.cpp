#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "inertc/adjustment/fgcc.hpp"
#include "inertc/adjustment/length_relative_accuracy.hpp"
#include "inertc/deck/ellipsoid.hpp"
#include "inertc/deck/network.hpp"

using namespace inertc;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// Near the Arizona course: 33.4 N, 111.9 W.
const GeodeticPoint kArizona{33.4 * kDeg, -111.9 * kDeg};

// GeographicLib's direct problem, used only to place test points.
GeodeticPoint direct(const Ellipsoid& e, GeodeticPoint from, double azimuth_deg, double s) {
  double lat2 = 0.0;
  double lon2 = 0.0;
  e.geodesic().Direct(from.latitude / kDeg, from.longitude / kDeg, azimuth_deg, s, lat2, lon2);
  return {lat2 * kDeg, lon2 * kDeg};
}

// GeographicLib's inverse, called directly: the reference the code under test must match.
double inverse_length(const Ellipsoid& e, const Eigen::Vector4d& x) {
  double s = 0.0;
  e.geodesic().Inverse(x[0] / kDeg, x[1] / kDeg, x[2] / kDeg, x[3] / kDeg, s);
  return s;
}

Eigen::Vector4d stack(GeodeticPoint p1, GeodeticPoint p2) {
  return {p1.latitude, p1.longitude, p2.latitude, p2.longitude};
}

// Central differences with a step of 1e-7 rad (0.6 m): truncation ~ (0.6 m / 7 km)^2 ~ 1e-8
// relative, rounding ~ 1e-9 m / 1.2 m ~ 1e-9 relative.
Eigen::RowVector4d finite_difference_gradient(const Ellipsoid& e, GeodeticPoint p1,
                                              GeodeticPoint p2) {
  const double h = 1e-7;
  const Eigen::Vector4d x = stack(p1, p2);
  Eigen::RowVector4d g;
  for (int k = 0; k < 4; ++k) {
    Eigen::Vector4d plus = x;
    Eigen::Vector4d minus = x;
    plus[k] += h;
    minus[k] -= h;
    g[k] = (inverse_length(e, plus) - inverse_length(e, minus)) / (2.0 * h);
  }
  return g;
}

// A made-up but valid covariance: an SPD matrix in metres (north 1, east 1, north 2, east 2;
// 2-6 cm standard deviations, correlated within and between the ends) turned into radians^2.
Eigen::Matrix4d made_up_covariance(const Ellipsoid& e, GeodeticPoint p1, GeodeticPoint p2) {
  Eigen::Matrix4d l;
  l << 0.040, 0.0, 0.0, 0.0,      //
      0.012, 0.035, 0.0, 0.0,     //
      0.025, -0.008, 0.030, 0.0,  //
      -0.006, 0.020, 0.010, 0.028;
  const Eigen::Matrix4d metres = l * l.transpose();
  const Eigen::Vector4d to_radians{
      1.0 / e.meridian_radius(p1.latitude),
      1.0 / (e.prime_vertical_radius(p1.latitude) * std::cos(p1.latitude)),
      1.0 / e.meridian_radius(p2.latitude),
      1.0 / (e.prime_vertical_radius(p2.latitude) * std::cos(p2.latitude))};
  return to_radians.asDiagonal() * metres * to_radians.asDiagonal();
}

// Simpson's rule for the meridian arc, the integral of M dphi: independent of GeographicLib.
double meridian_arc(const Ellipsoid& e, double phi1, double phi2) {
  const int n = 200;
  const double h = (phi2 - phi1) / n;
  double sum = e.meridian_radius(phi1) + e.meridian_radius(phi2);
  for (int k = 1; k < n; ++k) sum += (k % 2 == 1 ? 4.0 : 2.0) * e.meridian_radius(phi1 + k * h);
  return sum * h / 3.0;
}

LineCoordinates unshifted(GeodeticPoint p1, GeodeticPoint p2, const Eigen::Matrix4d& sigma) {
  return {p1, p2, p1, p2, sigma};
}

Station known_station(int ssn) {
  Station s;
  s.ssn = ssn;
  s.name = "STATION " + std::to_string(ssn);
  s.latitude = (33.0 + 0.06 * ssn) * kDeg;
  s.longitude = -112.0 * kDeg;
  s.known = true;
  return s;
}

Leg leg_through(int number, std::vector<int> ssns) {
  Leg leg;
  leg.number = number;
  leg.run = 1;
  for (std::size_t k = 0; k < ssns.size(); ++k) {
    Reading r;
    r.kind = (k == 0 || k + 1 == ssns.size()) ? ReadingKind::Update : ReadingKind::Mark;
    r.ssn = ssns[k];
    r.line = 100 * number + static_cast<int>(k);
    leg.readings.push_back(r);
  }
  return leg;
}

}  // namespace

TEST_CASE("Length gradient matches finite differences of GeographicLib's inverse", "[accuracy]") {
  const Ellipsoid grs80 = Ellipsoid::grs80();
  const Ellipsoid clarke("CLARKE 1866", 6378206.4, 294.978698214);
  for (const Ellipsoid* e : {&grs80, &clarke}) {
    for (double azimuth : {0.0, 90.0, 45.0, 225.0, 163.0, 301.0}) {
      for (double s : {6000.0, 7000.0}) {
        const GeodeticPoint p2 = direct(*e, kArizona, azimuth, s);
        INFO(e->name() << " azimuth " << azimuth << " s " << s);
        const LineGeodesic g = line_geodesic(*e, kArizona, p2);
        const Eigen::RowVector4d fd = finite_difference_gradient(*e, kArizona, p2);
        CHECK(g.length == Approx(s).epsilon(1e-12));
        CHECK(g.azimuth1 == Approx(azimuth * kDeg).margin(1e-12));
        for (int k = 0; k < 4; ++k) {
          INFO("component " << k);
          CHECK(g.gradient[k] == Approx(fd[k]).margin(1e-6 * fd.norm()));
        }
      }
    }
  }
}

TEST_CASE("Length gradient for a meridian line is the radius of curvature", "[accuracy]") {
  // Going north, s grows with phi2 at M2 and shrinks with phi1 at M1; longitudes don't matter.
  const Ellipsoid e = Ellipsoid::grs80();
  const GeodeticPoint p2 = direct(e, kArizona, 0.0, 6500.0);
  const LineGeodesic g = line_geodesic(e, kArizona, p2);
  CHECK(g.gradient[0] == Approx(-e.meridian_radius(kArizona.latitude)).epsilon(1e-12));
  CHECK(g.gradient[2] == Approx(e.meridian_radius(p2.latitude)).epsilon(1e-12));
  CHECK(std::abs(g.gradient[1]) < 1e-6);
  CHECK(std::abs(g.gradient[3]) < 1e-6);
}

TEST_CASE("Propagated sigma of a length agrees with an independent propagation", "[accuracy]") {
  const Ellipsoid e = Ellipsoid::grs80();
  for (double azimuth : {0.0, 90.0, 45.0, 225.0}) {
    INFO("azimuth " << azimuth);
    const GeodeticPoint p2 = direct(e, kArizona, azimuth, 6800.0);
    const Eigen::Matrix4d sigma = made_up_covariance(e, kArizona, p2);
    const Eigen::RowVector4d j = finite_difference_gradient(e, kArizona, p2);
    const double expected = std::sqrt(j * sigma * j.transpose());
    const LineAccuracy a = line_accuracy(e, unshifted(kArizona, p2, sigma), 1.0);
    CHECK(a.sd == Approx(expected).epsilon(1e-6));
    CHECK(a.sd > 0.01);  // a few centimetres, as the made-up covariance intends
    CHECK(a.propagated.denominator == Approx(6800.0 / expected).epsilon(1e-6));
  }
}

TEST_CASE("Propagated sigma of a length agrees with Monte Carlo", "[accuracy]") {
  const Ellipsoid e = Ellipsoid::grs80();
  const GeodeticPoint p2 = direct(e, kArizona, 45.0, 6500.0);
  const Eigen::Matrix4d sigma = made_up_covariance(e, kArizona, p2);
  const Eigen::Matrix4d l = sigma.llt().matrixL();
  const Eigen::Vector4d mean = stack(kArizona, p2);

  std::mt19937_64 rng(19820601);
  std::normal_distribution<double> normal;
  const int n = 20000;
  double sum = 0.0;
  double sum_squares = 0.0;
  const double s0 = inverse_length(e, mean);
  for (int i = 0; i < n; ++i) {
    Eigen::Vector4d z;
    for (int k = 0; k < 4; ++k) z[k] = normal(rng);
    const double ds = inverse_length(e, mean + l * z) - s0;  // centred for accuracy
    sum += ds;
    sum_squares += ds * ds;
  }
  const double sample_sd = std::sqrt((sum_squares - sum * sum / n) / (n - 1));
  const LineAccuracy a = line_accuracy(e, unshifted(kArizona, p2, sigma), 1.0);
  // The sample sd of 20,000 draws has a relative standard error of 1/sqrt(2n) = 0.5%.
  CHECK(a.sd == Approx(sample_sd).epsilon(0.03));
}

TEST_CASE("Three sigma uses the a-posteriori standard deviation of unit weight", "[accuracy]") {
  // Sigma = sigma0^2 Q with sigma0 = 1 (the thesis' a-priori variance of unit weight) and
  // sigma0_hat = 1.7: the a-posteriori sigma of s is 1.7 times the a-priori one.
  const Ellipsoid e = Ellipsoid::grs80();
  const GeodeticPoint p2 = direct(e, kArizona, 90.0, 6200.0);
  const Eigen::Matrix4d q = made_up_covariance(e, kArizona, p2);
  const Eigen::RowVector4d j = finite_difference_gradient(e, kArizona, p2);
  const double sd_apriori = std::sqrt(j * q * j.transpose());
  const LineAccuracy a = line_accuracy(e, unshifted(kArizona, p2, q), 1.7);
  CHECK(a.sd == Approx(sd_apriori).epsilon(1e-6));
  CHECK(a.three_sigma == Approx(3.0 * 1.7 * sd_apriori).epsilon(1e-6));
  // The length relative accuracy with the a-posteriori variance: 1:(s / (1.7 sigma_s)).
  CHECK(a.sd_posterior == Approx(1.7 * sd_apriori).epsilon(1e-6));
  CHECK(a.propagated_posterior.denominator == Approx(6200.0 / (1.7 * sd_apriori)).epsilon(1e-6));

  // Four times the a-priori variance doubles sigma_s; sigma0_hat / sigma0 is then halved for
  // the same residuals, so the a-posteriori three sigma stays the same.
  const LineAccuracy b = line_accuracy(e, unshifted(kArizona, p2, 4.0 * q), 1.7 / 2.0);
  CHECK(b.sd == Approx(2.0 * sd_apriori).epsilon(1e-6));
  CHECK(b.three_sigma == Approx(a.three_sigma).epsilon(1e-12));
}

TEST_CASE("Shift of a meridian line lengthened by 0.1 m", "[accuracy]") {
  const Ellipsoid e = Ellipsoid::grs80();
  const double phi1 = 33.4 * kDeg;
  const double phi2 = phi1 + 0.001;  // about 6.4 km north
  // Move the north end 0.1 m further north: dphi = 0.1 / M, exact to 1e-11 m on this scale.
  const double phi2_adjusted = phi2 + 0.1 / e.meridian_radius(phi2);
  const double lambda = -111.9 * kDeg;
  const LineCoordinates c{{phi1, lambda},
                          {phi2_adjusted, lambda},
                          {phi1, lambda},
                          {phi2, lambda},
                          Eigen::Matrix4d::Zero()};
  const LineAccuracy a = line_accuracy(e, c, 1.0);

  const double s_preliminary = meridian_arc(e, phi1, phi2);
  const double s_adjusted = meridian_arc(e, phi1, phi2_adjusted);
  const double shift = meridian_arc(e, phi2, phi2_adjusted);
  REQUIRE(shift == Approx(0.1).epsilon(1e-8));
  CHECK(a.preliminary_length == Approx(s_preliminary).margin(1e-8));
  CHECK(a.length == Approx(s_adjusted).margin(1e-8));
  CHECK(a.shift == Approx(shift).epsilon(1e-7));
  CHECK(a.from_shift.denominator == Approx(s_adjusted / shift).epsilon(1e-7));
  CHECK(a.from_shift.denominator == Approx(s_preliminary / 0.1 + 1.0).epsilon(1e-7));

  // No covariance: no propagated discrepancy, an unbounded ratio that still classifies.
  CHECK(a.sd == 0.0);
  CHECK(a.propagated.unbounded());
  CHECK(FgccClass::of(a.propagated).order == FgccOrder::First);
}

TEST_CASE("Shift of a diagonal line shortened along its own geodesic", "[accuracy]") {
  // Both far ends lie on the geodesic leaving P1 at azimuth 225 (south-west), 7000 m and
  // 6999.75 m out: the adjusted line is exactly 0.25 m shorter.
  const Ellipsoid e = Ellipsoid::grs80();
  const GeodeticPoint preliminary = direct(e, kArizona, 225.0, 7000.0);
  const GeodeticPoint adjusted = direct(e, kArizona, 225.0, 6999.75);
  const LineCoordinates c{kArizona, adjusted, kArizona, preliminary, Eigen::Matrix4d::Zero()};
  const LineAccuracy a = line_accuracy(e, c, 1.0);
  CHECK(a.length == Approx(6999.75).epsilon(1e-12));
  CHECK(a.preliminary_length == Approx(7000.0).epsilon(1e-12));
  CHECK(a.shift == Approx(-0.25).epsilon(1e-8));
  CHECK(a.from_shift.denominator == Approx(27999.0).epsilon(1e-8));
  CHECK(FgccClass::of(a.from_shift).order == FgccOrder::SecondClassII);
}

TEST_CASE("A line that does not move has an unbounded shift ratio", "[accuracy]") {
  const Ellipsoid e = Ellipsoid::grs80();
  const GeodeticPoint p2 = direct(e, kArizona, 30.0, 6500.0);
  const LineAccuracy a = line_accuracy(e, unshifted(kArizona, p2, Eigen::Matrix4d::Zero()), 1.0);
  CHECK(a.shift == 0.0);
  CHECK(a.from_shift.unbounded());
  CHECK(a.from_shift.denominator > 1e300);
  CHECK(FgccClass::of(a.from_shift).words() == "FIRST ORDER");
}

TEST_CASE("Bad inputs to a line's accuracy are refused", "[accuracy]") {
  const Ellipsoid e = Ellipsoid::grs80();
  const GeodeticPoint p2 = direct(e, kArizona, 30.0, 6500.0);
  const Eigen::Matrix4d sigma = made_up_covariance(e, kArizona, p2);
  CHECK_THROWS_AS(line_accuracy(e, unshifted(kArizona, kArizona, sigma), 1.0),
                  std::invalid_argument);
  CHECK_THROWS_AS(line_accuracy(e, unshifted(kArizona, p2, -sigma), 1.0), std::invalid_argument);
  CHECK_THROWS_AS(line_accuracy(e, unshifted(kArizona, p2, sigma), -1.0), std::invalid_argument);
  Eigen::Matrix4d nan = sigma;
  nan(1, 2) = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_AS(line_accuracy(e, unshifted(kArizona, p2, nan), 1.0), std::invalid_argument);

  // Singular along the gradient (both ends perfectly correlated in latitude on a meridian line):
  // the variance is zero up to rounding, not an error.
  const GeodeticPoint north = direct(e, kArizona, 0.0, 6500.0);
  const double m1 = e.meridian_radius(kArizona.latitude);
  const double m2 = e.meridian_radius(north.latitude);
  Eigen::Vector4d v{1.0 / m1, 0.0, 1.0 / m2, 0.0};  // the same 1 m north at both ends
  const Eigen::Matrix4d rigid = 0.0025 * v * v.transpose();
  const LineAccuracy a = line_accuracy(e, unshifted(kArizona, north, rigid), 1.0);
  CHECK(a.sd < 1e-6);
}

TEST_CASE("Directly connected lines: once each, known points only, no repeat marks", "[accuracy]") {
  Network net;
  for (int ssn : {1, 2, 3, 4}) net.stations.push_back(known_station(ssn));
  Station fresh;
  fresh.ssn = 100;
  fresh.known = false;
  net.stations.push_back(fresh);
  // Forward 1 -> 4 with a repeat mark at 2 and a new point between 3 and 4; reverse 4 -> 1
  // over the same stations; a third leg from 4 straight to 3 (traversed "backwards").
  net.legs.push_back(leg_through(1, {1, 2, 2, 3, 100, 4}));
  net.legs.push_back(leg_through(2, {4, 100, 3, 2, 1}));
  net.legs.push_back(leg_through(3, {4, 3, 3}));

  const std::vector<Line> lines = directly_connected_lines(net);
  // Indices into stations: SSN 1..4 are 0..3, the new point 100 is 4.
  REQUIRE(lines.size() == 3);
  CHECK(lines[0] == Line{0, 1});
  CHECK(lines[1] == Line{1, 2});
  CHECK(lines[2] == Line{2, 3});  // oriented by station order, not by the leg's direction
  for (const Line& l : lines) {
    CHECK(l.from != 4);
    CHECK(l.to != 4);
  }

  // The same legs in the other deck order give the same pairs, met in a different order.
  std::swap(net.legs[0], net.legs[2]);
  const std::vector<Line> reordered = directly_connected_lines(net);
  REQUIRE(reordered.size() == 3);
  CHECK(reordered[0] == Line{2, 3});
  CHECK(reordered[1] == Line{1, 2});
  CHECK(reordered[2] == Line{0, 1});
}

TEST_CASE("Directly connected lines of degenerate networks", "[accuracy]") {
  Network net;
  CHECK(directly_connected_lines(net).empty());
  net.stations.push_back(known_station(7));
  net.legs.push_back(leg_through(1, {7, 7}));  // a leg that never leaves its station
  CHECK(directly_connected_lines(net).empty());
  net.legs.push_back(leg_through(2, {7, 8}));  // 8 is not a station of the network
  CHECK_THROWS_AS(directly_connected_lines(net), std::invalid_argument);
}

TEST_CASE("FGCC boundaries", "[accuracy][fgcc]") {
  auto order = [](double a) { return FgccClass::of(RelativeAccuracy{a}).order; };
  CHECK(order(std::numeric_limits<double>::infinity()) == FgccOrder::First);
  CHECK(order(250000.0) == FgccOrder::First);
  CHECK(order(100000.0) == FgccOrder::First);
  CHECK(order(99999.0) == FgccOrder::SecondClassI);
  CHECK(order(std::nextafter(100000.0, 0.0)) == FgccOrder::SecondClassI);
  CHECK(order(50000.0) == FgccOrder::SecondClassI);
  CHECK(order(49999.0) == FgccOrder::SecondClassII);
  CHECK(order(20000.0) == FgccOrder::SecondClassII);
  CHECK(order(19999.0) == FgccOrder::ThirdClassI);
  CHECK(order(10000.0) == FgccOrder::ThirdClassI);
  CHECK(order(9999.0) == FgccOrder::ThirdClassII);
  CHECK(order(5000.0) == FgccOrder::ThirdClassII);
  CHECK(order(4999.0) == FgccOrder::BelowThirdClassII);
  CHECK(order(0.0) == FgccOrder::BelowThirdClassII);

  // Table 3's best and worst minima (1:28,258 and 1:10,070) are both below 1:50,000.
  CHECK(order(28258.0) == FgccOrder::SecondClassII);
  CHECK(order(10070.0) == FgccOrder::ThirdClassI);
  // A ratio computed to exactly 1:100,000 is first order, whatever the sign of the shift.
  CHECK(FgccClass::of(RelativeAccuracy::of(100000.0, 1.0)).order == FgccOrder::First);
  CHECK(FgccClass::of(RelativeAccuracy::of(100000.0, -1.0)).order == FgccOrder::First);
}

TEST_CASE("FGCC words and thresholds", "[accuracy][fgcc]") {
  const std::array<std::pair<FgccOrder, const char*>, 6> expected{{
      {FgccOrder::First, "FIRST ORDER"},
      {FgccOrder::SecondClassI, "SECOND ORDER CLASS I"},
      {FgccOrder::SecondClassII, "SECOND ORDER CLASS II"},
      {FgccOrder::ThirdClassI, "THIRD ORDER CLASS I"},
      {FgccOrder::ThirdClassII, "THIRD ORDER CLASS II"},
      {FgccOrder::BelowThirdClassII, "BELOW THIRD ORDER CLASS II"},
  }};
  const std::array<double, 6> thresholds{100000.0, 50000.0, 20000.0, 10000.0, 5000.0, 0.0};
  for (std::size_t k = 0; k < expected.size(); ++k) {
    const FgccClass c{expected[k].first};
    CHECK(c.words() == expected[k].second);
    CHECK(c.minimum_denominator() == thresholds[k]);
    CHECK(FgccClass::of(RelativeAccuracy{thresholds[k]}) == c);
  }
}

TEST_CASE("Relative accuracy of a length and a discrepancy", "[accuracy][fgcc]") {
  CHECK(RelativeAccuracy::of(7488.0, 0.265).denominator == Approx(28256.6).epsilon(1e-6));
  CHECK(RelativeAccuracy::of(7488.0, -0.265).denominator == Approx(28256.6).epsilon(1e-6));
  CHECK(RelativeAccuracy::of(7488.0, 0.0).unbounded());
  CHECK_FALSE(RelativeAccuracy::of(7488.0, 1e-300).unbounded());
  CHECK(RelativeAccuracy{1000.0} < RelativeAccuracy{2000.0});
  CHECK(RelativeAccuracy{1e9} < RelativeAccuracy::of(1.0, 0.0));
  CHECK_THROWS_AS(RelativeAccuracy::of(0.0, 0.1), std::invalid_argument);
  CHECK_THROWS_AS(RelativeAccuracy::of(-5.0, 0.1), std::invalid_argument);
  CHECK_THROWS_AS(RelativeAccuracy::of(100.0, std::nan("")), std::invalid_argument);
}

TEST_CASE("Summary: the minimum ratio of each kind, its line and its class", "[accuracy]") {
  CHECK_FALSE(summarize_accuracies({}).has_value());

  auto line = [](double s, double sd, double shift) {
    LineAccuracy a;
    a.length = s;
    a.sd = sd;
    a.shift = shift;
    a.propagated = RelativeAccuracy::of(s, sd);
    a.from_shift = RelativeAccuracy::of(s, shift);
    return a;
  };
  // Propagated: 1:650,000, 1:140,000, 1:140,000 (a tie: the first wins).
  // Shift:      1:26,000 (negative shift), 1:70,000, unbounded.
  const std::vector<LineAccuracy> lines{line(6500.0, 0.01, -0.25), line(7000.0, 0.05, 0.1),
                                        line(7000.0, 0.05, 0.0)};
  const std::optional<AccuracySummary> summary = summarize_accuracies(lines);
  REQUIRE(summary.has_value());
  CHECK(summary->propagated.line == 1);
  CHECK(summary->propagated.accuracy.denominator == Approx(140000.0));
  CHECK(summary->propagated.fgcc.order == FgccOrder::First);
  CHECK(summary->from_shift.line == 0);
  CHECK(summary->from_shift.accuracy.denominator == Approx(26000.0));
  CHECK(summary->from_shift.fgcc.words() == "SECOND ORDER CLASS II");

  // All shifts zero: the minimum is unbounded and still first order.
  const std::vector<LineAccuracy> still{line(6500.0, 0.2, 0.0), line(7000.0, 0.05, 0.0)};
  const AccuracySummary s = *summarize_accuracies(still);
  CHECK(s.from_shift.line == 0);
  CHECK(s.from_shift.accuracy.unbounded());
  CHECK(s.from_shift.fgcc.order == FgccOrder::First);
  CHECK(s.propagated.line == 0);
  CHECK(s.propagated.fgcc.order == FgccOrder::SecondClassII);  // 1:32,500
}
