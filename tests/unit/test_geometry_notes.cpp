// Held stations that lie nearly on one line, found on edits of the Arizona deck. Expected
// distances come from GeographicLib's geodesics and a plane cross product, not from the notes.
#include <GeographicLib/Geodesic.hpp>
#include <catch2/catch.hpp>
#include <cmath>

#include "inertc/adjustment/geometry_notes.hpp"
#include "inertc/deck/deck_reader.hpp"
#include "support/deck_edits.hpp"
#include "support/truth_decks.hpp"

using namespace inertc;
using namespace inertc::test;

namespace {

std::string without_held(const std::string& text, const std::vector<std::string>& ssns) {
  std::vector<std::string> kept;
  for (const std::string& line : lines_of(text)) {
    bool drop = false;
    for (const std::string& ssn : ssns)
      drop |= is_record(line, "*FX*") && line.substr(10, 4) == ssn;
    if (!drop) kept.push_back(line);
  }
  return joined(kept);
}

double distance(const Deck& deck, int a, int b) {
  const Station& s = deck.network.stations[*deck.network.find_station(a)];
  const Station& t = deck.network.stations[*deck.network.find_station(b)];
  double s12 = 0.0;
  constexpr double deg = 180.0 / M_PI;
  deck.ellipsoid.geodesic().Inverse(s.latitude * deg, s.longitude * deg, t.latitude * deg,
                                    t.longitude * deg, s12);
  return s12;
}

}  // namespace

TEST_CASE("The shipped free Arizona deck holds no collinear stations", "[geometry]") {
  // 1001, 1007, 1013 east-west and 2007, 2012 north: an L, not a line.
  CHECK(collinear_held_stations(read_deck(arizona_text())).empty());
}

TEST_CASE("Held stations along one traverse line are named", "[geometry]") {
  // Holding only the junction and the north line's midpoint and far end: 1001, 2007, 2012.
  const Deck deck = read_deck(without_held(arizona_text(), {"1007", "1013"}));
  const std::vector<CollinearHeldStations> notes = collinear_held_stations(deck);
  REQUIRE(notes.size() == 1);
  const CollinearHeldStations& note = notes[0];
  CHECK(note.ssns == std::vector<int>{1001, 2007, 2012});
  // The extent along the line is about the 1001-2012 geodesic (90 km).
  const double span = distance(deck, 1001, 2012);
  CHECK(note.length == Approx(span).epsilon(0.01));
  // Triangle 1001-2007-2012: the height of 2007 over the side 1001-2012, by Heron's formula,
  // bounds the best-fitting line's largest offset (that line is no farther from the three).
  const double a = distance(deck, 1001, 2007), b = distance(deck, 2007, 2012), c = span;
  const double p = 0.5 * (a + b + c);
  const double height = 2.0 * std::sqrt(p * (p - a) * (p - b) * (p - c)) / c;
  CHECK(note.offset <= height * 1.001);
  CHECK(note.offset >= height / 3.0);
  CHECK(note.offset < kNearlyCollinear * note.length);
  CHECK_THAT(note.words, Catch::StartsWith("held stations 1001, 2007 and 2012 lie within "));
  CHECK_THAT(note.words, Catch::EndsWith("rotation about that line is weakly fixed"));
}

TEST_CASE("Two held stations are named too", "[geometry]") {
  const Deck deck = read_deck(without_held(arizona_text(), {"1007", "1013", "2007"}));
  const std::vector<CollinearHeldStations> notes = collinear_held_stations(deck);
  REQUIRE(notes.size() == 1);
  CHECK(notes[0].ssns == std::vector<int>{1001, 2012});
  CHECK(notes[0].length == Approx(distance(deck, 1001, 2012)).epsilon(1e-3));
  CHECK_THAT(notes[0].words, Catch::Contains("only 1001 and 2012 are held"));
}
