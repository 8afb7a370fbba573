// --bluebook: the adjusted positions written as NGS `*80*` and `*86*` cards read back, by hand
// (the columns of NGS's current layout, data/DECK-FORMAT.md) and by the deck reader, to the card's
// resolution, and taken as the stations of the same deck they give the same adjustment again (the
// held stations aside, only starting values change).
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "inertc/adjustment/adjustment.hpp"
#include "inertc/adjustment/adjustment_report.hpp"
#include "inertc/deck/deck_reader.hpp"
#include "inertc/report/bluebook_writer.hpp"
#include "support/text_files.hpp"
#include "support/truth_decks.hpp"

namespace {

using inertc::AdjustedStation;
using inertc::Deck;

constexpr double kArcSecond = std::numbers::pi / 180.0 / 3600.0;

std::string fmt_ssn(int ssn) {
  std::string text = std::to_string(ssn);
  return std::string(4 - text.size(), '0') + text;
}

using inertc::test::lines_of;

bool is_station_card(const std::string& line) {
  return line.size() >= 10 && (line.compare(6, 4, "*80*") == 0 || line.compare(6, 4, "*86*") == 0);
}

/// The deck `text` with its `*80*` cards replaced by `cards`, put where the first one stood.
std::string with_stations(const std::string& text, const std::vector<std::string>& cards) {
  std::string out;
  bool placed = false;
  for (const std::string& line : lines_of(text)) {
    if (!is_station_card(line)) {
      out += line + '\n';
      continue;
    }
    if (placed) continue;
    for (const std::string& card : cards) out += card + '\n';
    placed = true;
  }
  return out;
}

/// The deck without the `*80*` card of station `ssn`: it becomes a new point.
std::string without_station(const std::string& text, int ssn) {
  const std::string field = std::string(4 - std::to_string(ssn).size(), ' ') + std::to_string(ssn);
  std::string out;
  for (const std::string& line : lines_of(text))
    if (!(is_station_card(line) && line.compare(10, 4, field) == 0)) out += line + '\n';
  return out;
}

/// An angle field `[D]DDMMSSsssss` and its hemisphere letter, decoded by hand (radians).
double angle(const std::string& card, std::size_t first, int degree_digits, char negative) {
  const std::size_t d = static_cast<std::size_t>(degree_digits);
  const double degrees = std::stod(card.substr(first, d));
  const double minutes = std::stod(card.substr(first + d, 2));
  const double seconds = std::stod(card.substr(first + d + 2, 7)) * 1e-5;
  const double value = (degrees + minutes / 60.0 + seconds / 3600.0) * std::numbers::pi / 180.0;
  return card[first + d + 9] == negative ? -value : value;
}

struct BluebookRun {
  Deck deck;
  std::vector<AdjustedStation> stations;
};

BluebookRun adjust_text(const std::string& text) {
  BluebookRun a{inertc::read_deck(text), {}};
  const inertc::AdjustmentResult result = inertc::adjust(a.deck);
  REQUIRE(result.converged);
  a.stations = inertc::adjusted_stations(a.deck, result);
  return a;
}

std::string bluebook_of(const BluebookRun& a) {
  std::ostringstream out;
  inertc::write_bluebook(a.deck, a.stations, out);
  return out.str();
}

std::vector<std::string> station_cards(const std::string& bluebook) {
  std::vector<std::string> cards;
  for (const std::string& line : lines_of(bluebook))
    if (is_station_card(line)) cards.push_back(line);
  return cards;
}

}  // namespace

TEST_CASE("Blue Book cards hold every adjusted station to 1e-5 arc-second and 1 mm", "[bluebook]") {
  // Station 1004 loses its *80* card: the deck then has a new point, which must be written too.
  const std::string text = without_station(inertc::test::arizona_text(), 1004);
  const BluebookRun first = adjust_text(text);
  REQUIRE(std::count_if(first.stations.begin(), first.stations.end(),
                        [](const AdjustedStation& s) { return s.is_new; }) == 1);
  const std::string bluebook = bluebook_of(first);
  const std::vector<std::string> cards = station_cards(bluebook);
  // Nothing but the pairs: no comment lines, which NGS tools do not know.
  REQUIRE(lines_of(bluebook).size() == 2 * first.stations.size());
  REQUIRE(cards.size() == 2 * first.stations.size());

  // By hand, from NGS's current layout: *80* SSN 11-14 with its zeros, latitude 45-55 and N/S
  // in 56, longitude 57-68 and E/W in 69, 70-76 blank, state code 77-78; then *86* with the
  // same SSN and the orthometric height in 17-23, 3 implied decimals.
  for (std::size_t i = 0; i < first.stations.size(); ++i) {
    const std::string card = cards[2 * i] + std::string(80 - cards[2 * i].size(), ' ');
    const std::string height = cards[2 * i + 1];
    const AdjustedStation& s = first.stations[i];
    INFO(card << '\n' << height);
    CHECK(cards[2 * i].size() <= 80);
    CHECK(card.substr(6, 4) == "*80*");
    CHECK(card.substr(10, 4) == fmt_ssn(s.ssn));
    CHECK(std::abs(angle(card, 44, 2, 'S') - s.latitude) <= 0.5e-5 * kArcSecond * (1 + 1e-9));
    CHECK(std::abs(angle(card, 56, 3, 'W') - s.longitude) <= 0.5e-5 * kArcSecond * (1 + 1e-9));
    CHECK(card.substr(69, 7) == "       ");
    CHECK(card.substr(76, 2) == (s.is_new ? "  " : "AZ"));
    CHECK(height.substr(6, 4) == "*86*");
    CHECK(height.substr(10, 4) == fmt_ssn(s.ssn));
    CHECK(height.size() == 23);
    CHECK(std::abs(std::stod(height.substr(16, 7)) / 1000.0 - s.elevation) <= 0.0005 + 1e-12);
    CHECK(height.substr(16, 7).find_first_not_of(" -0123456789") == std::string::npos);
  }

  // By the reader, as the stations of the same deck: the new point is then a known station.
  const Deck reread = inertc::read_deck(with_stations(text, cards));
  REQUIRE(reread.network.stations.size() == first.stations.size());
  for (std::size_t i = 0; i < first.stations.size(); ++i) {
    const inertc::Station& s = reread.network.stations[i];
    REQUIRE(s.ssn == first.stations[i].ssn);
    CHECK(s.known);
    CHECK(std::abs(s.latitude - first.stations[i].latitude) <= 0.5e-5 * kArcSecond * (1 + 1e-9));
    CHECK(std::abs(s.longitude - first.stations[i].longitude) <= 0.5e-5 * kArcSecond * (1 + 1e-9));
    CHECK(std::abs(s.elevation - first.stations[i].elevation) <= 0.0005 + 1e-12);
  }
}

TEST_CASE("The Blue Book cards as the stations of the deck reproduce its adjustment",
          "[bluebook]") {
  // Only the held stations' coordinates are observations; the others' are starting values,
  // which change the iterations but not the solution. A held station's card value moves from
  // the deck's to its adjusted value (a shift of the order of its 1 mm standard error), which
  // moves the solution by a fraction of that.
  const std::string text = without_station(inertc::test::arizona_text(), 1004);
  const BluebookRun first = adjust_text(text);
  const BluebookRun second = adjust_text(with_stations(text, station_cards(bluebook_of(first))));
  REQUIRE(second.stations.size() == first.stations.size());
  for (std::size_t i = 0; i < first.stations.size(); ++i) {
    const AdjustedStation& a = first.stations[i];
    const AdjustedStation& b = second.stations[i];
    INFO("station " << a.ssn);
    REQUIRE(b.ssn == a.ssn);
    CHECK(std::abs(b.latitude - a.latitude) <= 1e-5 * kArcSecond);
    CHECK(std::abs(b.longitude - a.longitude) <= 1e-5 * kArcSecond);
    CHECK(std::abs(b.elevation - a.elevation) <= 0.001);
  }
}
