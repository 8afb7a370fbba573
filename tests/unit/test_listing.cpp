#include <fmt/format.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "inertc/deck/allocation.hpp"
#include "inertc/deck/deck.hpp"
#include "inertc/deck/version.hpp"
#include "inertc/report/format.hpp"
#include "inertc/report/listing.hpp"
#include "inertc/report/run_time.hpp"

using namespace inertc;

namespace {

double radians(int degrees, int minutes, double seconds) {
  return (degrees + minutes / 60.0 + seconds / 3600.0) * std::numbers::pi / 180.0;
}

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::string part;
  for (const char c : text) {
    if (c == separator) {
      parts.push_back(part);
      part.clear();
    } else {
      part += c;
    }
  }
  if (!part.empty()) parts.push_back(part);
  return parts;
}

/// The line of `text` that starts with `prefix` after leading blanks, or "" when none does.
std::string line_starting(const std::string& text, const std::string& prefix) {
  for (const std::string& line : split(text, '\n')) {
    const auto first = line.find_first_not_of(' ');
    if (first != std::string::npos && line.compare(first, prefix.size(), prefix) == 0) return line;
  }
  return {};
}

/// Blank-separated words of a line.
std::vector<std::string> words(const std::string& line) {
  std::vector<std::string> out;
  std::istringstream in(line);
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

Reading reading(ReadingKind kind, int ssn) {
  Reading r;
  r.kind = kind;
  r.ssn = ssn;
  return r;
}

Leg leg(int number, int run, CivilDate date, Direction direction, std::vector<int> ssns) {
  Leg l;
  l.number = number;
  l.run = run;
  l.date = date;
  l.direction = direction;
  for (std::size_t i = 0; i < ssns.size(); ++i)
    l.readings.push_back(reading(i == 0 ? ReadingKind::Update : ReadingKind::Mark, ssns[i]));
  return l;
}

/// Four legs in two runs on two run days (leg 4 is dated the next day, but the day of a leg
/// is its run's first date), three known stations and one new point, two held.
Deck small_deck(const std::string& scheme) {
  Deck deck;
  deck.title = "SMALL TEST DECK";
  Network& n = deck.network;
  for (int ssn : {1001, 1002, 1003}) {
    Station s;
    s.ssn = ssn;
    s.name = fmt::format("STATION {}", ssn);
    n.stations.push_back(s);
  }
  Station fresh;
  fresh.ssn = 2001;
  fresh.known = false;
  n.stations.push_back(fresh);
  n.held.push_back({1001, {}, {}, {}, 0});
  n.held.push_back({1003, {}, {}, {}, 0});
  n.legs.push_back(leg(1, 1, {1981, 3, 19}, Direction::North, {1001, 2001, 1002}));
  n.legs.push_back(leg(2, 1, {1981, 3, 19}, Direction::South, {1002, 2001, 1001}));
  n.legs.push_back(leg(3, 2, {1981, 3, 20}, Direction::East, {1001, 1003}));
  n.legs.push_back(leg(4, 2, {1981, 3, 21}, Direction::West, {1003, 1001}));
  n.runs.push_back({1, {0, 1}, {1981, 3, 19}, true});
  n.runs.push_back({2, {2, 3}, {1981, 3, 20}, false});
  deck.allocation_source = AllocationSource::Scheme;
  deck.scheme = *SchemeCode::parse(scheme);
  deck.scheme_text = scheme;
  deck.allocation = allocate(deck.scheme, n);
  deck.record_counts = {{"*AA*", 1}, {"*80*", 3}, {"*FX*", 2}, {"*AS*", 1},
                        {"*LG*", 4}, {"*UP*", 4}, {"*MK*", 6}};
  return deck;
}

std::string check_listing(const Deck& deck, int lines_per_page = Listing::kLinesPerPage) {
  std::ostringstream out;
  Listing listing(out, {deck.title, 0}, lines_per_page);
  write_check_sections(listing, deck);
  write_end(listing, 0, std::nullopt);
  return out.str();
}

}  // namespace

TEST_CASE("Table cells never run together", "[listing][format]") {
  CHECK(column("1001", 6) == "  1001");
  CHECK(column("", 3) == "   ");
  // A wide number (NUMBERS=WIDE) that fills or overflows its cell keeps a blank before it.
  CHECK(column("100001", 6) == " 100001");
  CHECK(column("1001010", 6) == " 1001010");
  CHECK(column("1001010", 6) + column("1001011", 6) == " 1001010 1001011");
}

TEST_CASE("Fixed-width numbers never print asterisks", "[listing][format]") {
  CHECK(fixed(1234.5678, 10, 3) == "  1234.568");
  CHECK(fixed(-2.5, 6, 1) == "  -2.5");
  // 123456789.00 needs 12 columns; in 8 the E form keeps 3 significant digits.
  CHECK(fixed(123456789.0, 8, 2) == "1.23E+08");
  CHECK(fixed(-123456789.0, 8, 2) == "-1.2E+08");
  CHECK(fixed(123456789.0, 12, 2) == "123456789.00");
  // Not even one digit fits in 5 columns: wider than asked rather than asterisks.
  CHECK(fixed(1e300, 5, 2) == "1E+300");
  CHECK(fixed(-0.00001, 8, 3) == "   0.000");
  CHECK(fixed(std::nan(""), 6, 2) == "   NAN");
  CHECK(scientific(1.25e-12, 12, 4) == "  1.2500E-12");
  CHECK(scientific(-1.25e-12, 8, 4) == "-1.2E-12");
  CHECK(metres(0.1234, 8, 3) == "   0.123 m");
  for (const double v : {1e15, -1e15, 9.99e99, 123.456, -0.5})
    CHECK(fixed(v, 7, 3).find('*') == std::string::npos);
}

TEST_CASE("Angles in degrees, minutes and seconds carry their rounding", "[listing][format]") {
  CHECK(latitude_dms(radians(32, 40, 7.39636)) == "32 40 07.39636 N");
  CHECK(latitude_dms(-radians(32, 40, 7.39636)) == "32 40 07.39636 S");
  CHECK(longitude_dms(-radians(112, 5, 30.12345)) == "112 05 30.12345 W");
  // 59.999996" rounds to 60.00000": one more minute, and here one more degree.
  CHECK(latitude_dms(radians(10, 59, 59.999996)) == "11 00 00.00000 N");
  CHECK(longitude_dms(radians(10, 15, 59.999996)) == " 10 16 00.00000 E");
  CHECK(latitude_dms(radians(10, 59, 59.999994)) == "10 59 59.99999 N");
  CHECK(latitude_dms(-radians(0, 59, 59.999996)) == " 1 00 00.00000 S");
  // A value that rounds to zero has no hemisphere of its own.
  CHECK(latitude_dms(-1e-13) == " 0 00 00.00000 N");
  const Dms d = to_dms(radians(45, 30, 15.5));
  CHECK(d.degrees == 45);
  CHECK(d.minutes == 30);
  CHECK(d.seconds == 15);
  CHECK(d.seconds_fraction == 50000);
  CHECK_FALSE(d.negative);
}

TEST_CASE("UTC date and time from seconds since the epoch", "[listing][format]") {
  CHECK(utc_date_time(0) == "1970-01-01 00:00:00 UTC");
  // 2000-02-29 is day 11016 (Python datetime), 11016 * 86400 = 951782400.
  CHECK(utc_date_time(951782400 + 3661) == "2000-02-29 01:01:01 UTC");
  CHECK(utc_date_time(-1) == "1969-12-31 23:59:59 UTC");
}

TEST_CASE("SOURCE_DATE_EPOCH fixes the run time", "[listing][run_time]") {
  const RunTime unset = run_time(nullptr, 1234);
  CHECK(unset.utc_seconds == 1234);
  CHECK_FALSE(unset.reproducible);
  const RunTime set = run_time("0", 1234);
  CHECK(set.utc_seconds == 0);
  CHECK(set.reproducible);
  CHECK(run_time("1700000000", 5).utc_seconds == 1700000000);
  CHECK_THROWS_AS(run_time("", 5), std::invalid_argument);
  CHECK_THROWS_AS(run_time("-5", 5), std::invalid_argument);
  CHECK_THROWS_AS(run_time("12x", 5), std::invalid_argument);
}

TEST_CASE("The page heading names program, version, title, time and page", "[listing]") {
  std::ostringstream out;
  Listing listing(out, {"TEST", 0});
  listing.line("FIRST LINE");
  const std::vector<std::string> lines = split(out.str(), '\n');
  REQUIRE(lines.size() == 4);  // heading, rule, blank, first line
  CHECK(lines[2].empty());
  const std::string& heading = lines[0];
  CHECK(heading.rfind("INERTC " INERTC_VERSION, 0) == 0);
  // The title is centred in columns 21-96 (76 columns): (76 - 4) / 2 = 36 blanks before it.
  CHECK(heading.find("TEST") == 20 + 36);
  CHECK(heading.find("1970-01-01 00:00:00 UTC   PAGE    1") != std::string::npos);
  CHECK(heading.size() == 132);
  CHECK(lines[1] == std::string(132, '-'));
  CHECK(out.str() == heading + "\n" + lines[1] + "\n\nFIRST LINE\n");
}

TEST_CASE("Pages hold a fixed number of lines and are separated by form feeds", "[listing]") {
  std::ostringstream out;
  constexpr int kLines = 13;  // 3 heading lines + 10 body lines
  Listing listing(out, {"T", 0}, kLines);
  for (int i = 1; i <= 30; ++i) listing.line(fmt::format("L{}", i));
  const std::vector<std::string> pages = split(out.str(), '\f');
  REQUIRE(pages.size() == 3);  // exactly 30 body lines: no fourth, empty page
  for (std::size_t p = 0; p < pages.size(); ++p) {
    const std::vector<std::string> lines = split(pages[p], '\n');
    CHECK(lines.size() == kLines);
    CHECK(lines[0].find(fmt::format("PAGE {:>4}", p + 1)) != std::string::npos);
    CHECK(lines[3] == fmt::format("L{}", 10 * p + 1));
  }
  CHECK(listing.page() == 3);
  CHECK_THROWS_AS(Listing(out, {"T", 0}, 12), std::invalid_argument);
}

TEST_CASE("A table's heading repeats on every page it continues on", "[listing]") {
  std::ostringstream out;
  Listing listing(out, {"T", 0}, 13);
  listing.begin_table({"COLUMNS"});
  for (int i = 1; i <= 12; ++i) listing.line(fmt::format("ROW {}", i));
  listing.end_table();
  listing.line("AFTER");
  const std::vector<std::string> pages = split(out.str(), '\f');
  REQUIRE(pages.size() == 2);
  // Page 1: COLUMNS + rows 1-9; page 2: COLUMNS + rows 10-12, then AFTER.
  const std::vector<std::string> second = split(pages[1], '\n');
  CHECK(second[3] == "COLUMNS");
  CHECK(second[4] == "ROW 10");
  CHECK(second.back() == "AFTER");
  CHECK(split(pages[0], '\n').back() == "ROW 9");
}

TEST_CASE("Sections come in order and may not be both printed and skipped", "[listing]") {
  std::ostringstream out;
  Listing listing(out, {"T", 0});
  listing.section(Section::ParameterAllocation);
  CHECK_THROWS_AS(listing.section(Section::DeckSummary), std::logic_error);
  CHECK_THROWS_AS(listing.skip(Section::ParameterAllocation, "x"), std::logic_error);
  listing.skip(Section::Residuals, "not asked for");
  CHECK_THROWS_AS(listing.section(Section::Residuals), std::logic_error);
  listing.section(Section::SystemParameters);
  CHECK_THROWS_AS(listing.skip(Section::ParameterAllocation, "x"), std::logic_error);
  CHECK(out.str().find(" 2. PARAMETER ALLOCATION\n") != std::string::npos);
}

TEST_CASE("Deck summary counts the small deck's records and network", "[listing]") {
  const std::string text = check_listing(small_deck("DCA"));
  // Counted by hand from small_deck().
  CHECK(words(line_starting(text, "*80*")) == std::vector<std::string>{"*80*", "STATIONS", "3"});
  CHECK(words(line_starting(text, "*13*")).back() == "0");
  CHECK(words(line_starting(text, "ALL RECORDS")).back() == "21");
  CHECK(words(line_starting(text, "STATIONS")).back() == "4");
  CHECK(words(line_starting(text, "KNOWN")).back() == "3");
  CHECK(words(line_starting(text, "NEW (MARK")).back() == "1");
  CHECK(words(line_starting(text, "HELD STATIONS")).back() == "2");
  CHECK(words(line_starting(text, "LEGS")).back() == "4");
  CHECK(words(line_starting(text, "RUNS")).back() == "2");
  CHECK(words(line_starting(text, "DAYS"))[1] == "2");  // leg 4's own date does not count
  CHECK(words(line_starting(text, "DIRECTION-DAYS")).back() == "4");
  CHECK(words(line_starting(text, "DIRECTIONS OF TRAVEL")).back() == "4");
  CHECK(words(line_starting(text, "READINGS")).back() == "10");
  CHECK(words(line_starting(text, "INERTIAL COORDINATE DIFFERENCES"))[3] == "18");
}

TEST_CASE("Deck summary prints every option and marks the defaults", "[listing]") {
  Deck deck = small_deck("DCA");
  deck.options.sd_latitude = 0.05;
  deck.options.explicit_keys.insert("SDLAT");
  const std::string text = check_listing(deck);
  const std::string sdlat = line_starting(text, "SDLAT");
  CHECK(sdlat.find("0.05 m") != std::string::npos);
  CHECK(sdlat.find("(DEFAULT)") == std::string::npos);
  for (const std::string& key : option_keys()) {
    INFO(key);
    if (key == "NUMBERS") continue;    // printed only when WIDE (test_wide_numbering.cpp)
    if (key == "ESTIMATOR") continue;  // printed only when robust (test_robust_estimation.cpp)
    const std::string line = line_starting(text, key + " ");
    REQUIRE_FALSE(line.empty());
    CHECK(line.size() <= 132);
    if (key != "SDLAT") CHECK(line.find("(DEFAULT)") != std::string::npos);
  }
  const std::string ellipsoid = line_starting(text, "ELLIPSOID");
  CHECK(ellipsoid.find("GRS 80  A = 6378137 m  1/F = 298.257222101") != std::string::npos);
  CHECK(ellipsoid.find("(DEFAULT)") != std::string::npos);
  CHECK(line_starting(text, "CONVERGE").find("0.0001 m") != std::string::npos);
  CHECK(line_starting(text, "PRINT").find("RESIDUALS,ACCURACY") != std::string::npos);
}

TEST_CASE("Allocation section: scheme DCA on the small deck", "[listing]") {
  const std::string text = check_listing(small_deck("DCA"));
  CHECK(line_starting(text, "SCHEME").find("DCA") != std::string::npos);
  // D per day: 2 run days; C per direction per day: 4; A per leg: 4.
  const auto count_of = [&](int c) {
    return words(line_starting(text, fmt::format("S{} ", c))).back();
  };
  for (int c : {1, 4}) CHECK(count_of(c) == "2");
  for (int c : {2, 5, 7, 8}) CHECK(count_of(c) == "4");
  for (int c : {3, 6, 9}) CHECK(count_of(c) == "4");
  CHECK(words(line_starting(text, "ALL CATEGORIES")).back() == "32");  // 2*2 + 4*4 + 3*4
  // Leg rows: leg, run, day, direction, S1..S9. Numbered in order of first use.
  CHECK(words(line_starting(text, "1     1  1981-03-19")) ==
        std::vector<std::string>{"1", "1", "1981-03-19", "N", "1", "1", "1", "1", "1", "1", "1",
                                 "1", "1"});
  CHECK(words(line_starting(text, "2     1  1981-03-19")) ==
        std::vector<std::string>{"2", "1", "1981-03-19", "S", "1", "2", "2", "1", "2", "2", "2",
                                 "2", "2"});
  CHECK(words(line_starting(text, "4     2  1981-03-20")) ==
        std::vector<std::string>{"4", "2", "1981-03-20", "W", "2", "4", "4", "2", "4", "4", "4",
                                 "4", "4"});
}

TEST_CASE("Allocation section: categories left out print '-'", "[listing]") {
  const std::string text = check_listing(small_deck("FFFFFF---"));
  CHECK(words(line_starting(text, "S7 ")).back() == "0");
  CHECK(line_starting(text, "S7 ").find("LEFT OUT OF THE MODEL") != std::string::npos);
  CHECK(words(line_starting(text, "ALL CATEGORIES")).back() == "6");
  CHECK(words(line_starting(text, "3     2  1981-03-20")) ==
        std::vector<std::string>{"3", "2", "1981-03-20", "E", "1", "1", "1", "1", "1", "1", "-",
                                 "-", "-"});
}

TEST_CASE("Allocation section names the default and *AL* sources", "[listing]") {
  Deck deck = small_deck("AAA");
  deck.allocation_source = AllocationSource::Default;
  CHECK(check_listing(deck).find("SCHEME  AAA (default: no *AS* or *AL* record)") !=
        std::string::npos);
  AllocationControl first;
  for (ControlField& f : first.fields) f.kind = ControlField::Kind::New;
  deck.controls = {first};
  deck.allocation_source = AllocationSource::Controls;
  deck.allocation = allocate(deck.controls, deck.network.legs.size());
  const std::string text = check_listing(deck);
  CHECK(text.find("SCHEME  CONTROL RECORDS (*AL*), 1 RECORDS") != std::string::npos);
  CHECK(line_starting(text, "S1 ").find("BY *AL* RECORDS") != std::string::npos);
  CHECK(words(line_starting(text, "ALL CATEGORIES")).back() == "9");
}

TEST_CASE("A long allocation table continues over pages with its heading", "[listing]") {
  Deck deck = small_deck("AAA");
  Network& n = deck.network;
  n.legs.clear();
  n.runs.clear();
  for (int i = 0; i < 150; ++i) {
    n.legs.push_back(leg(i + 1, i / 2 + 1, {1981, 3, 19},
                         i % 2 ? Direction::South : Direction::North, {1001, 1002}));
    if (i % 2 == 0) n.runs.push_back({i / 2 + 1, {}, {1981, 3, 19}, true});
    n.runs.back().legs.push_back(static_cast<std::size_t>(i));
  }
  deck.allocation = allocate(deck.scheme, n);
  const std::string text = check_listing(deck);
  int rows = 0;
  std::size_t heading_pages = 0;
  for (const std::string& page : split(text, '\f')) {
    const std::vector<std::string> lines = split(page, '\n');
    CHECK(lines.size() <= static_cast<std::size_t>(Listing::kLinesPerPage));
    for (const std::string& line : lines) {
      const std::vector<std::string> w = words(line);
      if (w.size() == 13 && w[2] == "1981-03-19") ++rows;
      if (w.size() == 13 && w[0] == "LEG") ++heading_pages;
    }
  }
  CHECK(rows == 150);
  CHECK(heading_pages >= 3);  // 150 rows do not fit on fewer than 3 pages of 57 lines
  CHECK(text.find("S9 ") != std::string::npos);
  CHECK(words(line_starting(text, "ALL CATEGORIES")).back() == "1350");  // 150 legs * 9
}

TEST_CASE("The end lists the skipped sections and the processor time", "[listing]") {
  const std::string reproducible = check_listing(small_deck("DCA"));
  for (int s = 3; s <= 11; ++s) {
    INFO(s);
    CHECK(line_starting(reproducible, fmt::format("{}. ", s)).find("--check") != std::string::npos);
  }
  CHECK(reproducible.find("(processor time not shown: SOURCE_DATE_EPOCH is set)") !=
        std::string::npos);
  CHECK(words(line_starting(reproducible, "ADJUSTMENTS RUN")).back() == "0");
  CHECK(reproducible.size() > 14);
  CHECK(reproducible.substr(reproducible.size() - 15) == " END OF INERTC\n");

  std::ostringstream out;
  Listing listing(out, {"T", 0});
  write_end(listing, 1, 0.25);
  CHECK(line_starting(out.str(), "PROCESSOR TIME").find("0.25 s") != std::string::npos);
}

TEST_CASE("PRINT=ECHO lists the deck's cards by line number", "[listing]") {
  Deck deck = small_deck("DCA");
  deck.options.print.insert(PrintSection::Echo);
  std::ostringstream out;
  Listing listing(out, {deck.title, 0});
  write_deck_summary(listing, deck, "      *AA*SMALL\n      *80*1001\n");
  CHECK(line_starting(out.str(), "2  ") == "        2        *80*1001");
}

TEST_CASE("Overlong lines and embedded newlines still count one line each", "[listing]") {
  std::ostringstream out;
  Listing listing(out, {"T", 0}, 13);
  listing.line(std::string(140, 'X'));  // 132 + 8 columns: two printed lines
  listing.line("A\nB");
  for (int i = 0; i < 6; ++i) listing.line("F");  // 10 body lines: page 1 is full
  listing.line("NEXT");
  const std::vector<std::string> pages = split(out.str(), '\f');
  REQUIRE(pages.size() == 2);
  const std::vector<std::string> first = split(pages[0], '\n');
  CHECK(first[3] == std::string(132, 'X'));
  CHECK(first[4] == "  " + std::string(8, 'X'));  // no blank to break at: cut, indented
  CHECK(first[5] == "A");
  CHECK(first[6] == "B");
  CHECK(first.size() == 13);
  CHECK(split(pages[1], '\n')[3] == "NEXT");
}

TEST_CASE("An overlong line breaks between words, never inside one", "[listing]") {
  std::ostringstream out;
  Listing listing(out, {"T", 0}, 60);
  // 30 words of 4 letters and a blank, after one blank of margin: 151 columns. The last blank
  // within 132 columns follows word 26 (1 + 26 * 5 = 131), so 26 words stay on the first line
  // and 4 go on the next, indented 1 + 2 columns.
  std::string sentence = " ";
  for (int k = 0; k < 30; ++k) sentence += fmt::format("W{:03d} ", k);
  sentence.pop_back();
  listing.line(sentence);
  // A run of 140 letters without a blank is still cut at the width.
  listing.line(std::string(140, 'Y'));
  const std::vector<std::string> lines = split(split(out.str(), '\f')[0], '\n');
  std::string first = " ";
  for (int k = 0; k < 26; ++k) first += fmt::format("W{:03d} ", k);
  first.pop_back();
  CHECK(lines[3] == first);
  CHECK(lines[4] == "   W026 W027 W028 W029");
  CHECK(lines[5] == std::string(132, 'Y'));
  CHECK(lines[6] == "  " + std::string(8, 'Y'));
}
