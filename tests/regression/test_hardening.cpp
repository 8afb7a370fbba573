// Robustness of every input and output path: the defects a robustness campaign found (bad
// options that crashed or were misreported, lost listings, a directory as the deck, unbounded
// and unescaped raw input in messages, non-ASCII input, --alpha with a deck), and PRINT=NONE,
// --help and the section 8 heading. What the command line and the streams do (a listing that
// cannot be written, a directory as the deck, --alpha, --help) goes through the executable as a
// user meets it; what a deck does goes through run_deck in process, as main() hands it the deck
// (run_in_process.hpp), exceptions out of it reported as main() reports them.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "support/deck_edits.hpp"
#include "support/run_in_process.hpp"

using inertc::test::has;
using inertc::test::lines_of;
using inertc::test::read_file;
using inertc::test::run_in_process;
using inertc::test::run_process;
using inertc::test::with_options;

namespace {

using inertc::test::kExe;

std::string tutorial() {
  return read_file(std::string(INERTC_DATA_DIR) + "/tutorial.dat");
}
std::string tutorial_path() {
  return std::string("'") + INERTC_DATA_DIR + "/tutorial.dat'";
}

/// The deck with line `line` (1-based) replaced.
std::string with_line(const std::string& deck, std::size_t line, const std::string& text) {
  std::vector<std::string> lines = lines_of(deck);
  REQUIRE(line >= 1);
  REQUIRE(line <= lines.size());
  lines[line - 1] = text;
  return inertc::test::joined(lines);
}

/// Line 4 of the tutorial deck: `*80*` station 1001, name in columns 15-44.
constexpr std::size_t kStationLine = 4;
const std::string kStationCard =
    "    30*80*1001LANG 1960 RM 4                32400739636N114242994778W   104.AZ";

}  // namespace

TEST_CASE("ALPHA below the range is a deck error, not an internal error", "[hardening]") {
  // 1e-16 used to pass the reader and make the chi-square quantile at 1 - ALPHA/2 overflow.
  for (const std::string value : {"1e-16", "1e-300", "0", "0.6", "1"}) {
    INFO(value);
    const auto r = run_in_process(with_options(tutorial(), "ALPHA=" + value));
    CHECK(r.exit_code == 2);
    CHECK(r.out.empty());
    CHECK(has(r.err, "deck line 3, columns 11-"));
    CHECK(has(r.err, "(*OP* option): expected ALPHA=a number from 1e-09 to 0.5"));
    CHECK_FALSE(has(r.err, "internal error"));
  }
  // The ends of the range adjust.
  for (const std::string value : {"1e-9", "0.5"}) {
    INFO(value);
    const auto r = run_in_process(with_options(tutorial(), "ALPHA=" + value));
    CHECK(r.exit_code == 0);
    CHECK(has(r.out, "ALPHA = " + std::string(value == "0.5" ? "0.5" : "1e-09")));
  }
}

TEST_CASE("Extreme a-priori values are deck errors with their range", "[hardening]") {
  const std::vector<std::pair<std::string, std::string>> cases{
      {"VARIANCE=1e-300", "expected VARIANCE=a number from 1e-06 to 1e+06"},
      {"SDLAT=1e-200", "expected SDLAT=a number from 0.001 to 1000"},
      {"SDLAT=1e300", "expected SDLAT=a number from 0.001 to 1000"},
      {"SDLAT=1e-6", "expected SDLAT=a number from 0.001 to 1000"},
      {"SDHGT=5000", "expected SDHGT=a number from 0.001 to 1000"},
      {"CONVERGE=1e-12", "expected CONVERGE=a number from 1e-09 to 1000"}};
  for (const auto& [option, message] : cases) {
    INFO(option);
    const auto r = run_in_process(with_options(tutorial(), option));
    CHECK(r.exit_code == 2);
    CHECK(r.out.empty());
    CHECK(has(r.err, message));
    CHECK_FALSE(has(r.err, "not determined"));
  }
  // Line 13 is the *FX* card of 1001; 9,999,999.99 m used to blame an unrelated station.
  const auto lines = lines_of(tutorial());
  REQUIRE(lines[12] == "   120*FX*1001");
  const auto huge = run_in_process(with_line(tutorial(), 13, "   120*FX*10019999999.99"));
  CHECK(huge.exit_code == 2);
  CHECK(has(huge.err,
            "deck line 13, columns 15-24 (*FX* latitude standard error): expected a "
            "standard error in metres with a decimal point, a number from 1e-05 to "
            "1000, found \"9999999.99\""));
  // Each in range, but 1e-5 m beside SDLAT=1000 puts the weights 16 orders apart: the deck
  // says so at the *FX* card, instead of a failed adjustment blaming the geometry.
  const auto span = run_in_process(
      with_options(with_line(tutorial(), 13, "   120*FX*1001   0.00001"), "SDLAT=1000"));
  CHECK(span.exit_code == 2);
  CHECK(has(span.err,
            "deck line 14, columns 15-24 (*FX* latitude standard error): expected a "
            "standard error within a factor 1e+06 of the deck's others"));
  CHECK(has(span.err, "found \"1e-05\""));
}

TEST_CASE("A listing that cannot be written is an error with a message", "[hardening]") {
  // The listing to /dev/full: the write fails at the flush. Exit 64, as for a --json FILE that
  // cannot be written.
  for (const std::string options : {"", "--check "}) {
    INFO(options);
    const auto r =
        run_process("sh -c \"" + kExe + " " + options + tutorial_path() + " > /dev/full\"");
    CHECK(r.exit_code == 64);
    CHECK(has(r.err, "inertc: cannot write the listing to standard output"));
  }
  const auto compare = run_process("sh -c \"" + kExe + " --compare '" + INERTC_TEST_DATA_DIR +
                                   "/appendix1.txt' > /dev/full\"");
  CHECK(compare.exit_code == 64);
  CHECK(has(compare.err, "inertc: cannot write the listing to standard output"));
}

TEST_CASE("A directory as the deck is a usage error", "[hardening]") {
  const auto r = run_process(kExe + " '" + INERTC_DATA_DIR + "'");
  CHECK(r.exit_code == 64);
  CHECK(r.out.empty());
  CHECK(has(r.err, "inertc: cannot read deck file"));
  CHECK(has(r.err, "it is a directory"));
  CHECK_FALSE(has(r.err, "internal error"));
  const auto table = run_process(kExe + " --compare '" + INERTC_DATA_DIR + "'");
  CHECK(table.exit_code == 64);
  CHECK(has(table.err, "cannot read the table of prior results"));
  // run_process gives the command its own standard input: the directory goes inside sh -c.
  const auto stdin_dir = run_process("sh -c \"" + kExe + " < '" + INERTC_DATA_DIR + "'\"");
  CHECK(stdin_dir.exit_code == 64);
}

TEST_CASE("Messages quote a few dozen characters of raw input, escaped", "[hardening]") {
  // A 10 MB line past column 80: the message quotes 40 characters and the length.
  const std::string long_card = kStationCard + "  " + std::string(10'000'000, 'X');
  const auto r = run_in_process(with_line(tutorial(), kStationLine, long_card));
  CHECK(r.exit_code == 2);
  CHECK(r.err.size() < 400);
  // The card is 78 columns, two blanks bring it to 80, and the X's start at column 81.
  CHECK(has(r.err,
            "deck line 4, columns 81-10000080 (*80* past column 80): expected at most 80 "
            "columns, found \"" +
                std::string(40, 'X') + "\"... (10000000 characters in all)"));
  // ESC and NUL in the title: a deck error each at its column, escaped in the message, and
  // never a byte of a listing.
  std::string title = "    10*AA*TUTORIAL \x1b[2J";
  title += '\0';
  title += "NUL";
  const auto control = run_in_process(with_line(tutorial(), 2, title));
  CHECK(control.exit_code == 2);
  CHECK(control.out.empty());
  CHECK(has(control.err,
            "deck line 2, column 20 (*AA* control character): expected printable "
            "ASCII characters"));
  CHECK(has(control.err, "found \"\\x1B (ESC)\""));
  CHECK(control.err.find('\x1b') == std::string::npos);
  CHECK(control.err.find('\0') == std::string::npos);
  CHECK(lines_of(control.err).size() == 1);  // one per line and kind
}

TEST_CASE("inertc --compare - reads the table from standard input once", "[hardening]") {
  // The table was read to tell a shard table from prior results, then read again, and
  // standard input, already at its end, gave an empty study with exit 0.
  const std::string path = std::string(INERTC_TEST_DATA_DIR) + "/appendix1.txt";
  const std::string table = read_file(path);
  std::size_t schemes = 0;
  for (const std::string& line : lines_of(table))
    if (line.find_first_not_of(' ') != std::string::npos &&
        line[line.find_first_not_of(' ')] != '#')
      ++schemes;
  REQUIRE(schemes == 96);  // Appendix 1's adjustments
  const auto piped = run_process("SOURCE_DATE_EPOCH=0 " + kExe + " --compare -", table);
  const auto named = run_process("SOURCE_DATE_EPOCH=0 " + kExe + " --compare '" + path + "'");
  CHECK(piped.exit_code == 0);
  CHECK(has(piped.out, "SCHEMES: " + std::to_string(schemes) + " "));
  // The same listing but the page headings, which name the table.
  const auto without_headings = [](const std::string& listing) {
    std::vector<std::string> kept;
    for (const std::string& line : lines_of(listing))
      if (!has(line, "COMPARISON OF PRIOR RESULTS: ")) kept.push_back(line);
    return kept;
  };
  CHECK(without_headings(piped.out) == without_headings(named.out));
}

TEST_CASE("Terminal escapes in a --compare table, the environment or an option are escaped",
          "[hardening]") {
  // ESC sequences (clear the screen, set the window title), BEL, DEL and a byte that is not
  // UTF-8, in every field of a table of prior results that a message quotes back, in the
  // environment variables inertc reads and in an option's value: the message shows each
  // such byte as \xHH and never writes it.
  const std::string esc = "\x1b[2J\x1b]0;owned\x07\x7f\xff";
  const std::string shown = "\"\\x1B[2J\\x1B]0;owned\\x07\\x7F\\xFF\"";
  const auto no_raw_bytes = [](const std::string& err) {
    for (const char raw : {'\x1b', '\x07', '\x7f', '\xff'})
      CHECK(err.find(raw) == std::string::npos);
  };
  struct Case {
    std::string table, expected;
  };
  const std::vector<Case> cases = {
      {esc + " 12 1.0\n", "line 1, column 1: expected a scheme code of three or nine letters"},
      {"AAA " + esc + " 1.0\n", "line 1, column 5: expected the degrees of freedom"},
      {"AAA 12 " + esc + "\n", "line 1, column 8: expected the variance of unit weight"},
      {"AAA 12 " + esc + " 1.0\n", "line 1, column 8: expected V'PV"},
  };
  for (const Case& c : cases) {
    INFO(c.expected);
    const auto r = run_process(kExe + " --compare -", c.table);
    CHECK(r.exit_code == 2);
    CHECK(has(r.err, c.expected));
    CHECK(has(r.err, "found " + shown));
    no_raw_bytes(r.err);
  }
  // The environment, set for the one command by env(1) from a file that holds the bytes.
  const std::filesystem::path scratch =
      std::filesystem::temp_directory_path() / ("inertc-escapes-" + std::to_string(::getpid()));
  { std::ofstream(scratch, std::ios::binary) << esc; }
  const std::string value = "\"$(cat '" + scratch.string() + "')\"";
  const auto epoch =
      run_process("SOURCE_DATE_EPOCH=" + value + " " + kExe + " --check " + tutorial_path());
  CHECK(epoch.exit_code == 64);
  CHECK(has(epoch.err,
            "SOURCE_DATE_EPOCH must be a non-negative integer number of seconds, "
            "found " +
                shown));
  no_raw_bytes(epoch.err);
  const auto timeout =
      run_process("INERTC_GNUPLOT_TIMEOUT=" + value + " " + kExe + " --plots '" +
                  (std::filesystem::temp_directory_path() / "inertc-escapes-plots").string() +
                  "' " + tutorial_path());
  CHECK(timeout.exit_code == 64);
  CHECK(has(timeout.err, "INERTC_GNUPLOT_TIMEOUT: expected the seconds gnuplot may run"));
  CHECK(has(timeout.err, "found " + shown));
  no_raw_bytes(timeout.err);
  const auto shard = run_process(kExe + " --shard " + value + " " + tutorial_path());
  CHECK(shard.exit_code == 64);
  CHECK(has(shard.err, "--shard: expected K/N"));
  CHECK(has(shard.err, "found " + shown));
  no_raw_bytes(shard.err);
  std::filesystem::remove(scratch);
}

TEST_CASE("Non-ASCII input is named at its line and column", "[hardening]") {
  // A UTF-8 name (two bytes for the e acute): one error at the character's column, and the
  // latitude that follows is read in its own columns, not blamed.
  const std::string utf8 =
      "    30*80*1001LANG 1960 RM 4 \xc3\xa9              32400739636N114242994778W   104.AZ";
  const auto r = run_in_process(with_line(tutorial(), kStationLine, utf8));
  CHECK(r.exit_code == 2);
  CHECK(r.out.empty());
  const auto errors = lines_of(r.err);
  REQUIRE(errors.size() == 1);
  CHECK(errors[0] ==
        "deck line 4, column 30 (*80* non-ASCII character): expected ASCII characters only "
        "(cards are 80 ASCII columns), found \"\\xC3\\xA9\"");
  // A stray invalid byte.
  const auto invalid = run_in_process(with_line(tutorial(), 2, "    10*AA*TITLE \xff"));
  CHECK(has(invalid.err, "deck line 2, column 17 (*AA* non-ASCII character)"));
  CHECK(has(invalid.err, "\\xFF"));
  // A byte-order mark: one error, named as such, and the deck is otherwise read as it is.
  const auto bom = run_in_process("\xef\xbb\xbf" + tutorial());
  CHECK(bom.exit_code == 2);
  const auto bom_errors = lines_of(bom.err);
  REQUIRE(bom_errors.size() == 1);
  CHECK(bom_errors[0] ==
        "deck line 1, column 1 (UTF-8 byte-order mark): expected ASCII cards (save the deck "
        "without a byte-order mark), found \"\\xEF\\xBB\\xBF\"");
}

TEST_CASE("inertc --alpha with a deck is a usage error", "[hardening]") {
  const auto r = run_process(kExe + " --alpha 0.01 " + tutorial_path());
  CHECK(r.exit_code == 64);
  CHECK(r.out.empty());
  CHECK(has(r.err, "--alpha applies to --compare only; a deck sets its level with ALPHA="));
  const auto piped = run_process(kExe + " --alpha 0.01", tutorial());
  CHECK(piped.exit_code == 64);
  const auto both = run_process(kExe + " --compare x.txt " + tutorial_path());
  CHECK(both.exit_code == 64);
  // With --compare it sets the level of the F-tests (and its range is ALPHA='s).
  const auto compare =
      run_process(kExe + " --alpha 0.01 --compare '" + INERTC_TEST_DATA_DIR + "/appendix1.txt'");
  CHECK(compare.exit_code == 0);
  CHECK(run_process(kExe + " --alpha 0.6 --compare '" + INERTC_TEST_DATA_DIR + "/appendix1.txt'")
            .exit_code == 64);
}

TEST_CASE("PRINT=NONE switches the optional sections off", "[hardening]") {
  const auto r = run_in_process(with_options(tutorial(), "PRINT=NONE"));
  CHECK(r.exit_code == 0);
  CHECK(has(r.out, "PRINT      NONE"));
  CHECK_FALSE(has(r.out, " 8. RESIDUALS\n"));
  CHECK_FALSE(has(r.out, " 9. LENGTH RELATIVE ACCURACIES\n"));
  CHECK(has(r.out, "not asked for (PRINT=NONE)"));
  CHECK(has(r.out, " 6. ADJUSTED POSITIONS"));
  const auto mixed = run_in_process(with_options(tutorial(), "PRINT=NONE,ECHO"));
  CHECK(mixed.exit_code == 2);
  CHECK(has(mixed.err, "expected PRINT=NONE or a comma list of RESIDUALS"));
}

TEST_CASE("inertc --help names the exit statuses and the documentation", "[hardening]") {
  const auto r = run_process(kExe + " --help");
  CHECK(r.exit_code == 0);
  for (const char* text :
       {"Exit status: 0 success; 1 the adjustment failed", "2 the deck has errors",
        "64 usage error", "README.md", "data/DECK-FORMAT.md"})
    CHECK(has(r.out, text));
  CHECK_FALSE(has(r.out, "Excludes"));
  CHECK_FALSE(has(r.out, "TEXT"));
}

TEST_CASE("Section 8's heading is not cut in the middle of a word", "[hardening]") {
  const auto r = run_in_process(tutorial());
  REQUIRE(r.exit_code == 0);
  CHECK(has(r.out,
            "\n INERTIAL DIFFERENCES IN METRES: LATITUDE TIMES M, LONGITUDE TIMES N "
            "COS(LAT).\n"));
  for (std::string line : lines_of(r.out)) {
    if (!line.empty() && line.front() == '\f') line.erase(0, 1);  // the form feed of a new page
    CHECK(line.size() <= 132);
  }
}

TEST_CASE("A line whose adjusted ends coincide is named in section 9, not an internal error",
          "[hardening][fuzz]") {
  // Found by the fuzz target (tests/fuzz): a mutated tutorial deck whose adjustment puts two
  // directly connected stations on the same point. The length relative accuracy of that line
  // has no length and no direction; before, its exception ended the run as "internal error"
  // with the listing lost.
  const auto r = run_in_process(read_file(std::string(INERTC_SOURCE_DIR) +
                                          "/tests/data/fuzz-findings/coincident-line-ends.dat"));
  CHECK_FALSE(has(r.err, "internal error"));
  // The mutated deck does not converge (exit 1, said on standard error); its listing is
  // printed whole, and names each such line.
  CHECK(r.exit_code == 1);
  CHECK(has(r.err, "did not converge"));
  CHECK(has(r.out, "NOT EVALUATED: geodesic: the two points coincide"));
  CHECK(has(r.out, "END OF INERTC"));
}

TEST_CASE("The external reliability passes over a line whose adjusted ends coincide",
          "[hardening][fuzz]") {
  // Found by fuzzing (tests/fuzz; a mutated tutorial deck, station 1001 moved to
  // latitude 82 degrees): the same zero-length line as above, met first by the external
  // reliability of section 14, whose largest length shift divides by the line's length. Before,
  // its exception ended the run as "internal error" with no listing at all.
  const auto r =
      run_in_process(read_file(std::string(INERTC_SOURCE_DIR) +
                               "/tests/data/fuzz-findings/coincident-line-ends-reliability.dat"));
  CHECK_FALSE(has(r.err, "internal error"));
  CHECK(has(r.out, "14. RELIABILITY OF THE READINGS"));
  CHECK(has(r.out, "NOT EVALUATED: geodesic: the two points coincide"));
  CHECK(has(r.out, "END OF INERTC"));
  CHECK((r.exit_code == 0 || r.exit_code == 1));
  if (r.exit_code == 1) CHECK_FALSE(r.err.empty());
}

TEST_CASE("Every input the fuzzer once failed on runs to a whole listing or a reasoned failure",
          "[hardening][fuzz]") {
  // tests/data/fuzz-findings keeps each input of a fuzz finding (the smoke test also seeds the
  // fuzzer with them). None may end as an internal error; one that is adjusted (exit 0) or fails
  // in the adjustment (exit 1) prints its whole listing, and a failure says why.
  int decks = 0;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(INERTC_SOURCE_DIR) +
                                                               "/tests/data/fuzz-findings")) {
    if (entry.path().extension() != ".dat") continue;
    INFO(entry.path().filename().string());
    ++decks;
    const auto r = run_in_process(read_file(entry.path()));
    CHECK_FALSE(has(r.err, "internal error"));
    CHECK((r.exit_code == 0 || r.exit_code == 1 || r.exit_code == 2));
    if (r.exit_code != 2) CHECK(has(r.out, "END OF INERTC"));
    if (r.exit_code != 0) CHECK_FALSE(r.err.empty());
  }
  CHECK(decks >= 3);
}
