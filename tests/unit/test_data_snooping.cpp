// The rounds of data snooping adjust the deck without one more reading starting from the
// solution with it (AdjustmentOptions::start). The second method here is the plain adjustment
// of the cleaned deck from its preliminary values: the rounds must give its results.

#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <sstream>

#include "inertc/data_snooping.hpp"
#include "inertc/deck_reader.hpp"

using namespace inertc;

namespace {

Deck arizona() {
  std::ifstream in(INERTC_DATA_DIR "/arizona.dat");
  std::stringstream text;
  text << in.rdbuf();
  return read_deck(text.str());
}

// The largest difference of two solutions in metres on the ground (CONVERGE's unit) over the
// station coordinates, and the largest relative difference over the system parameters.
struct Difference {
  double metres = 0.0;
  double parameters = 0.0;
};

Difference difference(const Deck& deck, const AdjustmentResult& a, const AdjustmentResult& b) {
  Difference d;
  for (int k = 0; k < a.unknown_count(); ++k) {
    const Unknown& u = a.unknowns[k];
    const double delta = std::abs(a.values[k] - b.values[k]);
    if (u.kind == Unknown::Kind::StationCoordinate) {
      const double radius = u.component == Component::Elevation ? 1.0 : deck.ellipsoid.a();
      d.metres = std::max(d.metres, delta * radius);
    } else {
      d.parameters = std::max(d.parameters, delta / std::max(std::abs(a.values[k]), 1e-30));
    }
  }
  return d;
}

}  // namespace

TEST_CASE("An adjustment started near its solution converges to the same solution, sooner") {
  const Deck deck = arizona();
  const AdjustmentResult cold = adjust(deck);
  REQUIRE(cold.converged);
  // A start 0.3 m off in every coordinate, as a removed blunder leaves it.
  Eigen::VectorXd start = cold.values;
  for (int k = 0; k < cold.unknowns.station_unknowns(); ++k)
    start[k] += cold.unknowns[k].component == Component::Elevation ? 0.3 : 0.3 / deck.ellipsoid.a();
  const AdjustmentResult warm = adjust(deck, {.start = start});
  REQUIRE(warm.converged);
  CHECK(warm.iterations.size() < cold.iterations.size());
  // The preliminary values (and so the shifts printed) stay the deck's.
  CHECK(warm.initial == cold.initial);
  const Difference d = difference(deck, cold, warm);
  CHECK(d.metres < deck.options.converge);
  CHECK(warm.vtpv == Approx(cold.vtpv).epsilon(1e-9));
  CHECK(warm.degrees_of_freedom == cold.degrees_of_freedom);
  CHECK_THROWS_AS(adjust(deck, {.start = Eigen::VectorXd::Zero(3)}), std::invalid_argument);
}

TEST_CASE("Snooping rounds give what the adjustment of the cleaned deck gives") {
  // data/arizona.dat: three suspects (listing section 13), so three rounds from a warm start.
  const Deck deck = arizona();
  REQUIRE(deck.options.snoop == SnoopMode::Report);
  const AdjustmentResult result = adjust(deck);
  const SnoopingResult report = snoop(deck, result);
  REQUIRE(report.suspects.size() >= 2);
  REQUIRE(report.cleaned_deck);
  REQUIRE(report.cleaned_summary);
  const AdjustmentResult fresh = adjust(*report.cleaned_deck);
  CHECK(report.cleaned_summary->degrees_of_freedom == fresh.degrees_of_freedom);
  CHECK(report.cleaned_summary->vtpv == Approx(fresh.vtpv).epsilon(1e-9));
  REQUIRE(report.cleaned);
  CHECK(difference(deck, fresh, *report.cleaned).metres < deck.options.converge);

  // SNOOP=REMOVE prints the cleaned adjustment whole: it is that fresh adjustment itself,
  // iterations included, not the last round's warm-started one.
  Deck remove = deck;
  remove.options.snoop = SnoopMode::Remove;
  const SnoopingResult removed = snoop(remove, result);
  REQUIRE(removed.cleaned);
  CHECK(removed.suspects.size() == report.suspects.size());
  CHECK(removed.cleaned->iterations.size() == fresh.iterations.size());
  CHECK(removed.cleaned->values == fresh.values);
  CHECK(removed.cleaned->ordering_report.method == fresh.ordering_report.method);
  CHECK(removed.cleaned->ordering_report.profile_after == fresh.ordering_report.profile_after);
}
