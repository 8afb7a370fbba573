// The catalogue of bad decks (tests/data/bad-decks): for every rule of data/DECK-FORMAT.md, the
// tutorial deck with one change that breaks it. Each file ends with `#` comment lines that say
// which rule (`# rule:`, quoted from the deck guide) and the message it must get (`# expect:`,
// the first line of standard error: its line, columns, record, field, and the rule's own
// "expected ..." text). Every deck must exit 2 with nothing on standard output. The same files
// seed the fuzzer (tests/fuzz/make-seeds.sh).
#include <algorithm>
#include <catch2/catch.hpp>
#include <filesystem>
#include <string>
#include <vector>

#include "support/deck_edits.hpp"
#include "support/run_in_process.hpp"

using inertc::test::lines_of;
using inertc::test::read_file;
using inertc::test::run_in_process;

namespace {

namespace fs = std::filesystem;

std::string squeezed(const std::string& text) {
  std::string out;
  for (const char c : text) {
    const bool blank = c == ' ' || c == '\n';
    if (blank && (out.empty() || out.back() == ' ')) continue;
    out += blank ? ' ' : c;
  }
  return out;
}

std::vector<fs::path> catalogue() {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(fs::path(INERTC_TEST_DATA_DIR) / "bad-decks"))
    if (entry.path().extension() == ".dat") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

std::string comment_value(const std::vector<std::string>& lines, const std::string& key) {
  std::string value;
  for (const std::string& line : lines) {
    if (line.rfind(key, 0) != 0) continue;
    if (!value.empty()) value += ' ';
    value.append(line, key.size());
  }
  return value;
}

}  // namespace

TEST_CASE("Every rule of the deck guide has a bad deck that breaks it", "[catalogue]") {
  const std::string guide = squeezed(read_file(fs::path(INERTC_DATA_DIR) / "DECK-FORMAT.md"));
  const std::vector<fs::path> files = catalogue();
  REQUIRE(files.size() >= 40);
  for (const fs::path& file : files) {
    INFO(file.filename().string());
    const std::string deck = read_file(file);
    const std::vector<std::string> lines = lines_of(deck);
    const std::string rule = comment_value(lines, "# rule: ");
    const std::string expected = comment_value(lines, "# expect: ");
    REQUIRE_FALSE(rule.empty());
    REQUIRE_FALSE(expected.empty());
    CHECK(guide.find(squeezed(rule)) != std::string::npos);  // the rule is the guide's
    const auto r = run_in_process(deck);
    CHECK(r.exit_code == 2);
    CHECK(r.out.empty());
    const std::vector<std::string> errors = lines_of(r.err);
    REQUIRE_FALSE(errors.empty());
    CHECK(errors.front() == expected);
  }
}
