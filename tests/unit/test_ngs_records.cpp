// Genuine NGS station records read beside inertc's own `*80*` form. The sample cards are built
// here column by column from NGS's published layouts (Blue Book Volume I, the *80* control point
// and *86* height records; the 1987 *80* of NGS's TOLADD documentation, Appendix A; see
// data/DECK-FORMAT.md), not by inertc's writer, so that a reader and a writer that agreed on a
// wrong column would still fail here.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <string>

#include "inertc/deck/deck_error.hpp"
#include "inertc/deck/deck_reader.hpp"

namespace {

/// A card: `text` placed from 1-based column `first`, blanks elsewhere.
struct CardText {
  std::string image = std::string(80, ' ');
  CardText& at(int first, const std::string& text) {
    // Column by column (std::string::replace draws GCC 12's false -Wrestrict here).
    for (std::size_t k = 0; k < text.size(); ++k)
      image.at(static_cast<std::size_t>(first - 1) + k) = text[k];
    return *this;
  }
  [[nodiscard]] std::string line() const {
    const auto end = image.find_last_not_of(' ');
    return image.substr(0, end + 1) + '\n';
  }
};

/// An NGS `*80*` control point: SSN 11-14, name 15-44, latitude DDMMSSsssss 45-55, N/S 56,
/// longitude DDDMMSSsssss 57-68, E/W 69; the rest is the caller's.
CardText control_point(int sequence, const std::string& ssn, const std::string& name) {
  CardText c;
  const std::string seq = std::to_string(sequence);
  c.at(7 - static_cast<int>(seq.size()), seq).at(7, "*80*").at(11, ssn).at(15, name);
  c.at(45, "32400739636").at(56, "N").at(57, "114242994778").at(69, "W");
  return c;
}

constexpr double kArcSecond = std::numbers::pi / 180.0 / 3600.0;
const double kLatitude = (32.0 + 40.0 / 60.0 + 7.39636 / 3600.0) * std::numbers::pi / 180.0;

/// A deck of `stations` and one leg from the station `ssn` (a deck needs a leg) to a new point.
std::string deck_with(const std::string& stations, int ssn = 1) {
  const std::string number = std::to_string(ssn);
  const std::string legs = CardText()
                               .at(4, "900")
                               .at(7, "*LG*")
                               .at(14, "1")
                               .at(18, "1")
                               .at(19, "19810319")
                               .at(27, "E")
                               .line() +
                           CardText()
                               .at(4, "910")
                               .at(7, "*UP*")
                               .at(15 - static_cast<int>(number.size()), number)
                               .at(15, "08000000")
                               .at(24, "32400739636N114242994778W")
                               .at(51, "104.000")
                               .line() +
                           CardText()
                               .at(4, "920")
                               .at(7, "*MK*")
                               .at(11, "9999")
                               .at(15, "08300000")
                               .at(24, "32400839636N114242994778W")
                               .at(51, "104.000")
                               .line();
  return CardText().at(5, "10").at(7, "*AA*").at(11, "NGS RECORDS").line() + stations + legs;
}

}  // namespace

TEST_CASE("NGS current layout: *80* with 70-76 blank and its *86* orthometric height",
          "[deck][ngs]") {
  // The *86* of NGS's sample B-file, column by column: SSN 11-14, blanks 15-16, orthometric
  // height MMMMmmm in 17-23 (3 implied decimals), its code in 24, order/class 25-26, NGSIDB
  // indicator 27, datum 28-29, ellipsoid height 46-52 with code, order/class, datum 53-56.
  CardText station = control_point(20, "0008", "B 490");
  station.at(77, "AZ").at(79, "AA");
  CardText height;
  height.at(5, "30").at(7, "*86*").at(11, "0008").at(17, "2136215").at(24, "K").at(27, "N");
  height.at(28, "88").at(46, "2112757").at(53, "A").at(54, "41").at(56, "A");
  // A second station whose height is negative: '-' just left of the first digit.
  CardText low = control_point(40, "0009", "BELOW SEA LEVEL");
  low.at(77, "CA");
  CardText low_height;
  low_height.at(5, "50").at(7, "*86*").at(11, "0009").at(17, "-012345").at(24, "K");
  const inertc::Deck deck = inertc::read_deck(
      deck_with(station.line() + height.line() + low.line() + low_height.line(), 8));
  REQUIRE(deck.network.stations.size() == 3);  // and the leg's new point
  const inertc::Station& s = deck.network.stations[0];
  CHECK(s.ssn == 8);
  CHECK(s.name == "B 490");
  CHECK(std::abs(s.latitude - kLatitude) < 1e-6 * kArcSecond);
  CHECK(s.elevation == Approx(2136.215).margin(1e-9));
  CHECK(s.elevation_decimals == 3);  // thesis Table 1: a held elevation then weighs 0.01 m
  CHECK(s.state_code == "AZ");
  CHECK(s.order_type == "AA");
  CHECK(deck.network.stations[1].elevation == Approx(-12.345).margin(1e-9));
  CHECK(deck.record_counts.at("*86*") == 2);
}

TEST_CASE("NGS 1987 layout: elevation EEEEee in 70-75 with an implied point and a code in 76",
          "[deck][ngs]") {
  CardText station = control_point(20, "1001", "LANG 1960 RM 4");
  station.at(70, "010400").at(76, "B").at(77, "AZ");  // 0104.00 m, code B
  CardText blank_code = control_point(30, "1002", "BEACON");
  blank_code.at(72, "9531");  // 95.31 m, right-justified, no code
  const inertc::Deck deck = inertc::read_deck(deck_with(station.line() + blank_code.line(), 1001));
  REQUIRE(deck.network.stations.size() == 3);  // and the leg's new point
  CHECK(deck.network.stations[0].elevation == Approx(104.0).margin(1e-12));
  CHECK(deck.network.stations[0].elevation_decimals == 2);
  CHECK(deck.network.stations[1].elevation == Approx(95.31).margin(1e-12));
  CHECK(deck.network.stations[0].state_code == "AZ");
}

TEST_CASE("inertc's own *80* form reads as before beside the NGS layouts", "[deck][ngs]") {
  CardText station = control_point(20, "1001", "LANG 1960 RM 4");
  station.at(70, "  95.1").at(77, "AZ");  // explicit point: one decimal, 0.1 m
  const inertc::Deck deck = inertc::read_deck(deck_with(station.line(), 1001));
  CHECK(deck.network.stations[0].elevation == Approx(95.1).margin(1e-12));
  CHECK(deck.network.stations[0].elevation_decimals == 1);
}

namespace {

/// The first diagnostic of a deck that must fail.
inertc::DeckDiagnostic first_error(const std::string& text) {
  try {
    (void)inertc::read_deck(text);
  } catch (const inertc::DeckError& e) {
    REQUIRE_FALSE(e.diagnostics().empty());
    return e.diagnostics().front();
  }
  FAIL("the deck was read");
  return {};
}

}  // namespace

TEST_CASE("NGS records: a misplaced *86* is named with its line and columns", "[deck][ngs]") {
  CardText height;
  height.at(5, "30").at(7, "*86*").at(11, "0008").at(17, "2136215");
  SECTION("an *86* with no *80* before it") {
    const auto d = first_error(deck_with(height.line()));
    CHECK(d.line == 2);
    CHECK(d.first_column == 11);
    CHECK(d.last_column == 14);
    CHECK(d.expected.find("right after the *80*") != std::string::npos);
  }
  SECTION("an *86* of another station") {
    CardText station = control_point(20, "0007", "OTHER");
    const auto d = first_error(deck_with(station.line() + height.line()));
    CHECK(d.line == 3);
    CHECK(d.expected.find("(7)") != std::string::npos);
  }
  SECTION("an *86* after an *80* that has its own elevation") {
    CardText station = control_point(20, "0008", "B 490");
    station.at(70, "2136.2");
    const auto d = first_error(deck_with(station.line() + height.line()));
    CHECK(d.line == 3);
    CHECK(d.first_column == 17);
    CHECK(d.last_column == 23);
  }
  SECTION("a height with a decimal point in the implied-decimal field") {
    CardText station = control_point(20, "0008", "B 490");
    CardText dotted;
    dotted.at(5, "30").at(7, "*86*").at(11, "0008").at(17, "2136.21");
    const auto d = first_error(deck_with(station.line() + dotted.line()));
    CHECK(d.line == 3);
    CHECK(d.first_column == 17);
    CHECK(d.expected.find("MMMMmmm") != std::string::npos);
  }
  SECTION("a digit in column 76 is neither layout") {
    CardText station = control_point(20, "1001", "LANG");
    station.at(70, "1040001");
    const auto d = first_error(deck_with(station.line()));
    CHECK(d.first_column == 70);
    CHECK(d.last_column == 76);
  }
}
