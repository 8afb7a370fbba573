// The one table of the 80-column contract: its fields are well formed, and the reader, the
// writer and the listing's record table all take their columns and codes from it.

#include <catch2/catch.hpp>
#include <set>
#include <sstream>
#include <string>

#include "inertc/deck/card_layout.hpp"
#include "inertc/deck/deck_reader.hpp"
#include "inertc/deck/deck_records.hpp"
#include "inertc/deck/deck_writer.hpp"
#include "inertc/report/listing.hpp"

using namespace inertc;

TEST_CASE(
    "Card layout: every record's fields lie in columns 11-80, in order, apart, in both "
    "numberings",
    "[card_layout]") {
  const bool wide = GENERATE(false, true);
  INFO((wide ? "NUMBERS=WIDE" : "standard numbering"));
  std::set<std::string_view> codes;
  for (const RecordLayout& r : record_layouts(wide)) {
    INFO(r.code);
    CHECK(codes.insert(r.code).second);
    CHECK(r.code.size() == 4);
    CHECK_FALSE(r.holds.empty());
    REQUIRE_FALSE(r.fields.empty());
    int next = 11;
    for (const Field& f : r.fields) {
      INFO(f.name);
      CHECK(f.first >= next);
      CHECK(f.first <= f.last);
      CHECK(f.last <= layout::kWidth);
      CHECK_FALSE(f.name.empty());
      next = f.last + 1;
    }
  }
  CHECK(codes.size() == 13);
  CHECK(layout::kSequence.last + 1 == layout::kCode.first);
  CHECK(layout::kCode.last + 1 == 11);
}

TEST_CASE("Card layout: the columns of the contract", "[card_layout]") {
  // The *AL* fields: S1 in 11-15, ..., S9 in 51-55, then nothing.
  CHECK(layout::control::category(0).first == 11);
  CHECK(layout::control::category(0).last == 15);
  CHECK(layout::control::category(8).first == 51);
  CHECK(layout::control::category(8).last == 55);
  CHECK(layout::control::category(4).name == "S5");
  CHECK(layout::control::kUnused.first == 56);
  // Numeric fields hold as many digits as they have columns.
  CHECK(largest_number(layout::station::kSsn) == 9999);
  CHECK(largest_number(layout::weight::kNumber) == 99999);
  CHECK(largest_number(layout::datum::kSemiMajorAxis) == 9'999'999'999);
  // Readings and stations share the SSN columns, so a wider SSN is one change.
  CHECK(layout::reading::kSsn.first == layout::station::kSsn.first);
  CHECK(layout::held::kSsn.last == layout::station::kSsn.last);
  CHECK(record_layout("*MK*")->fields.data() == record_layout("*UP*")->fields.data());
  CHECK(record_layout("*XX*") == nullptr);
  CHECK(known_record_code("*PW*"));
  CHECK_FALSE(known_record_code("*pw*"));
}

TEST_CASE("Card layout: a reader error names the table's field and columns", "[card_layout]") {
  // An *80* whose latitude holds a letter: the diagnostic is the table's latitude field.
  const std::string card = "    10*AA*LAYOUT\n";
  std::string station = "    20*80*   1ONE";
  station.resize(layout::station::kLatitude.first - 1, ' ');
  station += "3240O739636N114242994778W   104.";
  try {
    (void)read_deck(card + station + "\n");
    FAIL("the deck was read");
  } catch (const DeckError& e) {
    bool found = false;
    for (const DeckDiagnostic& d : e.diagnostics())
      if (d.line == 2) {
        found = true;
        CHECK(d.first_column == layout::station::kLatitude.first);
        CHECK(d.last_column == layout::station::kLatitude.last);
        CHECK(d.field == layout::station::kLatitude.name);
      }
    CHECK(found);
  }
}

TEST_CASE("Card layout: the listing's table of records read follows the table",
          "[card_layout][listing]") {
  Deck deck;
  deck.title = "RECORDS";
  deck.record_counts = {{"*AA*", 1}, {"*80*", 2}};
  std::ostringstream out;
  Listing listing(out, {deck.title, 0});
  write_deck_summary(listing, deck);
  const std::string text = out.str();
  for (const RecordLayout& r : kRecordLayouts) {
    INFO(r.code);
    // NGS's *86* is named only by a deck that has one.
    CHECK((text.find(std::string(r.code) + "  " + std::string(r.holds)) != std::string::npos) ==
          r.always_listed);
  }
  deck.record_counts["*86*"] = 2;
  std::ostringstream with_heights;
  Listing second(with_heights, {deck.title, 0});
  write_deck_summary(second, deck);
  CHECK(with_heights.str().find("*86*  NGS HEIGHTS") != std::string::npos);
}
