// Checks before the adjustment on the shipped Arizona deck and on edits of it. Expected values
// are computed here from the card text (degrees, minutes, seconds by hand, M and N of the
// Clarke 1866 ellipsoid), not taken from the checks' output.

#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "inertc/adjustment/adjustment.hpp"
#include "inertc/deck/deck_checks.hpp"
#include "inertc/deck/deck_reader.hpp"
#include "inertc/simulator/simulator.hpp"
#include "support/deck_edits.hpp"
#include "support/truth_decks.hpp"

using namespace inertc;
using namespace inertc::test;

namespace {

constexpr double kArcSecond = M_PI / 180.0 / 3600.0;

// The deck with the SSN (columns 11-14) of the card at 1-based line `line` replaced.
std::string with_ssn(const std::string& text, int line, const std::string& ssn) {
  std::vector<std::string> lines = lines_of(text);
  lines[static_cast<std::size_t>(line - 1)].replace(10, 4, ssn);
  return joined(lines);
}

int line_of(const std::string& text, const std::string& prefix) {
  const std::vector<std::string> lines = lines_of(text);
  for (std::size_t i = 0; i < lines.size(); ++i)
    if (lines[i].rfind(prefix, 0) == 0) return static_cast<int>(i + 1);
  FAIL("no card " << prefix);
  return 0;
}

std::vector<DeckWarning> of_kind(const DeckChecks& checks, WarningKind kind) {
  std::vector<DeckWarning> found;
  for (const DeckWarning& w : checks.warnings)
    if (w.kind == kind) found.push_back(w);
  return found;
}

}  // namespace

TEST_CASE("The shipped Arizona deck raises no warning", "[deck_checks]") {
  const Deck deck = read_deck(arizona_text());
  const DeckChecks checks = check_deck(deck, deck_check_options(deck));
  CHECK(checks.warnings.empty());
  CHECK(checks.unobserved.empty());
  // Every leg of the course ends on a closing update.
  CHECK(checks.closures.size() == deck.network.legs.size());
  CHECK(checks.legs_without_closure.empty());
}

TEST_CASE("A leg's closure by hand", "[deck_checks]") {
  const Deck deck = read_deck(arizona_text());
  const DeckChecks checks = check_deck(deck);
  // Leg 1 starts on *UP* 1001 at its *80* position and closes on *UP* 1013 (line 47):
  //   *80* 1013  32 45 27.59854 N  113 38 19.83475 W   117.48
  //   *UP* 1013  32 45 28.21919 N  113 38 19.97218 W   116.188
  const LegClosure& c = checks.closures.front();
  CHECK(c.leg == 1);
  CHECK(c.ssn == 1013);
  CHECK(c.sequence == "470");
  CHECK(c.deck_line == line_of(arizona_text(), "   470*UP*1013"));
  const double phi = (32.0 + 45.0 / 60.0 + 27.9 / 3600.0) * M_PI / 180.0;
  const double M = deck.ellipsoid.meridian_radius(phi);
  const double N = deck.ellipsoid.prime_vertical_radius(phi) * std::cos(phi);
  CHECK(c.north == Approx((28.21919 - 27.59854) * kArcSecond * M).epsilon(1e-6));
  // West longitudes: east = -(shown - published) in west seconds.
  CHECK(c.east == Approx(-(19.97218 - 19.83475) * kArcSecond * N).epsilon(1e-6));
  CHECK(c.up == Approx(116.188 - 117.48).epsilon(1e-9));
  // The length along the readings is, within the readings' metres of drift, the sum of the
  // geodesics between the *80* positions of the leg's stations in order.
  double published = 0.0;
  const Leg& leg = deck.network.legs.front();
  for (std::size_t r = 0; r + 1 < leg.readings.size(); ++r) {
    const Station& a = deck.network.stations[*deck.network.find_station(leg.readings[r].ssn)];
    const Station& b = deck.network.stations[*deck.network.find_station(leg.readings[r + 1].ssn)];
    double s12 = 0.0;
    constexpr double deg = 180.0 / M_PI;
    deck.ellipsoid.geodesic().Inverse(a.latitude * deg, a.longitude * deg, b.latitude * deg,
                                      b.longitude * deg, s12);
    published += s12;
  }
  CHECK(c.length == Approx(published).margin(50.0));
  REQUIRE(c.ppm);
  CHECK(*c.ppm == Approx(std::hypot(c.north, c.east) / c.length * 1e6).epsilon(1e-12));
}

TEST_CASE("Forward and reverse legs compared at their shared marks", "[deck_checks]") {
  const Deck deck = read_deck(arizona_text());
  const DeckChecks checks = check_deck(deck);
  // Run 1: leg 1 forward, leg 2 reverse; mark 1012 is read at line 46 (sequence 460,
  // 32 44 18.55326 N 113 41 46.21279 W 117.792) and at sequence 500 (32 44 18.00292 N
  // 113 41 46.07603 W 118.165).
  const RunComparison* found = nullptr;
  for (const RunComparison& r : checks.run_comparisons)
    if (r.run == 1 && r.ssn == 1012) found = &r;
  REQUIRE(found);
  CHECK(found->forward_leg == 1);
  CHECK(found->reverse_leg == 2);
  const double phi = (32.0 + 44.0 / 60.0 + 18.3 / 3600.0) * M_PI / 180.0;
  const double M = deck.ellipsoid.meridian_radius(phi);
  const double N = deck.ellipsoid.prime_vertical_radius(phi) * std::cos(phi);
  CHECK(found->north == Approx((18.55326 - 18.00292) * kArcSecond * M).epsilon(1e-5));
  CHECK(found->east == Approx(-(46.21279 - 46.07603) * kArcSecond * N).epsilon(1e-5));
  CHECK(found->up == Approx(117.792 - 118.165).epsilon(1e-9));
  // Every intermediate mark of leg 1 (1002..1012; 1002 twice, counted once) is shared.
  int run1 = 0;
  for (const RunComparison& r : checks.run_comparisons) run1 += r.run == 1;
  CHECK(run1 == 11);
}

TEST_CASE("A mistyped station number on one *MK* card is named", "[deck_checks]") {
  // 1012 -> 1021 on the forward leg's mark card, sequence 460.
  const int line = line_of(arizona_text(), "   460*MK*1012");
  const Deck deck = read_deck(with_ssn(arizona_text(), line, "1021"));
  const DeckChecks checks = check_deck(deck, deck_check_options(deck));

  const std::vector<DeckWarning> one_leg = of_kind(checks, WarningKind::NewStationOneLeg);
  REQUIRE(one_leg.size() == 1);
  CHECK(one_leg[0].ssn == 1021);
  CHECK(one_leg[0].deck_line == line);
  CHECK(one_leg[0].sequence == "460");
  CHECK_THAT(one_leg[0].message,
             Catch::Contains("deck line " + std::to_string(line) + ", sequence 460"));
  CHECK_THAT(one_leg[0].message, Catch::Contains("leg 1 only"));

  const std::vector<DeckWarning> near = of_kind(checks, WarningKind::NewStationNearStation);
  REQUIRE(near.size() == 1);
  CHECK(near[0].ssn == 1021);
  CHECK(near[0].deck_line == line);
  CHECK(near[0].sequence == "460");
  CHECK_THAT(near[0].message, Catch::Contains("station 1012 (KIM 1960 RM 3)"));
  // The raw reading is 17 m from 1012's *80* (0.55" of latitude): the leg's drift, which its
  // neighbours 1011 and 1013 show too, and which the check removes before comparing.
  CHECK(of_kind(checks, WarningKind::FarReading).empty());
}

TEST_CASE("A reading far from its station's *80* position", "[deck_checks]") {
  // 1012 -> 1011 on the same card: 1011's *80* lies about 6 km west.
  const int line = line_of(arizona_text(), "   460*MK*1012");
  const std::string text = with_ssn(arizona_text(), line, "1011");
  const Deck deck = read_deck(text);
  const DeckChecks checks = check_deck(deck, deck_check_options(deck));
  const std::vector<DeckWarning> far = of_kind(checks, WarningKind::FarReading);
  REQUIRE(far.size() == 1);
  CHECK(far[0].ssn == 1011);
  CHECK(far[0].deck_line == line);
  CHECK(far[0].sequence == "460");
  CHECK_THAT(far[0].message, Catch::Contains("leg 1"));
  CHECK_THAT(far[0].message, Catch::Contains("FARREADING = 50 m"));

  // The threshold is the deck's FARREADING: at 10 km nothing is far.
  std::vector<std::string> lines = lines_of(text);
  lines.insert(lines.begin() + 2, "      *OP*FARREADING=10000");
  const Deck relaxed = read_deck(joined(lines));
  CHECK(relaxed.options.far_reading == 10000.0);
  CHECK(of_kind(check_deck(relaxed, deck_check_options(relaxed)), WarningKind::FarReading).empty());
}

TEST_CASE("An *80* station no leg reads is left out of the adjustment", "[deck_checks]") {
  std::vector<std::string> lines = lines_of(arizona_text());
  const int after = line_of(arizona_text(), "   260*80*2012");
  lines.insert(lines.begin() + after,
               "   265*80*3000LONELY MARK 1981              33000000000N114000000000W   300.AZ");
  const std::string text = joined(lines);
  const Deck deck = read_deck(text);
  const DeckChecks checks = check_deck(deck, deck_check_options(deck));
  REQUIRE(checks.unobserved == std::vector<int>{3000});
  const std::vector<DeckWarning> lonely = of_kind(checks, WarningKind::UnobservedStation);
  REQUIRE(lonely.size() == 1);
  CHECK(lonely[0].deck_line == after + 1);
  CHECK(lonely[0].sequence == "265");
  CHECK_THAT(lonely[0].message, Catch::Contains("3000 (LONELY MARK 1981)"));

  // Adjusted as it stands, the deck fails: nothing determines station 3000.
  CHECK_THROWS_AS(adjust(deck), AdjustmentError);
  // Without it, the adjustment is that of the shipped deck.
  const Deck kept = without_unobserved_stations(deck);
  CHECK(kept.network.stations.size() == deck.network.stations.size() - 1);
  CHECK_FALSE(kept.network.find_station(3000));
  const AdjustmentResult with_lonely_removed = adjust(kept);
  const AdjustmentResult shipped = adjust(read_deck(arizona_text()));
  CHECK(with_lonely_removed.vtpv == Approx(shipped.vtpv).epsilon(1e-12));
  CHECK(with_lonely_removed.degrees_of_freedom == shipped.degrees_of_freedom);
}

TEST_CASE("A held *80* station no leg reads is dropped with its *FX*", "[deck_checks]") {
  std::vector<std::string> lines = lines_of(arizona_text());
  const int after = line_of(arizona_text(), "   260*80*2012");
  lines.insert(lines.begin() + after,
               "   265*80*3000LONELY MARK 1981              33000000000N114000000000W   300.AZ");
  lines.insert(lines.begin() + line_of(arizona_text(), "   310*FX*2012") + 1, "   315*FX*3000");
  const Deck deck = read_deck(joined(lines));
  const Deck kept = without_unobserved_stations(deck);
  CHECK(kept.network.held.size() == deck.network.held.size() - 1);
  CHECK(adjust(kept).vtpv == Approx(adjust(read_deck(arizona_text())).vtpv).epsilon(1e-12));
}

namespace {

// Horizontal distance of each reading of a known station from its *80* position, by hand
// (spherical, radius 6371 km: good to 0.5 % at these distances, enough to count).
std::vector<double> raw_distances(const Deck& deck) {
  std::vector<double> d;
  for (const Leg& leg : deck.network.legs)
    for (const Reading& r : leg.readings) {
      const auto s = deck.network.find_station(r.ssn);
      if (!s || !deck.network.stations[*s].known) continue;
      const Station& st = deck.network.stations[*s];
      const double north = (r.latitude - st.latitude) * 6371000.0;
      const double east = (r.longitude - st.longitude) * 6371000.0 * std::cos(st.latitude);
      d.push_back(std::hypot(north, east));
    }
  return d;
}

}  // namespace

TEST_CASE("A clean simulated grid has no far reading, though its legs drift far",
          "[deck_checks][simulator]") {
  // A clean 30 x 30 grid: no blunder and no wrong station number were planted (the truth
  // says so), but eq. 3.2 drifts the readings by tens to hundreds of metres along a leg.
  SimulationOptions options;
  options.course = "grid";
  options.grid_lines = 30;
  options.seed = 5;
  options.deck_scheme = "AAA";
  const Simulation sim = simulate(options);
  REQUIRE(sim.truth.blunders.empty());
  REQUIRE(sim.truth.wrong_stations.empty());
  const std::vector<double> raw = raw_distances(sim.deck);
  REQUIRE(raw.size() == 30u * 2u * 2u * 30u);  // 60 lines, each run forward and reverse
  // The drift is real: hundreds of readings lie more than FARREADING from their *80* position,
  // which a check of the raw distance would all call wrong station numbers.
  const auto far = std::count_if(raw.begin(), raw.end(), [](double d) { return d > 50.0; });
  CHECK(far >= 100);
  const DeckChecks checks = check_deck(sim.deck, deck_check_options(sim.deck));
  CHECK(of_kind(checks, WarningKind::FarReading).empty());
}

TEST_CASE("Every clean shipped deck has no far reading", "[deck_checks]") {
  for (const char* name :
       {"arizona", "arizona-calibration", "arizona-study", "arizona-thesis", "tutorial"}) {
    INFO(name);
    const Deck deck = read_deck(read_file(std::string(INERTC_DATA_DIR) + "/" + name + ".dat"));
    CHECK(of_kind(check_deck(deck, deck_check_options(deck)), WarningKind::FarReading).empty());
  }
}

TEST_CASE("A typo to an existing station several km away is warned at its line", "[deck_checks]") {
  // Arizona, sequence 390: 1005 -> 1006, whose *80* lies 6.2 km away (deck lines 8 and 9:
  // 28.7" of latitude and 3' 55.7" of longitude, 0.89 km north and 6.12 km east).
  const int line = line_of(arizona_text(), "   390*MK*1005");
  const Deck deck = read_deck(with_ssn(arizona_text(), line, "1006"));
  const std::vector<DeckWarning> far =
      of_kind(check_deck(deck, deck_check_options(deck)), WarningKind::FarReading);
  REQUIRE(far.size() == 1);
  CHECK(far[0].deck_line == line);
  CHECK(far[0].sequence == "390");
  CHECK(far[0].ssn == 1006);
  CHECK_THAT(far[0].message, Catch::Contains("after the leg's drift"));

  // The tutorial, sequence 210: 1003 -> 1004, about 7 km east; each leg has five readings only.
  const std::string tutorial = read_file(std::string(INERTC_DATA_DIR) + "/tutorial.dat");
  const int t_line = line_of(tutorial, "   210*MK*1003");
  const Deck t_deck = read_deck(with_ssn(tutorial, t_line, "1004"));
  const std::vector<DeckWarning> t_far =
      of_kind(check_deck(t_deck, deck_check_options(t_deck)), WarningKind::FarReading);
  REQUIRE(t_far.size() == 1);
  CHECK(t_far[0].deck_line == t_line);
  CHECK(t_far[0].ssn == 1004);
}
