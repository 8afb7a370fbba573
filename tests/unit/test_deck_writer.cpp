#include <catch2/catch.hpp>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "inertc/deck/deck_writer.hpp"
#include "support/text_files.hpp"

using namespace inertc;
using inertc::test::lines_of;

namespace {

/// Degrees, minutes, seconds to radians, the way a surveyor reads them off the card.
double dms(int d, int m, double s) {
  return (d + m / 60.0 + s / 3600.0) * M_PI / 180.0;
}

Station station(int ssn, std::string name, double lat, double lon, double h, int decimals) {
  Station s;
  s.ssn = ssn;
  s.name = std::move(name);
  s.latitude = lat;
  s.longitude = lon;
  s.elevation = h;
  s.elevation_decimals = decimals;
  return s;
}

Reading reading(ReadingKind kind, int ssn, double clock, double lat, double lon, double h,
                std::string remark = {}) {
  Reading r;
  r.kind = kind;
  r.ssn = ssn;
  r.clock = clock;
  r.latitude = lat;
  r.longitude = lon;
  r.elevation = h;
  r.remark = std::move(remark);
  return r;
}

/// Two stations, one held, one leg of two readings, an `*AS*` scheme.
Deck small_deck() {
  Deck d;
  d.title = "WRITER TEST";
  d.ellipsoid = Ellipsoid("CLARKE 1866", 6378206.4, 294.978698214);
  d.ellipsoid_from_deck = true;
  d.option_cards = {{"SDLAT=0.2", "ORDER=RCM"}};
  d.network.stations = {
      station(7, "ALPHA", -dms(10, 0, 0.5), dms(5, 30, 15.12345), 12.5, 1),
      station(1001, "LANG 1960 RM 4", dms(32, 40, 7.39636), -dms(114, 24, 29.94778), 104.0, 0)};
  HeldStation held;
  held.ssn = 7;
  held.sd_latitude = 0.002;
  held.sd_elevation = 1.0;
  d.network.held = {held, HeldStation{1001, {}, {}, {}, 0}};
  d.allocation_source = AllocationSource::Scheme;
  d.scheme_text = "DCA";
  d.study_cards = {{"ALL96", "FFF"}};
  Leg leg;
  leg.number = 1;
  leg.run = 1;
  leg.date = {1981, 3, 19};
  leg.direction = Direction::East;
  leg.remark = "FWD";
  // 08:05:07.25; and 1°59'59.999996" which rounds to the next minute, 2°00'00.00000".
  leg.readings = {reading(ReadingKind::Update, 1001, 8 * 3600 + 5 * 60 + 7.25, dms(32, 40, 7.39636),
                          -dms(114, 24, 29.94778), 104.0, "START"),
                  reading(ReadingKind::Mark, 7, 23 * 3600 + 59 * 60 + 59.994, dms(1, 59, 59.999996),
                          -0.0, -3.25)};
  d.network.legs = {leg};
  return d;
}

Deck controls_deck() {
  Deck d;
  d.title = "CONTROLS";
  d.allocation_source = AllocationSource::Controls;
  AllocationControl first;
  for (auto& f : first.fields) f.kind = ControlField::Kind::New;
  first.fields[2].kind = ControlField::Kind::Off;
  first.before_leg = 0;
  AllocationControl second;
  second.fields[0] = {ControlField::Kind::Reuse, 1};
  second.fields[8].kind = ControlField::Kind::New;
  second.before_leg = 1;
  d.controls = {first, second};
  ParameterWeight all_s7{6, std::nullopt, 394.0, 213.0, 0, 0};
  ParameterWeight s9_2{8, 2, 9.96e-14, 1e-14, 1, 0};
  d.weights = {all_s7, s9_2};
  d.study_cards = {{"DCA"}};
  for (int n = 1; n <= 2; ++n) {
    Leg leg;
    leg.number = n;
    leg.run = 1;
    leg.date = {1981, 3, 21};
    leg.direction = n == 1 ? Direction::North : Direction::South;
    d.network.legs.push_back(leg);
  }
  return d;
}

Deck rounding_deck() {
  Deck d;
  d.title = "ROUNDING";
  // 45°59'59.999994" rounds down, 45°59'59.999995" would round up: stay clear of the tie and
  // take 59.999996" (up, carries into degrees) and 0.000004" (down to zero).
  d.network.stations = {station(1, "UP", dms(45, 59, 59.999996), -dms(0, 0, 0.000004), 0.004, 2),
                        station(2, "DOWN", -dms(0, 0, 0.000004), dms(179, 59, 59.999996), 95.1, 1)};
  return d;
}

/// The controls deck with stations and readings, as the reader requires of a whole deck.
Deck controls_with_readings() {
  Deck d = controls_deck();
  const Deck small = small_deck();
  d.network.stations = small.network.stations;
  for (Leg& leg : d.network.legs) leg.readings = small.network.legs.front().readings;
  return d;
}

}  // namespace

TEST_CASE("The writer lays out every record in the contract's columns", "[deck_writer]") {
  const auto lines = lines_of(deck_text(small_deck()));
  // Columns 1-6 sequence, 7-10 code; the fields worked out by hand from data/DECK-FORMAT.md.
  const std::vector<std::string> expected{
      "    10*AA*WRITER TEST",
      // 11-50 name, 51-60 a in mm, 61-70 1/f with 7 implied decimals (294.9786982|14).
      "    20*13*CLARKE 1866" + std::string(29, ' ') + "6378206400" + "2949786982",
      "    30*OP*SDLAT=0.2 ORDER=RCM",
      // 11-14 SSN, 15-44 name, 45-55 latitude, 56 N/S, 57-68 longitude, 69 E/W, 70-76 elev.
      "    40*80*   7ALPHA" + std::string(25, ' ') + "10000050000S" + "005301512345E" + "   12.5",
      "    50*80*1001LANG 1960 RM 4" + std::string(16, ' ') + "32400739636N" + "114242994778W" +
          "   104.",
      // 11-14 SSN, 15-24 / 25-34 / 35-44 standard errors, blank when not given.
      "    60*FX*   7     0.002" + std::string(10, ' ') + "        1.",
      "    70*FX*1001",
      "    80*AS*DCA",
      "    90*ST*ALL96 FFF",
      // 11-14 leg, 15-18 run, 19-26 date, 27 direction, 28- remark.
      "   100*LG*   1   119810319EFWD",
      // 11-14 SSN, 15-22 HHMMSSss, 24-34 lat, 35, 36-47 lon, 48, 49-57 elevation, 58- remark.
      "   110*UP*100108050725 32400739636N114242994778W  104.000START",
      // 23:59:59.994 -> 23595999; a -0 longitude has no hemisphere of its own: E.
      "   120*MK*   723595999 02000000000N000000000000E   -3.250",
  };
  REQUIRE(lines.size() == expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    INFO("card " << i + 1);
    CHECK(lines[i] == expected[i]);
  }
}

TEST_CASE("The writer rounds angles once, from the radians", "[deck_writer]") {
  const Deck d = rounding_deck();
  const auto lines = lines_of(deck_text(d));
  REQUIRE(lines.size() == 3);
  // -0.000004" of longitude rounds to zero: E, like every zero.
  CHECK(lines[1] == "    20*80*   1UP" + std::string(28, ' ') + "46000000000N000000000000E   0.00");
  // Rounded to zero: no hemisphere of its own (N, as the listing prints it); the longitude
  // carries to 180°.
  CHECK(lines[2] ==
        "    30*80*   2DOWN" + std::string(26, ' ') + "00000000000N180000000000E   95.1");
}

TEST_CASE("Allocation controls and weights stand before the legs they were read before",
          "[deck_writer]") {
  const Deck d = controls_deck();
  const auto lines = lines_of(deck_text(d));
  const std::vector<std::string> expected{
      "    10*AA*CONTROLS",
      // 5-column fields at 11-15, 16-20, ..., 51-55, right-justified.
      "    20*AL*  NEW  NEW  OFF  NEW  NEW  NEW  NEW  NEW  NEW",
      // 11 category, 12-16 number (blank: all), 17-36 value, 37-56 standard error.
      "    30*PW*7" + std::string(17, ' ') + "3.94E+02" + std::string(12, ' ') + "2.13E+02",
      "    40*ST*DCA",
      "    50*LG*   1   119810321N",
      "    60*AL*    1" + std::string(35, ' ') + "  NEW",
      "    70*PW*9    2" + std::string(12, ' ') + "9.96E-14" + std::string(15, ' ') + "1E-14",
      "    80*LG*   2   119810321S",
  };
  REQUIRE(lines.size() == expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    INFO("card " << i + 1);
    CHECK(lines[i] == expected[i]);
  }
}

TEST_CASE("Comment lines come first and start with '# '", "[deck_writer]") {
  Deck d;
  d.title = "COMMENTED";
  std::ostringstream out;
  write_deck(d, out, {"inertc-sim --seed 1", "second"});
  CHECK(out.str() == "# inertc-sim --seed 1\n# second\n    10*AA*COMMENTED\n");
}

#include "inertc/deck/deck_reader.hpp"

TEST_CASE("Writing what the reader read gives the same cards", "[deck_writer]") {
  // Canonical decks written by hand-built data models: read back, write again, compare.
  for (const std::string& text : {deck_text(small_deck()), deck_text(controls_with_readings())}) {
    const Deck read = read_deck(text);
    CHECK(deck_text(read) == text);
  }
}

TEST_CASE("A clock that rounds up to midnight is written as 00000000", "[deck_writer]") {
  Deck d;
  d.title = "MIDNIGHT";
  Leg leg;
  leg.number = 1;
  leg.run = 1;
  leg.date = {1981, 3, 19};
  leg.readings = {reading(ReadingKind::Update, 1, 86399.996, 0.0, 0.0, 0.0)};
  d.network.legs = {leg};
  const auto lines = lines_of(deck_text(d));
  REQUIRE(lines.size() == 3);
  CHECK(lines[2] == "    30*UP*   100000000 00000000000N000000000000E    0.000");
}
