// The wide numbering (NUMBERS=WIDE, card_layout.hpp): station numbers of 7 digits, leg and run
// numbers of 6, for networks beyond 9,999 stations or legs. The second method is the standard
// numbering itself: the same survey written either way must read to the same network and give
// the same adjustment, and a wide deck must come back from the writer card for card.

#include <catch2/catch.hpp>
#include <sstream>

#include "inertc/adjustment/adjustment.hpp"
#include "inertc/deck/card.hpp"
#include "inertc/deck/deck_error.hpp"
#include "inertc/deck/deck_reader.hpp"
#include "inertc/deck/deck_writer.hpp"
#include "inertc/program/program.hpp"
#include "inertc/report/listing.hpp"
#include "inertc/simulator/simulator.hpp"
#include "support/text_files.hpp"
#include "support/truth_decks.hpp"

using namespace inertc;
using inertc::test::arizona_deck;
using inertc::test::lines_of;

namespace {

// The deck sections of the listing (sections 1 and 2), as the check listing prints them.
std::string listing_text(const Deck& deck) {
  std::ostringstream out;
  Listing listing(out, {deck.title, 0});
  write_check_sections(listing, deck);
  return out.str();
}

// What a deck error says: its diagnostics, one per line.
std::string messages(const DeckError& e) {
  std::string out;
  for (const DeckDiagnostic& d : e.diagnostics()) out += d.message() + "\n";
  return out;
}

// Columns first..last (1-based) of a card, blanks included.
std::string columns(const std::string& card, int first, int last) {
  std::string padded = card;
  padded.resize(80, ' ');
  return padded.substr(static_cast<std::size_t>(first - 1),
                       static_cast<std::size_t>(last - first + 1));
}

}  // namespace

TEST_CASE("A grid of 101 x 101 stations is written wide and comes back card for card") {
  SimulationOptions options;
  options.course = "grid";
  options.grid_lines = 101;
  options.deck_scheme = "AAA";
  const Deck simulated = simulate(options).deck;
  REQUIRE(simulated.network.stations.size() == 101u * 101u);
  REQUIRE(needs_wide_numbering(simulated.network));
  CHECK(simulated.options.numbering == Numbering::Wide);
  const std::string text = deck_text(simulated);
  const Deck read = read_deck(text);
  CHECK(read.options.numbering == Numbering::Wide);
  CHECK(deck_text(read) == text);
  REQUIRE(read.network.stations.size() == simulated.network.stations.size());
  int largest = 0;
  for (const Station& s : read.network.stations) largest = std::max(largest, s.ssn);
  CHECK(largest == 1000 * 101 + 101);  // row 101, column 101
  REQUIRE(read.network.legs.size() == simulated.network.legs.size());
  for (std::size_t l = 0; l < read.network.legs.size(); l += 37) {
    const Leg& a = read.network.legs[l];
    const Leg& b = simulated.network.legs[l];
    REQUIRE(a.readings.size() == b.readings.size());
    for (std::size_t r = 0; r < a.readings.size(); ++r) {
      CHECK(a.readings[r].ssn == b.readings[r].ssn);
      // To the card's 1e-5 arc-second and millimetre.
      CHECK(std::abs(a.readings[r].latitude - b.readings[r].latitude) < 5e-11);
      CHECK(std::abs(a.readings[r].elevation - b.readings[r].elevation) <= 0.0005);
    }
  }
  // The columns of the contract (data/DECK-FORMAT.md): the option card after the title, then a
  // station number right-aligned in 11-17 and its name from 18; a reading's number in 11-17, its
  // time in 18-25 and its latitude from 27.
  const std::vector<std::string> cards = lines_of(text);
  REQUIRE(cards.size() > 3);
  CHECK(columns(cards[1], 7, 22) == "*OP*NUMBERS=WIDE");
  const auto station = std::find_if(
      cards.begin(), cards.end(), [](const std::string& c) { return columns(c, 7, 10) == "*80*"; });
  REQUIRE(station != cards.end());
  CHECK(columns(*station, 11, 17) == "   1001");
  CHECK(columns(*station, 18, 29) == "GRID R1 C1  ");
  const auto update = std::find_if(
      cards.begin(), cards.end(), [](const std::string& c) { return columns(c, 7, 10) == "*UP*"; });
  REQUIRE(update != cards.end());
  CHECK(columns(*update, 11, 17) == "   1001");
  CHECK(columns(*update, 18, 25) == "08000000");
  CHECK(columns(*update, 26, 26) == " ");
  CHECK(columns(*update, 38, 38) == "N");
  CHECK(columns(*update, 51, 51) == "W");
}

TEST_CASE("The same survey numbered wide gives the same adjustment") {
  const Deck standard = arizona_deck();
  REQUIRE(standard.options.numbering == Numbering::Standard);
  REQUIRE_FALSE(needs_wide_numbering(standard.network));
  // Every station number + 1,000,000 and every leg and run number + 100,000: numbers no
  // standard card can hold.
  Deck wide = standard;
  wide.options.numbering = Numbering::Wide;
  for (Station& s : wide.network.stations) s.ssn += 1000000;
  for (HeldStation& h : wide.network.held) h.ssn += 1000000;
  for (Leg& leg : wide.network.legs) {
    leg.number += 100000;
    leg.run += 100000;
    for (Reading& r : leg.readings) r.ssn += 1000000;
  }
  REQUIRE(needs_wide_numbering(wide.network));
  const std::string text = deck_text(wide);
  const Deck read = read_deck(text);
  CHECK(deck_text(read) == text);
  REQUIRE(read.network.stations.size() == standard.network.stations.size());
  for (std::size_t k = 0; k < read.network.stations.size(); ++k)
    CHECK(read.network.stations[k].ssn == standard.network.stations[k].ssn + 1000000);
  CHECK(read.network.legs.front().number == standard.network.legs.front().number + 100000);
  const AdjustmentResult a = adjust(standard);
  const AdjustmentResult b = adjust(read);
  CHECK(b.degrees_of_freedom == a.degrees_of_freedom);
  CHECK(b.vtpv == Approx(a.vtpv).epsilon(1e-12));
  REQUIRE(b.values.size() == a.values.size());
  CHECK((b.values - a.values).cwiseAbs().maxCoeff() < 1e-15);
  // The listing says which numbering it read; a standard deck's says nothing of it.
  CHECK(listing_text(read).find("NUMBERS    WIDE") != std::string::npos);
  CHECK(listing_text(standard).find("NUMBERS    ") == std::string::npos);
}

TEST_CASE("Numbers too wide for the numbering are deck errors naming their columns") {
  const std::string head =
      "    10*AA*WIDE NUMBERS\n"
      "    20*OP*NUMBERS=WIDE\n";
  SECTION("a station card of the standard layout in a wide deck") {
    // The number in columns 11-14 and the name from 15, as a 4-digit deck has them: the wide
    // station number field, 11-17, holds "1001GRI".
    const std::string deck = head +
                             "    30*80*1001GRID R1 C1                    "
                             "33000000000N111594844342W  400.0AZ\n";
    REQUIRE(columns(lines_of(deck)[2], 11, 17) == "1001GRI");
    try {
      (void)read_deck(deck);
      FAIL("no deck error");
    } catch (const DeckError& e) {
      const std::string what = messages(e);
      INFO(what);
      CHECK(what.find("deck line 3, columns 11-17 (*80* SSN)") != std::string::npos);
      CHECK(what.find("found \"1001GRI\"") != std::string::npos);
    }
  }
  SECTION("NUMBERS takes STANDARD or WIDE") {
    try {
      (void)read_deck("    10*AA*T\n    20*OP*NUMBERS=NARROW\n");
      FAIL("no deck error");
    } catch (const DeckError& e) {
      INFO(messages(e));
      CHECK(messages(e).find("NUMBERS=STANDARD or WIDE") != std::string::npos);
    }
  }
}

TEST_CASE("The writer leaves a sequence number blank beyond 999,999") {
  Deck deck = arizona_deck();
  // 100,050 known stations: more than 99,999 cards, so the last ones get no sequence number.
  const Station model = deck.network.stations.front();
  deck.network.stations.clear();
  deck.network.held.clear();
  deck.network.legs.clear();
  deck.options.numbering = Numbering::Wide;
  for (int k = 0; k < 100050; ++k) {
    Station s = model;
    s.ssn = 1000000 + k;
    s.known = true;
    deck.network.stations.push_back(s);
  }
  const std::vector<std::string> cards = lines_of(deck_text(deck));
  REQUIRE(cards.size() > 100000u);
  CHECK(columns(cards[99998], 1, 6) == "999990");
  CHECK(columns(cards[99999], 1, 10) == "      *80*");
  const auto last = std::find_if(cards.rbegin(), cards.rend(),
                                 [](const std::string& c) { return columns(c, 7, 10) == "*80*"; });
  REQUIRE(last != cards.rend());
  CHECK(columns(*last, 1, 17) == "      *80*1100049");
}
