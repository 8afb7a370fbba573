// The inertc command line as a user meets it: --check on good and bad decks, usage errors,
// --version, and byte-for-byte reproducible listings under SOURCE_DATE_EPOCH.
#include <catch2/catch.hpp>
#include <filesystem>
#include <string>
#include <vector>

#include "inertc/deck/version.hpp"
#include "support/run_process.hpp"

using inertc::test::has;
using inertc::test::read_file;
using inertc::test::run_process;

namespace {

using inertc::test::kExe;

/// The example deck of data/DECK-FORMAT.md, between its example-deck markers, so that the
/// user's documentation is checked against the program.
std::string example_deck() {
  const std::string doc = read_file(std::string(INERTC_DATA_DIR) + "/DECK-FORMAT.md");
  const auto marker = doc.find("<!-- example-deck");
  const auto open = doc.find("```\n", marker);
  const auto close = doc.find("```\n", open + 4);
  REQUIRE(marker != std::string::npos);
  REQUIRE(close != std::string::npos);
  return doc.substr(open + 4, close - open - 4);
}

std::vector<std::string> cli_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::string line;
  for (const char c : text) {
    if (c == '\n') {
      lines.push_back(line);
      line.clear();
    } else {
      line += c;
    }
  }
  return lines;
}

/// Replaces the `length` characters at 0-based `column` of line `line` (1-based).
std::string with_field(const std::string& deck, int line, std::size_t column,
                       const std::string& text) {
  std::vector<std::string> lines = cli_lines(deck);
  lines.at(static_cast<std::size_t>(line - 1)).replace(column, text.size(), text);
  std::string out;
  for (const std::string& l : lines) out += l + "\n";
  return out;
}

}  // namespace

TEST_CASE("inertc --check prints the summary of a valid deck and exits 0", "[cli]") {
  const auto r = run_process("SOURCE_DATE_EPOCH=0 " + kExe + " --check", example_deck());
  CHECK(r.exit_code == 0);
  CHECK(r.err.empty());
  for (const char* text :
       {" 1. DECK SUMMARY", " 2. PARAMETER ALLOCATION", "16. END", "END OF INERTC", "SCHEME  BBB",
        "1970-01-01 00:00:00 UTC   PAGE    1", "TUTORIAL: A SMALL L OF TWO LINES (SIMULATED)",
        "CLARKE 1866  A = 6378206.4 m  1/F = 294.9786982"})
    CHECK(r.out.find(text) != std::string::npos);
  // Counted by hand from the example deck: 9 *80* stations; 8 legs of 5 readings, 4 runs;
  // coordinate differences 8 legs x 4 x 3 = 96; scheme BBB: 9 parameters x 4 runs = 36.
  for (const char* text : {"STATIONS                                           9",
                           "LEGS (SINGLE-RUN TRAVERSES)                        8",
                           "RUNS (DOUBLE-RUN TRAVERSES)                        4",
                           "READINGS (*UP* AND *MK*)                          40",
                           "INERTIAL COORDINATE DIFFERENCES                   96",
                           "ALL CATEGORIES                                                         "
                           "                                     36"})
    CHECK(r.out.find(text) != std::string::npos);
  // 132 columns, and 60 lines a page, form feed (which starts a page) aside.
  std::size_t line_on_page = 0;
  for (std::string line : cli_lines(r.out)) {
    if (!line.empty() && line.front() == '\f') {
      line.erase(0, 1);
      line_on_page = 0;
    }
    CHECK(line.size() <= 132);
    CHECK(++line_on_page <= 60);
  }
  CHECK(r.out.find('\f') != std::string::npos);  // this deck's listing takes two pages
}

TEST_CASE("The deck guide's example is the shipped tutorial deck, and it adjusts", "[cli]") {
  CHECK(example_deck() == read_file(std::string(INERTC_DATA_DIR) + "/tutorial.dat"));
  const auto r = run_process("SOURCE_DATE_EPOCH=0 " + kExe, example_deck());
  CHECK(r.exit_code == 0);
  CHECK(r.err.empty());
  // Counted by hand (data/DECK-FORMAT.md): 96 differences + 3 x 5 held coordinates = 111
  // observations; 9 stations x 3 + 36 parameters = 63 unknowns; DF 48.
  for (const char* text : {"ALL OBSERVATIONS (N)                                   111",
                           "ALL UNKNOWNS (U)                                        63",
                           "DEGREES OF FREEDOM (DF = N - U)                         48"})
    CHECK(r.out.find(text) != std::string::npos);
}

TEST_CASE("A deck with errors: every error on stderr, nothing on stdout, exit 2", "[cli]") {
  // Two faults: OVERPASS's latitude holds a letter O (line 6, columns 45-55), and leg 1's date
  // is the 40th of March (line 19, columns 19-26).
  std::string deck = with_field(example_deck(), 6, 44, "325O0000000");
  deck = with_field(deck, 19, 18, "19810340");
  const auto r = run_process(kExe + " --check", deck);
  CHECK(r.exit_code == 2);
  CHECK(r.out.empty());
  const std::vector<std::string> errors = cli_lines(r.err);
  REQUIRE(errors.size() == 2);
  CHECK(errors[0].find("deck line 6, columns 45-55 (*80* latitude)") == 0);
  CHECK(errors[0].find("\"325O0000000\"") != std::string::npos);
  CHECK(errors[1].find("deck line 19, columns 19-26 (*LG* date)") == 0);
  // The same without --check: the deck is read first.
  const auto again = run_process(kExe, deck);
  CHECK(again.exit_code == 2);
  CHECK(again.out.empty());
}

TEST_CASE("Usage errors exit 64", "[cli]") {
  const auto flag = run_process(kExe + " --no-such-flag", example_deck());
  CHECK(flag.exit_code == 64);
  CHECK(flag.out.empty());
  CHECK_FALSE(flag.err.empty());
  const auto missing = run_process(kExe + " --check /nonexistent/deck.dat");
  CHECK(missing.exit_code == 64);
  CHECK(missing.err.find("/nonexistent/deck.dat") != std::string::npos);
  const auto epoch =
      run_process("SOURCE_DATE_EPOCH=yesterday " + kExe + " --check", example_deck());
  CHECK(epoch.exit_code == 64);
  CHECK(epoch.out.empty());
}

TEST_CASE("inertc answers --version and --help", "[cli]") {
  const auto version = run_process(kExe + " --version");
  CHECK(version.exit_code == 0);
  CHECK(version.out == "inertc " INERTC_VERSION "\n");
  const auto help = run_process(kExe + " --help");
  CHECK(help.exit_code == 0);
  CHECK(help.out.find("--check") != std::string::npos);
}

TEST_CASE("With SOURCE_DATE_EPOCH two runs give the same bytes", "[cli]") {
  namespace fs = std::filesystem;
  const fs::path file = fs::temp_directory_path() / "inertc-test-cli-example.dat";
  { std::ofstream(file, std::ios::binary) << example_deck(); }
  const std::string command = "SOURCE_DATE_EPOCH=951782400 " + kExe + " --check";
  const auto first = run_process(command, example_deck());
  const auto second = run_process(command + " '" + file.string() + "'");
  fs::remove(file);
  CHECK(first.exit_code == 0);
  CHECK(second.exit_code == 0);
  CHECK(first.out == second.out);  // standard input and a DECK file give one listing
  CHECK(first.out.find("2000-02-29 00:00:00 UTC") != std::string::npos);
  CHECK(first.out.find("(processor time not shown: SOURCE_DATE_EPOCH is set)") !=
        std::string::npos);
  // Without it the run time and processor time are shown instead.
  const auto timed = run_process("env -u SOURCE_DATE_EPOCH " + kExe + " --check", example_deck());
  CHECK(timed.out.find("not shown") == std::string::npos);
  CHECK(timed.out.find("PROCESSOR TIME") != std::string::npos);
}

namespace {

const std::string kSim = std::string("'") + INERTC_SIM_EXE + "'";
const std::string kArizona = std::string(INERTC_DATA_DIR) + "/arizona.dat";

}  // namespace

TEST_CASE("An unknown option is named as such, with the nearest known one, not the deck", "[cli]") {
  // CLI11 said "The following arguments were not expected: arizona.dat --jsn", blaming the deck.
  const auto r = run_process(kExe + " --jsn out.json '" + kArizona + "'");
  CHECK(r.exit_code == 64);
  CHECK(r.out.empty());
  CHECK(r.err.rfind("inertc: unknown option --jsn (did you mean --json?)\n", 0) == 0);
  CHECK_FALSE(has(r.err, "arizona.dat"));
  const auto far = run_process(kExe + " --zzzzzzzz '" + kArizona + "'");
  CHECK(far.exit_code == 64);
  CHECK(far.err.rfind("inertc: unknown option --zzzzzzzz\n", 0) == 0);
  const auto extra = run_process(kExe + " '" + kArizona + "' second.dat");
  CHECK(extra.exit_code == 64);
  CHECK(extra.err.rfind("inertc: unexpected argument \"second.dat\"", 0) == 0);
  const auto sim = run_process(kSim + " --nosie 0.1");
  CHECK(sim.exit_code == 64);
  CHECK(sim.err.rfind("inertc-sim: unknown option --nosie (did you mean --noise?)\n", 0) == 0);
}

TEST_CASE("Ranges and bad numbers are said plainly, prefixed by the program", "[cli]") {
  // "--noise 0,1" is not a number; the message is one short line, not a 300-digit range.
  const auto noise = run_process(kSim + " --noise 0,1");
  CHECK(noise.exit_code == 64);
  CHECK(noise.err.rfind("inertc-sim: --noise: expected a number, found \"0,1\"\n", 0) == 0);
  CHECK(noise.err.size() < 120);
  const auto huge = run_process(kSim + " --noise 1e300");
  CHECK(huge.exit_code == 64);
  CHECK(has(huge.err, "inertc-sim: --noise: expected a number of metres from 0 to 1000"));
  CHECK(huge.err.size() < 160);
  // --alpha's range was printed with six fixed decimals: "0.000000 to 0.500000".
  const auto alpha = run_process(kExe + " --alpha 2 --compare table.txt");
  CHECK(alpha.exit_code == 64);
  CHECK(has(alpha.err, "inertc: --alpha: expected a number from 1e-09 to 0.5, found 2"));
  const auto shard = run_process(kExe + " --shard 0/3 '" + kArizona + "'");
  CHECK(shard.exit_code == 64);
  CHECK(shard.err.rfind("inertc: --shard: expected K/N", 0) == 0);
}

TEST_CASE("A DECK of - is standard input, an output FILE of - standard output", "[cli]") {
  const std::string deck = read_file(kArizona);
  const auto named = run_process("SOURCE_DATE_EPOCH=0 " + kExe + " --check '" + kArizona + "'");
  const auto dash = run_process("SOURCE_DATE_EPOCH=0 " + kExe + " --check -", deck);
  REQUIRE(named.exit_code == 0);
  CHECK(dash.exit_code == 0);
  CHECK(dash.out == named.out);
  // --csv -: the CSV instead of the listing on standard output; the same bytes as a file.
  const std::string file = std::filesystem::temp_directory_path() / "inertc-cli-dash.csv";
  const auto to_file = run_process("SOURCE_DATE_EPOCH=0 " + kExe + " --csv '" + file + "' -", deck);
  const auto to_out = run_process("SOURCE_DATE_EPOCH=0 " + kExe + " --csv - -", deck);
  REQUIRE(to_file.exit_code == 0);
  CHECK(to_out.exit_code == 0);
  CHECK(to_out.out == read_file(file));
  CHECK(to_out.out.rfind("ssn,", 0) == 0);
  std::filesystem::remove(file);
  const auto two = run_process(kExe + " --json - --csv - '" + kArizona + "'");
  CHECK(two.exit_code == 64);
  CHECK(has(two.err, "inertc: --json - and --csv - both ask for standard output"));
  const auto truth = run_process(kSim + " --truth -");
  CHECK(truth.exit_code == 64);
  CHECK(truth.out.empty());
  CHECK(has(truth.err, "inertc-sim: --truth -: the deck goes to standard output"));
}

TEST_CASE("A deck that cannot be read is reported with the system's reason", "[cli]") {
  const auto missing = run_process(kExe + " /nonexistent/deck.dat");
  CHECK(missing.exit_code == 64);
  CHECK(has(missing.err,
            "inertc: cannot read deck file \"/nonexistent/deck.dat\": No such file or directory"));
  const auto directory = run_process(kExe + " /tmp");
  CHECK(directory.exit_code == 64);
  CHECK(has(directory.err, "\"/tmp\": it is a directory"));
  const auto table = run_process(kExe + " --compare /nonexistent/table.txt");
  CHECK(table.exit_code == 64);
  CHECK(has(table.err, "\"/nonexistent/table.txt\": No such file or directory"));
}

TEST_CASE("Both programs' --help give the one exit-status scheme", "[cli]") {
  for (const std::string& program : {kExe, kSim}) {
    const auto help = run_process(program + " --help");
    REQUIRE(help.exit_code == 0);
    CHECK(has(help.out, "0 success"));
    CHECK(has(help.out, "1 the"));
    CHECK(has(help.out, "64 usage error"));
    CHECK(has(help.out, "the same scheme as"));
  }
}
