// Shard tables (`inertc --shard`, merged by `inertc --compare`) are read as strictly as a deck:
// a bad or impossible number is exit 2 with the file, line and column, what was expected and
// what was found; a truncated table (no `#! end` line, a `#! row` without its row) is named;
// tables whose slices leave schemes out, overlap or repeat one another are named, with the
// ranges. Each used to be accepted with exit 0 (a count of -1 wrapped round to 2^64 - 1, a V'PV
// of nan ranked, a lost last shard ranked the others alone). Through the executable, and the
// last test through compare_tables in memory.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "inertc/program/program.hpp"
#include "support/run_process.hpp"

using inertc::test::has;
using inertc::test::run_process;

namespace {

namespace fs = std::filesystem;
using inertc::test::kExe;

/// A shard table over schemes [first, last): the finest scheme and one ranked scheme (index
/// 10: AAAAAAABE, in the first half), as `inertc --shard` writes them.
std::string table(std::uint64_t first, std::uint64_t last, const std::string& ranked = "",
                  bool end = true) {
  std::string text =
      "# inertc allocation search\n#! search EXHAUSTIVE first=" + std::to_string(first) +
      " last=" + std::to_string(last) + " screened=" + std::to_string(last - first) +
      " singular=0 alpha=0.05 keep=20\n"
      "#! row AAAAAAAAA 72 111\n"
      "AAAAAAAAA 12 12.968630735898998 1.0807192279915832\n";
  int rows = 1;
  if (!ranked.empty()) {
    text += ranked;
    ++rows;
  }
  if (end) text += "#! end rows=" + std::to_string(rows) + "\n";
  return text;
}

constexpr std::uint64_t kHalf = 5038848;  // 6^9 / 2
const std::string kRanked =
    "#! row AAAAAAABE 64 111\nAAAAAAABE 20 31.819511173093815 1.5909755586546907\n";

/// Tables written to scratch files named `shard-1.txt`, ... and merged by --compare.
struct Tables {
  fs::path dir;
  std::vector<std::string> names;
  explicit Tables(const std::vector<std::string>& texts) {
    dir = fs::temp_directory_path() / ("inertc-shard-tables-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    for (std::size_t i = 0; i < texts.size(); ++i) {
      names.push_back((dir / ("shard-" + std::to_string(i + 1) + ".txt")).string());
      std::ofstream(names.back(), std::ios::binary) << texts[i];
    }
  }
  ~Tables() { fs::remove_all(dir); }
  [[nodiscard]] inertc::test::ProcessResult compare(std::vector<std::size_t> which = {}) const {
    if (which.empty())
      for (std::size_t i = 0; i < names.size(); ++i) which.push_back(i);
    std::string command = kExe + " --compare";
    for (const std::size_t i : which) command += " '" + names[i] + "'";
    return run_process(command);
  }
};

void refused(const inertc::test::ProcessResult& r, const std::vector<std::string>& parts) {
  INFO(r.err);
  CHECK(r.exit_code == 2);
  for (const std::string& part : parts) CHECK(has(r.err, part));
  CHECK_FALSE(has(r.err, "internal error"));
  CHECK(r.out.empty());
}

}  // namespace

TEST_CASE("Two shard tables covering the 6^9 schemes merge", "[shard-tables]") {
  const Tables t({table(0, kHalf, kRanked), table(kHalf, 10077696)});
  const auto r = t.compare();
  INFO(r.err);
  CHECK(r.exit_code == 0);
  CHECK(has(r.out, "MERGED ALLOCATION SEARCH: 2 SHARDS"));
  CHECK(has(r.out, "AAAAAAABE"));
}

TEST_CASE("A bad number in a shard table names the file, line, column, expected and found",
          "[shard-tables]") {
  struct Case {
    std::string from, to, expected;
    int line, column;
  };
  const std::vector<Case> cases = {
      // std::stoull read "-1" as 2^64 - 1.
      {"screened=5038848", "screened=-1", "expected the schemes screened, a whole number", 2, 52},
      {"screened=5038848", "screened=99999999", "a whole number from 0 to 5038848", 2, 52},
      {"alpha=0.05", "alpha=nan", "expected ALPHA, a number from 1e-09 to 0.5", 2, 77},
      {"12 12.968630735898998", "12 nan", "expected V'PV, a finite number > 0, found \"nan\"", 4,
       14},
      {"12 12.968630735898998", "12 inf", "expected V'PV, a finite number > 0, found \"inf\"", 4,
       14},
      {"12 12.968630735898998", "12 -3", "expected V'PV, a finite number > 0, found \"-3\"", 4, 14},
      {"12 12.968630735898998", "12 1e999", "found \"1e999\"", 4, 14},
      // A static_cast of std::stoull read 4294967308 as 12.
      {"AAAAAAAAA 12 ", "AAAAAAAAA 4294967308 ", "expected DF, from 1 to the 111 observations", 4,
       11},
      {"AAAAAAAAA 12 ", "AAAAAAAAA 0 ", "expected DF", 4, 11},
      {"AAAAAAAAA 12 ", "AAAAAAAAA 200 ", "expected DF, from 1 to the 111 observations", 4, 11},
      {"1.0807192279915832", "zero", "expected the variance of unit weight", 4, 33},
      {"#! row AAAAAAAAA 72 111", "#! row AAAAAAAAA 72 -111", "an observation count", 3, 21},
  };
  for (const Case& c : cases) {
    INFO(c.to);
    std::string first = table(0, kHalf);
    const auto at = first.find(c.from);
    REQUIRE(at != std::string::npos);
    first.replace(at, c.from.size(), c.to);
    const Tables t({first, table(kHalf, 10077696)});
    refused(t.compare(), {t.names[0] + ": line " + std::to_string(c.line) + ", column " +
                              std::to_string(c.column) + ": ",
                          c.expected});
  }
}

TEST_CASE("An impossible shard table is refused: a row outside its slice, a row twice",
          "[shard-tables]") {
  {
    const Tables t({table(0, kHalf), table(kHalf, 10077696, kRanked)});  // index 10 < kHalf
    refused(t.compare(), {t.names[1] + ": line 5, column 8: expected a scheme of the slice "
                                       "5038848 to 10077696 (exclusive), found \"AAAAAAABE\""});
  }
  {
    std::string twice = table(0, kHalf, kRanked + kRanked);
    twice.replace(twice.find("end rows=2"), 10, "end rows=3");
    const Tables t({twice, table(kHalf, 10077696)});
    refused(t.compare(), {t.names[0] + ": line 7, column 8: scheme AAAAAAABE already given on "
                                       "line 5"});
  }
}

TEST_CASE("A truncated shard table is named", "[shard-tables]") {
  {
    const Tables t({table(0, kHalf, kRanked, false), table(kHalf, 10077696)});
    refused(t.compare(), {t.names[0] + ": line 6, column 1: the table is truncated: no \"#! end "
                                       "rows=R\" line"});
  }
  {
    // Cut after a "#! row" line: its row is missing.
    const std::string cut = table(0, kHalf, "#! row AAAAAAABE 64 111\n", false);
    const Tables t({cut, table(kHalf, 10077696)});
    refused(t.compare(), {t.names[0] + ": line 5, column 1: the table is truncated: the row of "
                                       "AAAAAAABE announced on line 5 is missing"});
  }
  {
    // The "#! end" line does not count the rows above it.
    std::string short_count = table(0, kHalf, kRanked);
    short_count.replace(short_count.find("rows=2"), 6, "rows=7");
    const Tables t({short_count, table(kHalf, 10077696)});
    refused(t.compare(), {t.names[0] + ": line 7, column 8: expected rows=2 (the rows above), "
                                       "found \"rows=7\""});
  }
}

TEST_CASE("Shard tables that leave schemes out, overlap or repeat are named", "[shard-tables]") {
  {
    // The last shard lost: its range is named.
    const Tables t({table(0, kHalf, kRanked)});
    refused(t.compare(), {"schemes 5038848 to 10077696 (exclusive) are in no table"});
  }
  {
    // A shard in the middle lost.
    const Tables t({table(0, 1000), table(2000, 10077696)});
    refused(t.compare(), {"schemes 1000 to 2000 (exclusive) are in no table"});
  }
  {
    // The first shard lost.
    const Tables t({table(1000, 10077696)});
    refused(t.compare(), {"schemes 0 to 1000 (exclusive) are in no table"});
  }
  {
    const Tables t({table(0, kHalf), table(kHalf, 10077696)});
    refused(t.compare({0, 1, 1}), {t.names[1] + " and " + t.names[1] +
                                   " are the same shard (schemes 5038848 to "
                                   "10077696 (exclusive)): a table given twice?"});
  }
  {
    const Tables t({table(0, kHalf + 10), table(kHalf, 10077696)});
    refused(t.compare(), {t.names[1] + " and " + t.names[0] +
                          " overlap: schemes 5038848 to 5038858 (exclusive) are in both"});
  }
}

TEST_CASE("Terminal escapes in a shard table are shown escaped, never written raw",
          "[shard-tables][hardening]") {
  // Each field that a message quotes back, holding ESC sequences (clear screen, set the
  // window title), DEL and a byte that is not UTF-8: the message shows every such byte as
  // \xHH, so that a merged table from an untrusted host cannot drive the terminal.
  const std::string esc = "\x1b[2J\x1b]0;owned\x07\x7f\xff";
  const std::string shown = "\\x1B[2J\\x1B]0;owned\\x07\\x7F\\xFF";
  struct Case {
    std::string from, to, expected;
  };
  const std::vector<Case> cases = {
      {"screened=5038848", "screened=" + esc,
       "expected the schemes screened, a whole number from 0 to 5038848, found \"" + shown + "\""},
      {"alpha=0.05", esc, "expected alpha=..., found \"" + shown + "\""},
      {"12 12.968630735898998", "12 " + esc,
       "expected V'PV, a finite number > 0, found \"" + shown + "\""},
      {"#! end rows=1\n", "#! end rows=1\n" + esc + "\n",
       "expected nothing after the \"#! end\" line, found \"" + shown + "\""},
      {"rows=1", "rows=" + esc,
       "expected the rows of the table, a whole number from 1 to 10077696, found \"" + shown +
           "\""},
  };
  for (const Case& c : cases) {
    INFO(c.expected);
    std::string first = table(0, kHalf);
    const auto at = first.find(c.from);
    REQUIRE(at != std::string::npos);
    first.replace(at, c.from.size(), c.to);
    const Tables t({first, table(kHalf, 10077696)});
    const auto r = t.compare();
    refused(r, {c.expected});
    for (const char raw : {'\x1b', '\x07', '\x7f', '\xff'})
      CHECK(r.err.find(raw) == std::string::npos);
  }
}

TEST_CASE("compare_tables merges tables held in memory and names a bad one by its name",
          "[shard-tables]") {
  // What --compare runs once it has read its files, on texts in memory (the fuzz target for the
  // tables calls it so): the names stand for the paths in the listing and the messages.
  const inertc::RunTime when{0, true};
  {
    std::ostringstream out, err;
    const int status = inertc::compare_tables(
        {{"first half", table(0, kHalf, kRanked)}, {"second half", table(kHalf, 10077696)}}, "",
        0.05, when, out, err);
    INFO(err.str());
    CHECK(status == 0);
    CHECK(has(out.str(), "MERGED ALLOCATION SEARCH: 2 SHARDS"));
    CHECK(has(out.str(), "AAAAAAABE"));
    CHECK(err.str().empty());
  }
  {
    std::ostringstream out, err;
    const int status = inertc::compare_tables({{"first half", table(0, kHalf, kRanked)},
                                               {"second half", table(kHalf, 10077696, "", false)}},
                                              "", 0.05, when, out, err);
    CHECK(status == 2);
    CHECK(has(err.str(), "second half: line 4, column 1: the table is truncated"));
    CHECK(out.str().empty());
  }
  {
    // One table that is not a shard table is a table of prior results, titled by its name.
    std::ostringstream out, err;
    const int status = inertc::compare_tables({{"thesis rows", "AAA 954 3.09\nBBB 1098 3.15\n"}},
                                              "", 0.05, when, out, err);
    INFO(err.str());
    CHECK(status == 0);
    CHECK(has(out.str(), "COMPARISON OF PRIOR RESULTS: thesis rows"));
  }
}
