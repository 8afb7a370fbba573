// One test per rule of the deck contract: the reader reports the exact line, columns and
// record code of the offending field, and which rule it broke (what was expected).

#include <catch2/catch.hpp>

#include "inertc/deck/deck_reader.hpp"
#include "support/deck_cards.hpp"

using namespace inertc;
using namespace inertc::test;

namespace {

std::string up(int ssn, std::string_view time) {
  return reading("*UP*", ssn, time, "32400739636", 'N', "114242994778", 'W', "104.");
}
std::string mk(int ssn, std::string_view time) {
  return reading("*MK*", ssn, time, "32450000000", 'N', "114300000000", 'W', "95.1");
}
std::string station1() {
  return station(1, "ONE", "32400739636", 'N', "114242994778", 'W', "104.");
}
std::string station2() {
  return station(2, "TWO", "32450000000", 'N', "114300000000", 'W', "95.1");
}

/// A valid deck: line 1 *AA*, 2-3 *80*, 4 *LG*, 5 *UP*, 6 *MK*.
std::vector<std::string> base() {
  return {title("ERRORS"),   station1(),       station2(), leg(1, 1, "19810319", 'N'),
          up(1, "08000000"), mk(2, "08300000")};
}

std::vector<std::string> with(std::vector<std::string> cards, std::size_t at, std::string card) {
  cards.insert(cards.begin() + static_cast<long>(at), std::move(card));
  return cards;
}

std::vector<DeckDiagnostic> diagnostics_of(const std::string& text) {
  try {
    (void)read_deck(text);
  } catch (const DeckError& e) {
    return e.diagnostics();
  }
  return {};
}

/// The deck has exactly one error, at this line, these columns, on this record, and it is the
/// rule whose expectation contains `rule`.
void check_error(const std::vector<std::string>& cards, int line, int first, int last,
                 const std::string& record, const std::string& rule) {
  const auto d = diagnostics_of(deck_text(cards));
  INFO(deck_text(cards));
  for (const auto& x : d) INFO(x.message());
  REQUIRE(d.size() == 1);
  INFO(d[0].message());
  CHECK(d[0].line == line);
  CHECK(d[0].first_column == first);
  CHECK(d[0].last_column == last);
  CHECK(d[0].record == record);
  CHECK_THAT(d[0].expected, Catch::Contains(rule));
}

}  // namespace

TEST_CASE("Deck errors: the base deck is valid", "[deck_errors]") {
  CHECK(diagnostics_of(deck_text(base())).empty());
}

TEST_CASE("Deck errors: the message format", "[deck_errors]") {
  auto cards = base();
  cards[1] = station(1, "ONE", "3240O739636", 'N', "114242994778", 'W', "104.");
  const auto d = diagnostics_of(deck_text(cards));
  REQUIRE(d.size() == 1);
  CHECK(d[0].message() ==
        "deck line 2, columns 45-55 (*80* latitude): expected 11 digits DDMMSSsssss, found "
        "\"3240O739636\"");
}

TEST_CASE("Deck errors: cards and lines", "[deck_errors]") {
  SECTION("unknown record code") {
    check_error(with(base(), 3, "      *XX* WHAT"), 4, 7, 10, "",
                "a record code *AA* *13* *OP* *80* *86* *FX* *AS* *AL* *PW* *ST* *LG* *UP* *MK*");
  }
  SECTION("line too long") {
    auto cards = base();
    cards[1] += std::string(80 - cards[1].size(), ' ') + "EXTRA";
    check_error(cards, 2, 81, 85, "*80*", "at most 80 columns");
  }
  SECTION("TAB, with its column") {
    auto cards = base();
    cards[0] = "      *AA* TITLE\tX";
    check_error(cards, 1, 17, 17, "*AA*", "blanks only (a TAB makes the columns ambiguous)");
  }
  SECTION("sequence number not digits") {
    auto cards = base();
    cards[1].replace(0, 6, "  1A10");
    check_error(cards, 2, 1, 6, "*80*", "blank or digits, right-justified");
  }
  SECTION("something in an unused column") {
    auto cards = base();
    cards[4][22] = '7';  // column 23 of *UP*, between time and latitude
    check_error(cards, 5, 23, 23, "*UP*", "blank columns");
  }
  SECTION("empty deck") {
    check_error({}, 0, 0, 0, "", "a deck of 80-column cards beginning with *AA*");
    check_error({"# only a comment", ""}, 0, 0, 0, "",
                "a deck of 80-column cards beginning with *AA*");
  }
  SECTION("missing *AA*") {
    auto cards = base();
    cards.erase(cards.begin());
    check_error(cards, 1, 7, 10, "*80*", "an *AA* title record as the first record");
  }
  SECTION("*AA* not first") {
    auto cards = base();
    std::swap(cards[0], cards[1]);
    check_error(cards, 2, 7, 10, "*AA*", "the *AA* title record as the first record");
  }
  SECTION("two *AA*") {
    check_error(with(base(), 1, title("AGAIN")), 2, 7, 10, "*AA*",
                "exactly one *AA* record (the first is on line 1)");
  }
  SECTION("deck without legs") {
    check_error({title("X"), station1()}, 0, 0, 0, "", "at least one *LG* leg block");
  }
}

TEST_CASE("Deck errors: station fields", "[deck_errors]") {
  auto with_station = [](std::string card) {
    auto cards = base();
    cards[2] = std::move(card);
    return cards;
  };
  SECTION("bad digits") {
    check_error(with_station(station(2, "TWO", "32450000000", 'N', "1143000O0000", 'W', "95.1")), 3,
                57, 68, "*80*", "12 digits DDDMMSSsssss");
  }
  SECTION("minutes >= 60") {
    check_error(with_station(station(2, "TWO", "32600000000", 'N', "114300000000", 'W', "95.1")), 3,
                45, 55, "*80*", "minutes below 60");
  }
  SECTION("seconds >= 60") {
    check_error(with_station(station(2, "TWO", "32456000000", 'N', "114300000000", 'W', "95.1")), 3,
                45, 55, "*80*", "seconds below 60");
  }
  SECTION("latitude above 90 degrees") {
    check_error(with_station(station(2, "TWO", "90000000001", 'N', "114300000000", 'W', "95.1")), 3,
                45, 55, "*80*", "at most 90 degrees");
  }
  SECTION("longitude above 180 degrees") {
    check_error(with_station(station(2, "TWO", "32450000000", 'N', "180000000001", 'W', "95.1")), 3,
                57, 68, "*80*", "at most 180 degrees");
  }
  SECTION("bad hemisphere letter") {
    check_error(with_station(station(2, "TWO", "32450000000", 'X', "114300000000", 'W', "95.1")), 3,
                56, 56, "*80*", "N or S");
    check_error(with_station(station(2, "TWO", "32450000000", 'N', "114300000000", 'N', "95.1")), 3,
                69, 69, "*80*", "E or W");
  }
  SECTION("elevation without a decimal point") {
    check_error(with_station(station(2, "TWO", "32450000000", 'N', "114300000000", 'W', "95")), 3,
                70, 76, "*80*", "an elevation with a decimal point in 70-76 (inertc)");
  }
  SECTION("SSN out of range") {
    check_error(with_station(station(0, "TWO", "32450000000", 'N', "114300000000", 'W', "95.1")), 3,
                11, 14, "*80*", "an integer 1-9999, right-justified");
  }
  SECTION("duplicate SSN") {
    check_error(with_station(station(1, "TWO", "32450000000", 'N', "114300000000", 'W', "95.1")), 3,
                11, 14, "*80*", "an SSN not used before (SSN 1 is on line 2)");
  }
  SECTION("*FX* for an unknown station") {
    check_error(with(base(), 3, held(9)), 4, 11, 14, "*FX*",
                "the SSN of a station with an *80* record");
  }
  SECTION("*FX* with a zero standard error") {
    check_error(with(base(), 3, held(1, "0.000")), 4, 15, 24, "*FX*",
                "a standard error in metres with a decimal point, a number from 1e-05 to 1000");
  }
  SECTION("*80* after the first *LG*") {
    check_error(
        with(base(), 6, station(3, "THREE", "32450000000", 'N', "114300000000", 'W', "95.1")), 7, 7,
        10, "*80*", "*80* before the first *LG* (line 4)");
  }
}

TEST_CASE("Deck errors: legs and readings", "[deck_errors]") {
  SECTION("reading before any *LG*") {
    check_error(with(base(), 3, up(1, "07000000")), 4, 7, 10, "*UP*",
                "a *LG* record before the readings of a leg");
  }
  SECTION("leg with fewer than two readings") {
    auto cards = base();
    cards.pop_back();
    check_error(cards, 4, 11, 14, "*LG*", "a leg of at least two readings");
  }
  SECTION("leg starting with *MK*") {
    auto cards = base();
    cards[4] = mk(2, "08000000");
    cards[5] = mk(1, "08300000");
    check_error(cards, 5, 7, 10, "*MK*", "a leg starting with *UP*");
  }
  SECTION("*UP* in the middle of a leg") {
    // *UP* 1, *UP* 2, *MK* 2: the second *UP* is followed by another reading.
    check_error(with(base(), 5, up(2, "08100000")), 6, 7, 10, "*UP*",
                "*UP* only first or last in a leg");
  }
  SECTION("*UP* at a point without *80*") {
    auto cards = base();
    cards[4] = up(7, "08000000");
    check_error(cards, 5, 11, 14, "*UP*", "an *UP* is at a known point");
  }
  SECTION("time going backwards") {
    auto cards = base();
    cards[5] = mk(2, "07000000");  // an hour earlier: 23 h as the next day, too long
    check_error(cards, 6, 15, 22, "*MK*", "a time later than 08:00:00.00 on line 5");
  }
  SECTION("equal times") {
    auto cards = base();
    cards[5] = mk(2, "08000000");
    check_error(cards, 6, 15, 22, "*MK*", "a time later than 08:00:00.00 on line 5");
  }
  SECTION("bad time digits") {
    auto cards = base();
    cards[5] = mk(2, "08610000");
    check_error(cards, 6, 15, 22, "*MK*", "a time of day HHMMSSss");
  }
  SECTION("duplicate leg number") {
    auto cards = base();
    cards.push_back(leg(1, 2, "19810319", 'S'));
    cards.push_back(up(2, "09000000"));
    cards.push_back(mk(1, "09300000"));
    check_error(cards, 7, 11, 14, "*LG*", "a leg number not used before (leg 1 is on line 4)");
  }
  SECTION("run whose legs change axis") {
    auto cards = base();
    cards.push_back(leg(2, 1, "19810319", 'E'));
    cards.push_back(up(2, "09000000"));
    cards.push_back(mk(1, "09300000"));
    check_error(cards, 7, 27, 27, "*LG*", "N or S like the other legs of run 1");
  }
  SECTION("bad date and direction") {
    auto cards = base();
    cards[3] = leg(1, 1, "19810229", 'N');
    check_error(cards, 4, 19, 26, "*LG*", "a calendar date YYYYMMDD");
    cards[3] = leg(1, 1, "19810319", 'X');
    check_error(cards, 4, 27, 27, "*LG*", "N, S, E or W");
  }
}

TEST_CASE("Deck errors: allocation", "[deck_errors]") {
  const std::array<std::string_view, 9> all_new{"NEW", "NEW", "NEW", "NEW", "NEW",
                                                "NEW", "NEW", "NEW", "NEW"};
  SECTION("*AS* and *AL* both present") {
    check_error(with(with(base(), 3, scheme("DCA")), 4, control(all_new)), 5, 7, 10, "*AL*",
                "*AS* or *AL* records, not both");
  }
  SECTION("bad scheme code") {
    check_error(with(base(), 3, scheme("DGA")), 4, 11, 13, "*AS*",
                "a three-letter group code of letters A-F");
  }
  SECTION("bad nine-letter scheme code") {
    check_error(with(base(), 3, scheme("DCADCAXCA")), 4, 11, 19, "*AS*",
                "a nine-letter code of letters A-F and '-'");
  }
  SECTION("*AL* reuse of a parameter that does not exist") {
    auto cards = with(base(), 3, control(all_new));
    cards.push_back(control({"2", "", "", "", "", "", "", "", ""}));
    cards.push_back(leg(2, 2, "19810319", 'S'));
    cards.push_back(up(2, "09000000"));
    cards.push_back(mk(1, "09300000"));
    check_error(cards, 8, 11, 15, "*AL*", "S1 parameter allocated earlier, 1-1");
  }
  SECTION("category never allocated") {
    check_error(
        with(base(), 3, control({"NEW", "NEW", "", "NEW", "NEW", "NEW", "NEW", "NEW", "OFF"})), 4,
        21, 25, "*AL*", "NEW or OFF in the first *AL* record (S3 never allocated)");
  }
  SECTION("first *AL* after the first leg") {
    auto cards = base();
    cards.push_back(control(all_new));
    cards.push_back(leg(2, 2, "19810319", 'S'));
    cards.push_back(up(2, "09000000"));
    cards.push_back(mk(1, "09300000"));
    check_error(cards, 7, 7, 10, "*AL*", "the first *AL* record before the first *LG*");
  }
  SECTION("bad *AL* field") {
    check_error(
        with(base(), 3, control({"NEW", "NEW", "NEU", "NEW", "NEW", "NEW", "NEW", "NEW", "NEW"})),
        4, 21, 25, "*AL*", "blank, NEW, OFF or a parameter number");
  }
  SECTION("*PW* for a missing parameter, *AS*") {
    // DCA on one day: a single S1 parameter, so there is no parameter 2.
    check_error(with(with(base(), 3, scheme("DCA")), 4, weight(1, "2", "0.0", "1.0E-5")), 5, 12, 16,
                "*PW*", "S1 parameter of scheme DCA, 1-1");
  }
  SECTION("*PW* for a category the scheme leaves out") {
    check_error(with(with(base(), 3, scheme("AAAAAAAA-")), 4, weight(9, "", "0.0", "1.0E-5")), 5,
                11, 11, "*PW*", "a category the scheme AAAAAAAA- allocates (S9 is off)");
  }
  SECTION("*PW* before the *AL* that creates the parameter") {
    auto cards =
        with(base(), 3, control({"NEW", "NEW", "OFF", "NEW", "NEW", "NEW", "NEW", "NEW", "NEW"}));
    cards.push_back(weight(3, "1", "0.0", "1.0E-12"));  // S3 is off: no S3 parameter yet
    cards.push_back(control({"", "", "NEW", "", "", "", "", "", ""}));
    cards.push_back(leg(2, 2, "19810319", 'S'));
    cards.push_back(up(2, "09000000"));
    cards.push_back(mk(1, "09300000"));
    check_error(cards, 8, 11, 11, "*PW*",
                "a category with a parameter allocated by an earlier *AL* (no S3 yet)");
  }
  SECTION("*PW* for a parameter an *AL* after the last leg would start") {
    auto cards = with(base(), 3, control(all_new));
    cards.push_back(control({"NEW", "", "", "", "", "", "", "", ""}));  // acts on no leg
    cards.push_back(weight(1, "2", "0.0", "1.0E-5"));
    check_error(cards, 9, 12, 16, "*PW*", "S1 parameter used by some leg (1-1)");
  }
  SECTION("*PW* with a non-positive standard error") {
    check_error(with(base(), 3, weight(1, "", "0.0", "0.0")), 4, 37, 56, "*PW*",
                "a standard error > 0");
    check_error(with(base(), 3, weight(1, "", "0.0", "-1.0E-5")), 4, 37, 56, "*PW*",
                "a standard error > 0");
  }
  SECTION("*PW* after the first leg with *AS*") {
    check_error(with(base(), 6, weight(1, "", "0.0", "1.0E-5")), 7, 7, 10, "*PW*",
                "*PW* before the first *LG*");
  }
  SECTION("bad study token") {
    check_error(with(base(), 3, study("DCA ALL97")), 4, 15, 19, "*ST*",
                "a three- or nine-letter scheme code, ALL96, ALL216, SEARCH or EXHAUSTIVE");
  }
}

TEST_CASE("Deck errors: options", "[deck_errors]") {
  SECTION("unknown option key") {
    check_error(with(base(), 1, options("SDLAT=0.2 FOO=1")), 2, 21, 25, "*OP*", "an option key");
  }
  SECTION("bad option value") {
    check_error(with(base(), 1, options("ORDER=FAST")), 2, 11, 20, "*OP*",
                "ORDER=AUTO, BANKER, RCM, AMD, NATURAL or METIS");
    const auto d = diagnostics_of(deck_text(with(base(), 1, options("ORDER=FAST"))));
    REQUIRE(d.size() == 1);
    CHECK_THAT(d[0].message(), Catch::Contains("ORDER=AUTO, BANKER, RCM, AMD, NATURAL or METIS"));
    check_error(with(base(), 1, options("ALPHA=1.5")), 2, 11, 19, "*OP*",
                "ALPHA=a number from 1e-09 to 0.5");
    check_error(with(base(), 1, options("SDHGT=-0.1")), 2, 11, 20, "*OP*",
                "SDHGT=a number from 0.001 to 1000");
    check_error(with(base(), 1, options("PRINT=RESIDUALS,,ECHO")), 2, 11, 31, "*OP*",
                "PRINT=NONE or a comma list of RESIDUALS, CORRELATIONS, ACCURACY, ECHO");
    check_error(with(base(), 1, options("MAXITER=2.5")), 2, 11, 21, "*OP*",
                "MAXITER=an integer 1-10000");
    // CONFIDENCE is a probability of 0.5 to 0.9999: 95 (a percentage), 0.4 and 1 are not.
    check_error(with(base(), 1, options("CONFIDENCE=95")), 2, 11, 23, "*OP*",
                "CONFIDENCE=a number from 0.5 to 0.9999");
    check_error(with(base(), 1, options("CONFIDENCE=0.4")), 2, 11, 24, "*OP*",
                "CONFIDENCE=a number from 0.5 to 0.9999");
    check_error(with(base(), 1, options("CONFIDENCE=1")), 2, 11, 22, "*OP*",
                "CONFIDENCE=a number from 0.5 to 0.9999");
    check_error(with(base(), 1, options("ELLIPSES=POSTERIOR")), 2, 11, 28, "*OP*",
                "ELLIPSES=APRIORI or APOSTERIORI");
  }
  SECTION("CONFIDENCE and ELLIPSES in range are read") {
    const Deck deck =
        read_deck(deck_text(with(base(), 1, options("CONFIDENCE=0.99 ELLIPSES=APOSTERIORI"))));
    CHECK(deck.options.confidence == 0.99);
    CHECK(deck.options.ellipses == EllipseVariance::APosteriori);
    const Deck plain = read_deck(deck_text(base()));
    CHECK(plain.options.confidence == kConfidence);
    CHECK(plain.options.ellipses == EllipseVariance::APriori);
    CHECK(plain.options.is_default("CONFIDENCE"));
    CHECK(read_deck(deck_text(with(base(), 1, options("CONFIDENCE=0.5")))).options.confidence ==
          0.5);
    CHECK(read_deck(deck_text(with(base(), 1, options("CONFIDENCE=0.9999")))).options.confidence ==
          0.9999);
  }
  SECTION("token without =") {
    check_error(with(base(), 1, options("SDLAT")), 2, 11, 15, "*OP*", "KEY=VALUE");
  }
  SECTION("a key given twice names both lines") {
    auto cards = with(with(base(), 1, options("SDLAT=0.2")), 2, options("T0=RUN SDLAT=0.3"));
    check_error(cards, 3, 18, 26, "*OP*", "each option at most once (SDLAT is set on line 2)");
    const auto d = diagnostics_of(deck_text(cards));
    CHECK_THAT(d[0].message(), Catch::Contains("line 2"));
  }
}

TEST_CASE("Deck errors: all reported, in line order", "[deck_errors]") {
  auto cards = base();
  cards.pop_back();  // leg 1 (line 5 below): one reading
  cards[2] = station(2, "TWO", "32450000000", 'Q', "114300000000", 'W', "95.1");  // line 4
  cards.insert(cards.begin() + 1, held(8));  // line 2: unknown station
  cards.push_back("      *ZZ*");             // line 7
  const auto d = diagnostics_of(deck_text(cards));
  REQUIRE(d.size() == 4);
  CHECK(d[0].line == 2);
  CHECK(d[0].record == "*FX*");
  CHECK(d[1].line == 4);
  CHECK(d[1].first_column == 56);
  CHECK(d[2].line == 5);
  CHECK(d[2].record == "*LG*");
  CHECK(d[3].line == 7);
}

TEST_CASE("Deck errors: at most 100 are reported", "[deck_errors]") {
  std::vector<std::string> cards{title("MANY")};
  for (int i = 1; i <= 150; ++i)
    cards.push_back(station(i, "BAD", "32450000000", 'N', "114300000000", 'Q', "95.1"));
  const auto d = diagnostics_of(deck_text(cards));
  REQUIRE(d.size() == kMaxDeckDiagnostics);
  // The first 100 by line: the deck-wide "no legs" (line 0), then stations on lines 2-100.
  CHECK(d.front().line == 0);
  CHECK(d[1].line == 2);
  CHECK(d.back().line == 100);
}

TEST_CASE("Deck errors: no single-character change crashes the reader", "[deck_errors]") {
  // Every column of every card of a small deck, changed to a digit, a letter, a blank and a
  // '.', either reads or throws DeckError whose diagnostics all name a line of the deck.
  const std::array<std::string_view, 9> all_new{"NEW", "NEW", "NEW", "NEW", "NEW",
                                                "NEW", "NEW", "NEW", "NEW"};
  auto cards = with(with(base(), 1, options("SDLAT=0.2 PRINT=ECHO")), 4, control(all_new));
  cards.push_back(weight(1, "1", "0.0", "1.0E-5"));
  cards.push_back(leg(2, 1, "19810319", 'S'));
  cards.push_back(up(2, "23590000"));
  cards.push_back(mk(1, "00100000"));
  for (auto& c : cards) c.resize(80, ' ');
  int reads = 0;
  int errors = 0;
  for (std::size_t i = 0; i < cards.size(); ++i) {
    for (std::size_t col = 0; col < 80; ++col) {
      for (char ch : {'7', 'X', ' ', '.'}) {
        auto changed = cards;
        changed[i][col] = ch;
        try {
          (void)read_deck(deck_text(changed));
          ++reads;
        } catch (const DeckError& e) {
          ++errors;
          REQUIRE_FALSE(e.diagnostics().empty());
          for (const auto& d : e.diagnostics()) REQUIRE(d.line <= static_cast<int>(cards.size()));
        }
      }
    }
  }
  CHECK(reads > 0);
  CHECK(errors > 0);
}
