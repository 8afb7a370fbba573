// Reading tests against a second method: the dense least squares adjustment of the alternative
// hypothesis itself (the design matrix A augmented by the blunder's columns C), whose estimate
// of nabla and V'PV reduction T_q must equal what the tests compute from Q_vv blocks.

#include <Eigen/Dense>
#include <catch2/catch.hpp>
#include <cmath>

#include "inertc/adjustment/covariance_cliques.hpp"
#include "inertc/quality/reading_tests.hpp"
#include "inertc/quality/testing_theory.hpp"
#include "inertc/simulator/simulator.hpp"

using namespace inertc;

namespace {

Deck small_deck(std::uint64_t seed) {
  SimulationOptions options;
  options.seed = seed;
  options.held = HeldMode::Free;
  options.deck_scheme = "DCA";
  return simulate(options).deck;
}

// Dense A (observation units) and P at the solution, and the normal equations of the null
// hypothesis, N = A'PA and A'Pe, which every alternative's normal equations border.
struct Dense {
  Eigen::MatrixXd a;
  Eigen::VectorXd p;
  Eigen::VectorXd e;  // e^ = -V
  Eigen::MatrixXd n;
  Eigen::VectorXd ape;
};

Dense dense(const AdjustmentResult& result) {
  const auto n = static_cast<Eigen::Index>(result.observations.size());
  Dense d{Eigen::MatrixXd::Zero(n, result.unknown_count()),
          Eigen::VectorXd(n),
          Eigen::VectorXd(n),
          {},
          {}};
  for (Eigen::Index i = 0; i < n; ++i) {
    const LinearisedRow row = linearise(result.observations[i], result.values);
    for (int k = 0; k < row.size; ++k) d.a(i, row.unknowns[k]) += row.partials[k];
    d.p[i] = result.weights[i];
    d.e[i] = -result.residuals[i].residual;
  }
  d.n = d.a.transpose() * d.p.asDiagonal() * d.a;
  d.ape = d.a.transpose() * d.p.asDiagonal() * d.e;
  return d;
}

// Q = N^-1 of the dense normal equations, inverted on the unit diagonal: radians, metres and
// drift rates differ by 20 orders.
Eigen::MatrixXd dense_cofactors(const Dense& d) {
  const Eigen::MatrixXd& n = d.n;
  const Eigen::VectorXd dscale = n.diagonal().cwiseSqrt().cwiseInverse();
  return dscale.asDiagonal() * (dscale.asDiagonal() * n * dscale.asDiagonal()).inverse() *
         dscale.asDiagonal();
}

// M = C'P Q_vv P C from the dense Q (the tests' information about nabla), with
// Q_vv = P^-1 - A Q A': C'PC - (A'PC)' Q (A'PC), without forming the n x n Q_vv (once per
// reading, that was nine tenths of the first test's time).
Eigen::Matrix3d dense_information(const Dense& d, const Eigen::MatrixXd& q,
                                  const Eigen::MatrixXd& c) {
  const Eigen::MatrixXd pc = d.p.asDiagonal() * c;
  const Eigen::MatrixXd apc = d.a.transpose() * pc;
  return pc.transpose() * c - apc.transpose() * q * apc;
}

// C of a reading's rows in the dense design: +1 / (metres per unit) in the difference ending
// at the reading, -1 in the one starting from it.
Eigen::MatrixXd blunder_columns(const Deck& deck, const AdjustmentResult& result,
                                const ReadingTest& t) {
  const Eigen::Vector3d mpu =
      reading_metres_per_unit(deck, deck.network.legs[t.ref.leg].readings[t.ref.reading]);
  Eigen::MatrixXd c =
      Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(result.observations.size()), 3);
  for (std::size_t i : t.observations) {
    const Observation& o = result.observations[i];
    const int k = static_cast<int>(o.component);
    c(static_cast<Eigen::Index>(i), k) = (o.to == t.ref.reading ? 1.0 : -1.0) / mpu[k];
  }
  return c;
}

// The alternative hypothesis adjusted: [A C] with the misclosure e^ (the linear model at the
// solution), so that the extra unknowns are nabla^ and V'PV drops by sigma0^2 T_q.
struct Alternative {
  Eigen::Vector3d nabla;
  double drop = 0.0;
};

Alternative adjust_alternative(const Dense& d, const Eigen::MatrixXd& c) {
  // [A C]'P[A C] and [A C]'Pe, the null hypothesis' N and A'Pe bordered by C's columns (the
  // product of the whole augmented design, once per reading, was 90 % of the test's time).
  const Eigen::Index u = d.a.cols();
  const Eigen::MatrixXd pc = d.p.asDiagonal() * c;
  Eigen::MatrixXd nac(u + 3, u + 3);
  nac.topLeftCorner(u, u) = d.n;
  nac.topRightCorner(u, 3) = d.a.transpose() * pc;
  nac.bottomLeftCorner(3, u) = nac.topRightCorner(u, 3).transpose();
  nac.bottomRightCorner(3, 3) = c.transpose() * pc;
  Eigen::VectorXd rhs(u + 3);
  rhs << d.ape, pc.transpose() * d.e;
  const Eigen::VectorXd x = nac.ldlt().solve(rhs);
  const Eigen::VectorXd rest = d.e - d.a * x.head(u) - c * x.tail<3>();
  return {x.tail<3>(), d.e.dot(d.p.asDiagonal() * d.e) - rest.dot(d.p.asDiagonal() * rest)};
}

}  // namespace

TEST_CASE("B-method levels: lambda0 from alpha0 and beta0, the q = 3 level with the same power") {
  const BMethodLevels b = b_method(0.001, 0.80, 3);
  // z(0.9995) = 3.2905267, z(0.80) = 0.8416212 (normal tables).
  CHECK(b.critical_w == Approx(3.2905267).epsilon(1e-7));
  CHECK(b.lambda0 == Approx(std::pow(3.2905267 + 0.8416212, 2)).epsilon(1e-6));
  CHECK(chi_square_power(3, b.critical_q, b.lambda0) == Approx(0.80).epsilon(1e-9));
  CHECK(chi_square_power(3, b.critical_q, 0.0) == Approx(b.alpha_q).epsilon(1e-9));
  // The one-dimensional test at lambda0 has power beta0 (up to the negligible far tail).
  CHECK(chi_square_power(1, b.critical_w * b.critical_w, b.lambda0) == Approx(0.80).epsilon(1e-3));
  CHECK(b.alpha_q > b.alpha0);  // a q = 3 test needs a larger level for the same power
  CHECK_THROWS_AS(b_method(0.0, 0.8, 3), std::invalid_argument);
  CHECK_THROWS_AS(b_method(0.5, 0.4, 3), std::invalid_argument);
  // Pope's tau: for large df the critical value tends to the normal one.
  CHECK(tau_critical(0.001, 100000) == Approx(3.2905).epsilon(1e-3));
  CHECK(tau_critical(0.05, 10) < 1.96 * std::sqrt(10.0));
}

TEST_CASE("Reading tests equal the dense adjustment of the alternative hypothesis") {
  Deck deck = small_deck(7);
  // A blunder of 3 m north, -2 m east, 1 m up in one mark reading of leg 5.
  Leg& leg = deck.network.legs[4];
  const std::size_t j = 3;
  Reading& reading = leg.readings[j];
  const Eigen::Vector3d metres = reading_metres_per_unit(deck, reading);
  reading.latitude += 3.0 / metres[0];
  reading.longitude += -2.0 / metres[1];
  reading.elevation += 1.0;
  const AdjustmentResult result = adjust(deck);
  const BMethodLevels levels = b_method(0.001, 0.8, 3);
  const Cofactors cofactors = reading_cofactors(result);
  const ReadingTests tests = test_readings(deck, result, cofactors, levels);

  const Dense d = dense(result);
  const Eigen::MatrixXd q = dense_cofactors(d);
  const double s0 = result.a_priori_variance;
  int checked = 0;
  for (const ReadingTest& t : tests.readings) {
    // Every reading of a few legs, the planted one among them, the ends of legs included.
    if (t.ref.leg > 5) continue;
    REQUIRE(t.testable);
    const Eigen::MatrixXd c = blunder_columns(deck, result, t);
    const Alternative alt = adjust_alternative(d, c);
    for (int k = 0; k < 3; ++k) CHECK(t.blunder[k] == Approx(alt.nabla[k]).margin(1e-6));
    CHECK(t.statistic == Approx(alt.drop / s0).epsilon(1e-6).margin(1e-6));
    const Eigen::Matrix3d m = dense_information(d, q, c);
    CHECK((t.information - m).norm() == Approx(0.0).margin(1e-6 * m.norm()));
    // The MDB has non-centrality lambda0 and is the largest over directions.
    CHECK(t.mdb_vector.dot(m * t.mdb_vector) / s0 == Approx(levels.lambda0).epsilon(1e-6));
    for (int k = 0; k < 3; ++k) {
      Eigen::Vector3d axis = Eigen::Vector3d::Zero();
      axis[k] = 1.0;
      CHECK(std::sqrt(levels.lambda0 * s0 / axis.dot(t.information * axis)) <= t.mdb * (1 + 1e-9));
    }
    ++checked;
  }
  CHECK(checked > 20);
  const auto planted =
      std::find_if(tests.readings.begin(), tests.readings.end(),
                   [&](const ReadingTest& t) { return t.ref.leg == 4 && t.ref.reading == j; });
  REQUIRE(planted != tests.readings.end());
  CHECK(planted->rejected);
  // The estimate recovers the planted blunder within a few of its standard deviations.
  const Eigen::Matrix3d cov = s0 * planted->information.inverse();
  for (int k = 0; k < 3; ++k)
    CHECK(std::abs(planted->blunder[k] - Eigen::Vector3d(3, -2, 1)[k]) < 4 * std::sqrt(cov(k, k)));

  // External reliability: the dense effect of the MDB on the unknowns, Q A'P C nabla.
  const ExternalReliabilities exact =
      external_reliability(deck, result, cofactors, tests, ExternalMethod::Exact);
  REQUIRE(exact.exact);
  const std::vector<ExternalReliability>& ext = exact.readings;
  REQUIRE(ext.size() == tests.readings.size());
  const ReadingTest& t = *planted;
  const Eigen::VectorXd b = blunder_normal_column(deck, result, t, t.mdb_vector);
  const Eigen::MatrixXd c = blunder_columns(deck, result, t);
  const Eigen::VectorXd b_dense = d.a.transpose() * d.p.asDiagonal() * c * t.mdb_vector;
  CHECK((b - b_dense).norm() == Approx(0.0).margin(1e-9 * b_dense.norm()));
  const Eigen::VectorXd dx = q * b_dense;
  double largest = 0.0;
  for (int k = 0; k < result.unknowns.station_unknowns(); ++k) {
    const Unknown& u = result.unknowns[k];
    const double phi = result.station_value(u.station, Component::Latitude);
    const double m = u.component == Component::Latitude ? deck.ellipsoid.meridian_radius(phi)
                     : u.component == Component::Longitude
                         ? deck.ellipsoid.prime_vertical_radius(phi) * std::cos(phi)
                         : 1.0;
    largest = std::max(largest, std::abs(dx[k]) * m);
  }
  const auto at = static_cast<std::size_t>(planted - tests.readings.begin());
  CHECK(ext[at].coordinate == Approx(largest).epsilon(1e-6));
  // Its bias-to-noise ratio: the shift in the metric of the normal equations, b'Q b / sigma0^2.
  CHECK(t.bias_to_noise * t.bias_to_noise == Approx(b_dense.dot(q * b_dense) / s0).epsilon(1e-6));
}

TEST_CASE("Baarda's bound holds every reading's exact external reliability") {
  // Cauchy-Schwarz in the metric of the normal equations: |c'dx| <= sqrt(c'Qc) sqrt(dx'N dx), so
  // no coordinate or length moves by more than the bias-to-noise ratio times its standard
  // deviation. The ratio and the standard deviations come from a dense inverse here. (On this
  // deck the bound is conservative: the largest exact coordinate shift is 0.03 of it, since the
  // largest standard deviation is a far elevation's, and the largest length change 0.18.)
  const Deck deck = small_deck(11);
  const AdjustmentResult result = adjust(deck);
  const Cofactors cofactors = reading_cofactors(result);
  const ReadingTests tests = test_readings(deck, result, cofactors, b_method(0.001, 0.8, 3));
  const ExternalReliabilities exact =
      external_reliability(deck, result, cofactors, tests, ExternalMethod::Exact);
  const ExternalReliabilities bound =
      external_reliability(deck, result, cofactors, tests, ExternalMethod::Bound);
  const ExternalReliabilities automatic =
      external_reliability(deck, result, cofactors, tests, ExternalMethod::Auto);
  REQUIRE(exact.exact);
  REQUIRE_FALSE(bound.exact);
  CHECK(automatic.exact);  // far fewer readings than kExactExternalReadings
  CHECK(automatic.testable == tests.testable_count());
  CHECK(external_is_exact(ExternalMethod::Auto, kExactExternalReadings));
  CHECK_FALSE(external_is_exact(ExternalMethod::Auto, kExactExternalReadings + 1));
  CHECK(external_is_exact(ExternalMethod::Exact, 1000000));
  CHECK_FALSE(external_is_exact(ExternalMethod::Bound, 1));

  const Dense d = dense(result);
  const Eigen::MatrixXd q = dense_cofactors(d);
  const double s0 = result.a_priori_variance;
  double largest_sd = 0.0;
  for (int k = 0; k < result.unknowns.station_unknowns(); ++k)
    largest_sd = std::max(largest_sd, std::sqrt(s0 * q(k, k)) * station_metres(deck, result, k));
  CHECK(bound.scale.coordinate == Approx(largest_sd).epsilon(1e-6));
  REQUIRE(bound.scale.line.has_value());

  int tested = 0;
  for (std::size_t i = 0; i < tests.readings.size(); ++i) {
    const ReadingTest& t = tests.readings[i];
    if (!t.testable) continue;
    ++tested;
    const Eigen::VectorXd b = blunder_normal_column(deck, result, t, t.mdb_vector);
    CHECK(t.bias_to_noise * t.bias_to_noise == Approx(b.dot(q * b) / s0).epsilon(1e-6));
    const ExternalReliability& e = exact.readings[i];
    const ExternalReliability& u = bound.readings[i];
    CHECK(u.coordinate == Approx(t.bias_to_noise * largest_sd).epsilon(1e-6));
    CHECK(e.coordinate <= u.coordinate * (1 + 1e-9));
    CHECK(e.length_ratio <= u.length_ratio * (1 + 1e-9));
  }
  CHECK(tested > 100);
}

TEST_CASE("A leg of two readings (one difference) is tested like any other", "[fuzz]") {
  // Found by fuzzing (tests/fuzz): an *UP* followed straight by the closing *UP*. Each
  // of its readings enters only that one difference, whose latitude, longitude and elevation
  // rows the reading cofactors had not coupled, so the test asked for an entry of Q off the
  // factor's pattern ("internal error"). The statistic and the estimate must equal those of
  // the dense adjustment of the alternative hypothesis, as for every other reading. With the
  // scheme FFF (one set of parameters for all days) the readings are testable; with DCA the
  // leg's own parameters absorb any blunder of its one difference, so they are not, and the
  // dense M = C'P Q_vv P C says the same (rank below 3).
  for (const std::string scheme : {"FFF", "DCA"}) {
    INFO(scheme);
    SimulationOptions options;
    options.seed = 7;
    options.held = HeldMode::Free;
    options.deck_scheme = scheme;
    Deck deck = simulate(options).deck;
    auto& readings = deck.network.legs[2].readings;
    readings.erase(readings.begin() + 1, readings.end() - 1);
    REQUIRE(readings.size() == 2);
    const AdjustmentResult result = adjust(deck);
    const ReadingTests tests = test_readings(deck, result, b_method(0.001, 0.8, 3));
    const Dense d = dense(result);
    const Eigen::MatrixXd q = dense_cofactors(d);
    int checked = 0;
    for (const ReadingTest& t : tests.readings) {
      if (t.ref.leg != 2) continue;
      REQUIRE(t.observations.size() == 3);
      const Eigen::MatrixXd c = blunder_columns(deck, result, t);
      const Eigen::MatrixXd pc = d.p.asDiagonal() * c;
      const Eigen::Matrix3d m = dense_information(d, q, c);
      // Against the blunder's own scale, C'PC: 1 where nothing absorbs it, 0 where all does.
      const Eigen::Matrix3d cpc = pc.transpose() * c;
      const double share = (m.diagonal().cwiseQuotient(cpc.diagonal())).minCoeff();
      if (scheme == "DCA") {
        CHECK_FALSE(t.testable);
        CHECK(share < 1e-6);
      } else {
        REQUIRE(t.testable);
        CHECK(share > 1e-3);
        const Alternative alt = adjust_alternative(d, c);
        for (int k = 0; k < 3; ++k) CHECK(t.blunder[k] == Approx(alt.nabla[k]).margin(1e-6));
        CHECK(t.statistic ==
              Approx(alt.drop / result.a_priori_variance).epsilon(1e-6).margin(1e-6));
        CHECK((t.information - m).norm() == Approx(0.0).margin(1e-6 * m.norm()));
      }
      ++checked;
    }
    CHECK(checked == 2);
  }
}

TEST_CASE("Difference tests: w is -V/SDV, tau uses the a-posteriori sigma, MDB sigma sqrt(l0/r)") {
  const Deck deck = small_deck(11);
  const AdjustmentResult result = adjust(deck);
  const BMethodLevels levels = b_method(0.001, 0.8, 3);
  const ReadingTests tests = test_readings(deck, result, levels);
  REQUIRE_FALSE(tests.differences.empty());
  const double sigma_hat = std::sqrt(*result.variance_of_unit_weight);
  for (const DifferenceTest& t : tests.differences) {
    const ObservationResult& r = result.residuals[t.observation];
    const Observation& o = result.observations[t.observation];
    CHECK(t.w == Approx(-r.residual / r.residual_sd));
    CHECK(t.tau == Approx(t.w / sigma_hat));
    CHECK(t.mdb == Approx(o.sd * o.metres_per_unit * std::sqrt(levels.lambda0 / r.redundancy)));
  }
}

TEST_CASE("The adjustment's own cofactors hold every pair the reading tests need") {
  const Deck deck = small_deck(5);
  CofactorCounters counted;
  const AdjustmentResult result =
      adjust(deck, {.covariance_cliques = listing_cliques(true), .cofactor_counters = &counted});
  REQUIRE(counted.factorisations == 1);
  REQUIRE(result.ordering_report.covariance_factor_nonzeros.has_value());
  const Cofactors shared = reading_cofactors(result, &counted);
  CHECK(counted.factorisations == 1);  // the adjustment's own factor: nothing more
  // Without the readings' cliques the reading tests factor N once more on their own.
  CofactorCounters apart_counted;
  const AdjustmentResult apart = adjust(deck, {.cofactor_counters = &apart_counted});
  const Cofactors own = reading_cofactors(apart, &apart_counted);
  CHECK(apart_counted.factorisations == 2);
  const Eigen::MatrixXd q = dense_cofactors(dense(result));
  long pairs = 0;
  for (const std::vector<int>& coupling : reading_couplings(result.observations))
    for (int a : coupling)
      for (int b : coupling) {
        // Relative to the pair's scale: a free network's N is ill-conditioned (its three
        // factorisations agree to a few 1e-10 of it).
        const double tolerance = 1e-8 * std::sqrt(q(a, a) * q(b, b));
        REQUIRE(result.cofactors.entry(a, b).has_value());
        CHECK(std::abs(*result.cofactors.entry(a, b) - q(a, b)) < tolerance);
        CHECK(std::abs(shared.at(a, b) - own.at(a, b)) < tolerance);
        ++pairs;
      }
  CHECK(pairs > 10000);
  // The solves the external reliability makes: the same factor's, the same Q.
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(result.unknown_count(), -1.0, 1.0);
  const Eigen::VectorXd expected = q * b;
  CHECK((shared.solve(b) - expected).norm() < 1e-8 * expected.norm());
  CHECK((own.solve(b) - expected).norm() < 1e-8 * expected.norm());
  // And the tests themselves, made from either.
  const BMethodLevels levels = b_method(0.001, 0.8, 3);
  const ReadingTests from_shared = test_readings(deck, result, shared, levels);
  const ReadingTests from_own = test_readings(deck, apart, own, levels);
  REQUIRE(from_shared.readings.size() == from_own.readings.size());
  for (std::size_t k = 0; k < from_shared.readings.size(); ++k) {
    CHECK(from_shared.readings[k].statistic ==
          Approx(from_own.readings[k].statistic).epsilon(1e-8).margin(1e-10));
    CHECK(from_shared.readings[k].mdb == Approx(from_own.readings[k].mdb).epsilon(1e-8));
  }
}
