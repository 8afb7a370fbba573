// The level of the confidence ellipses and intervals (*OP*CONFIDENCE=, ELLIPSES=): the factors
// against closed forms, published tables and Boost.Math's quantiles computed here, the
// ellipses of an adjustment at 99 % in both variants against its 1-sigma ones, and coverage by
// simulation (the true position inside its 90 % ellipse in 90 % of 1000 independent decks).
#include <boost/math/distributions/binomial.hpp>
#include <boost/math/distributions/fisher_f.hpp>
#include <boost/math/distributions/normal.hpp>
#include <boost/math/distributions/students_t.hpp>
#include <catch2/catch.hpp>
#include <cmath>

#include "inertc/adjustment/adjustment.hpp"
#include "inertc/adjustment/position_quality.hpp"
#include "inertc/simulator/simulator.hpp"
#include "support/truth_decks.hpp"

using namespace inertc;
using namespace inertc::test;

namespace {

double t_quantile(double p, int df) {
  return boost::math::quantile(boost::math::students_t(df), 0.5 * (1.0 + p));
}

double f_quantile(double p, int df) {
  return boost::math::quantile(boost::math::fisher_f(2.0, df), p);
}

}  // namespace

TEST_CASE("Confidence factors against tables and Boost.Math", "[confidence_level]") {
  // A-priori: chi-square with 2 DF is exponential with mean 2, quantile -2 ln(1 - p); the
  // normal quantiles of Abramowitz & Stegun table 26.1 (z_0.995 = 2.575829, z_0.95 = 1.644854).
  for (const double p : {0.5, 0.9, 0.95, 0.99, 0.9999})
    CHECK(ellipse_scale(p) == Approx(std::sqrt(-2.0 * std::log(1.0 - p))).epsilon(1e-12));
  CHECK(interval_scale(0.99) == Approx(2.575829).margin(1e-6));
  CHECK(interval_scale(0.90) == Approx(1.644854).margin(1e-6));
  // A-posteriori: F(2, df) quantiles of the standard tables (Abramowitz & Stegun table 26.9:
  // F_0.95(2, 10) = 4.10, F_0.99(2, 10) = 7.56, F_0.95(2, 20) = 3.49, F_0.99(2, 60) = 4.98)
  // and t (table 26.10: t_0.995(20) = 2.845, t_0.95(60) = 1.671).
  CHECK(ellipse_scale(0.95, 10) == Approx(std::sqrt(2.0 * 4.10)).margin(2e-3));
  CHECK(ellipse_scale(0.99, 10) == Approx(std::sqrt(2.0 * 7.56)).margin(2e-3));
  CHECK(ellipse_scale(0.95, 20) == Approx(std::sqrt(2.0 * 3.49)).margin(2e-3));
  CHECK(ellipse_scale(0.99, 60) == Approx(std::sqrt(2.0 * 4.98)).margin(2e-3));
  CHECK(interval_scale(0.99, 20) == Approx(2.845).margin(1e-3));
  CHECK(interval_scale(0.90, 60) == Approx(1.671).margin(1e-3));
  // And to rounding against Boost.Math's F and t, and the closed form of 2 F(2, df):
  // df ((1 - p)^(-2/df) - 1).
  for (const int df : {1, 5, 30, 481, 10000})
    for (const double p : {0.5, 0.9, 0.99, 0.9999}) {
      INFO("df " << df << ", p " << p);
      CHECK(ellipse_scale(p, df) == Approx(std::sqrt(2.0 * f_quantile(p, df))).epsilon(1e-10));
      CHECK(ellipse_scale(p, df) ==
            Approx(std::sqrt(df * (std::pow(1.0 - p, -2.0 / df) - 1.0))).epsilon(1e-9));
      CHECK(interval_scale(p, df) == Approx(t_quantile(p, df)).epsilon(1e-10));
    }
}

TEST_CASE("The level of the options: a-priori by default, a-posteriori with its DF",
          "[confidence_level]") {
  AdjustmentResult result;
  result.a_priori_variance = 2.0;
  result.degrees_of_freedom = 40;
  result.variance_of_unit_weight = 1.7;
  Options options;
  ConfidenceLevel level = confidence_level(options, result);
  CHECK(level.probability == kConfidence);
  CHECK_FALSE(level.a_posteriori());
  CHECK(level.unit_variance == 2.0);
  CHECK(level.ellipse_factor() == Approx(2.447746830680816));

  options.confidence = 0.99;
  options.ellipses = EllipseVariance::APosteriori;
  level = confidence_level(options, result);
  CHECK(level.a_posteriori());
  CHECK(level.degrees_of_freedom == 40);
  CHECK(level.unit_variance == 1.7);
  CHECK(level.ellipse_factor() == Approx(std::sqrt(2.0 * f_quantile(0.99, 40))).epsilon(1e-12));
  CHECK(level.interval_factor() == Approx(t_quantile(0.99, 40)).epsilon(1e-12));
  CHECK_FALSE(level.a_posteriori_unavailable);

  // No redundancy: no sigma0 hat, so the a-priori variant stands, flagged for the listing.
  result.degrees_of_freedom = 0;
  result.variance_of_unit_weight.reset();
  level = confidence_level(options, result);
  CHECK_FALSE(level.a_posteriori());
  CHECK(level.a_posteriori_unavailable);
  CHECK(level.unit_variance == 2.0);
  CHECK(level.probability == 0.99);

  CHECK(percent_text(0.95) == "95 %");
  CHECK(percent_text(0.995) == "99.5 %");
  CHECK(percent_text(0.9999) == "99.99 %");
}

TEST_CASE("Ellipses and intervals at 99 %, a-priori and a-posteriori, from the 1-sigma ones",
          "[confidence_level]") {
  const Simulation sim = free_arizona(11);
  const AdjustmentResult result = adjust(sim.deck);
  REQUIRE(result.converged);
  REQUIRE(result.degrees_of_freedom > 0);
  const std::vector<StationQuality> one_sigma = station_qualities(sim.deck, result);

  Deck deck = sim.deck;
  deck.options.confidence = 0.99;
  const std::vector<StationQuality> prior = station_qualities(deck, result);
  deck.options.ellipses = EllipseVariance::APosteriori;
  const std::vector<StationQuality> posterior = station_qualities(deck, result);
  REQUIRE(prior.size() == one_sigma.size());
  REQUIRE(posterior.size() == one_sigma.size());

  // Computed here, independently of the program: the chi-square (2 DF) quantile's closed form,
  // the normal quantile, sigma0 hat from V'PV / DF and Boost.Math's F and t quantiles.
  const double chi = std::sqrt(-2.0 * std::log(1.0 - 0.99));
  const double z = boost::math::quantile(boost::math::normal(), 0.995);
  const int df = result.degrees_of_freedom;
  const double sigma_ratio = std::sqrt(result.vtpv / df / result.a_priori_variance);
  const double f = std::sqrt(2.0 * f_quantile(0.99, df));
  const double t = t_quantile(0.99, df);
  INFO("DF " << df << ", sigma0 hat / sigma0 " << sigma_ratio);
  for (std::size_t s = 0; s < one_sigma.size(); ++s) {
    const PositionQuality& q = one_sigma[s].quality;
    const PositionQuality& a = prior[s].quality;
    const PositionQuality& b = posterior[s].quality;
    INFO("station " << one_sigma[s].ssn);
    CHECK(a.confidence.semi_major == Approx(q.standard.semi_major * chi).epsilon(1e-12));
    CHECK(a.confidence.semi_minor == Approx(q.standard.semi_minor * chi).epsilon(1e-12));
    CHECK(a.confidence.azimuth == q.standard.azimuth);
    CHECK(a.up_interval == Approx(q.sd_up * z).epsilon(1e-12));
    CHECK(b.standard.semi_major == Approx(q.standard.semi_major * sigma_ratio).epsilon(1e-9));
    CHECK(b.confidence.semi_major == Approx(q.standard.semi_major * sigma_ratio * f).epsilon(1e-9));
    CHECK(b.confidence.semi_minor == Approx(q.standard.semi_minor * sigma_ratio * f).epsilon(1e-9));
    CHECK(b.up_interval == Approx(q.sd_up * sigma_ratio * t).epsilon(1e-9));
    // The JSON's and the maps' 95 % members keep 95 % in the variant in force.
    CHECK(a.ellipse_at(0.95).semi_major == Approx(q.confidence.semi_major).epsilon(1e-12));
    CHECK(a.up_interval_at(0.95) == Approx(q.up_interval).epsilon(1e-12));
  }
}

TEST_CASE("The true position lies inside its 90 % ellipse at 90 % of 1000 independent decks",
          "[confidence_level][simulation]") {
  // One station per deck, a different one from deck to deck, so that the 1000 cases are
  // independent (the stations of one deck share the noise of its legs) and their count inside
  // is binomial(1000, 0.9): the test takes its two-sided 99 % interval, 874 to 924. The
  // a-posteriori region (sigma0 hat and F(2, DF)) is checked on the same cases; its level is exact
  // too when the deck's weights are right, as the simulator's are.
  constexpr int kDecks = 1000;
  constexpr double kLevel = 0.90;
  int horizontal = 0, vertical = 0, horizontal_post = 0, vertical_post = 0;
  for (std::uint64_t seed = 1; seed <= kDecks; ++seed) {
    Simulation sim = free_arizona(5000 + seed);
    sim.deck.options.confidence = kLevel;
    const AdjustmentResult result = adjust(sim.deck, {.observation_statistics = false});
    REQUIRE(result.converged);
    std::vector<const Station*> free;
    for (const Station& truth : sim.truth.stations)
      if (!is_held(sim.deck, truth.ssn)) free.push_back(&truth);
    REQUIRE_FALSE(free.empty());
    const Station& truth = *free[seed % free.size()];
    const std::size_t s = *sim.deck.network.find_station(truth.ssn);
    const auto [north, east, up] = truth_offset(sim.deck, result, truth);

    const PositionQuality prior = station_qualities(sim.deck, result)[s].quality;
    REQUIRE(prior.level.probability == kLevel);
    horizontal += inside_ellipse(prior.confidence, north, east);
    vertical += std::abs(up) <= prior.up_interval;
    sim.deck.options.ellipses = EllipseVariance::APosteriori;
    const PositionQuality post = station_qualities(sim.deck, result)[s].quality;
    REQUIRE(post.level.a_posteriori());
    horizontal_post += inside_ellipse(post.confidence, north, east);
    vertical_post += std::abs(up) <= post.up_interval;
  }
  const boost::math::binomial binomial(kDecks, kLevel);
  const double low = boost::math::quantile(binomial, 0.005);
  const double high = boost::math::quantile(boost::math::complement(binomial, 0.005));
  INFO("binomial 99 % interval of the count inside: " << low << " to " << high << " of " << kDecks);
  INFO("a-priori: inside the 90 % ellipse " << horizontal << ", the vertical interval "
                                            << vertical);
  INFO("a-posteriori: inside the 90 % ellipse " << horizontal_post << ", the vertical interval "
                                                << vertical_post);
  CHECK(horizontal >= low);
  CHECK(horizontal <= high);
  CHECK(vertical >= low);
  CHECK(vertical <= high);
  CHECK(horizontal_post >= low);
  CHECK(horizontal_post <= high);
  CHECK(vertical_post >= low);
  CHECK(vertical_post <= high);
  // Printed in the test's output, for the record.
  WARN("90 % coverage over " << kDecks << " decks: a-priori ellipse " << horizontal << ", vertical "
                             << vertical << "; a-posteriori ellipse " << horizontal_post
                             << ", vertical " << vertical_post << "; binomial 99 % interval " << low
                             << "-" << high);
}
