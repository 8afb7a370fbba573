// libFuzzer target: arbitrary bytes as the tables of `inertc --compare` (a table of prior
// results, or the shard tables of `inertc --shard` to merge), through the table readers and
// then compare_tables, the function the command line runs once it has read its files. The input
// holds one table, or several separated by lines of "#%%" alone (see kTableSeparator).
//
// Whatever the bytes: the readers throw only their documented errors (PriorResultsError naming
// a line and a column inside the table, or std::invalid_argument for shard tables that do not
// fit together, with a message); the comparison ends in an exit status of the contract (0, 1,
// 2, 64) without a crash, sanitizer report, leak or other exception; a failure says why and
// prints no listing; a success prints a whole listing, or a JSON document that parses.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "inertc/deck/command_line.hpp"
#include "inertc/program/program.hpp"
#include "inertc/study/allocation_search.hpp"
#include "inertc/study/prior_results.hpp"

namespace {

// Between two tables of one input: a comment to both readers, so that a seed made of real
// tables joined by it reads as those tables, and one the mutations can make and unmake.
constexpr std::string_view kTableSeparator = "#%%";
// Inputs of more tables are read but not compared: each table is read once for its own errors
// and once more in the merge, so the work grows with their number.
constexpr std::size_t kMaxTablesToCompare = 8;
// The comparison of prior results F-tests every nested pair of rows (Appendix 2 and 3 tables):
// quadratic in the rows. Appendix 1's 96 rows take 0.14 s an execution under the sanitizers,
// where a table of 7 takes 7 ms. The readers see every input whatever its size.
constexpr std::size_t kMaxRowsToCompare = 48;
// A shard table's "#! in FIRST COUNT" line stands for COUNT members of the confidence set,
// which the reader stores one by one (a real table of the tutorial's whole space announces a
// million): a table of 4 KB announcing all 6^9 takes 1.5 s to merge without the sanitizers,
// and the target reads each table five times. The seeds announce at most 643.
constexpr std::uint64_t kMaxMembersToRead = 20000;

[[noreturn]] void contract_broken(const std::string& what) {
  std::fputs(what.c_str(), stderr);
  std::fputc('\n', stderr);
  std::abort();
}

std::vector<std::string> split_tables(std::string_view text) {
  std::vector<std::string> tables(1);
  while (!text.empty()) {
    const std::size_t end = text.find('\n');
    const std::string_view line =
        text.substr(0, end == std::string_view::npos ? text.size() : end + 1);
    text.remove_prefix(line.size());
    const std::string_view bare = line.substr(0, line.find_last_not_of("\r\n") + 1);
    if (bare == kTableSeparator)
      tables.emplace_back();
    else
      tables.back() += line;
  }
  return tables;
}

// The members the "#! set" lines of a table announce (members=M), summed; a table that
// announces more than kMaxMembersToRead is not read. A crude look at the format, on purpose: an
// unreadable count here is the reader's error to find, so it counts as none.
std::uint64_t announced_members(std::string_view text) {
  std::uint64_t total = 0;
  for (std::size_t at = text.find("members="); at != std::string_view::npos;
       at = text.find("members=", at + 1)) {
    std::uint64_t value = 0;
    for (std::size_t i = at + 8; i < text.size() && text[i] >= '0' && text[i] <= '9'; ++i) {
      value = value * 10 + static_cast<std::uint64_t>(text[i] - '0');
      if (value > kMaxMembersToRead) return value;
    }
    total += value;
    if (total > kMaxMembersToRead) return total;
  }
  return total;
}

// The line and column a PriorResultsError names must lie in the table (the column may be one
// past a line's end, where a missing field would start).
void check_position(const inertc::PriorResultsError& e, std::string_view text) {
  if (std::string_view(e.what()).empty()) contract_broken("a table error without a message");
  std::vector<std::size_t> lengths;
  for (std::size_t start = 0;;) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    lengths.push_back(end - start);
    if (end == text.size()) break;
    start = end + 1;
  }
  const bool inside = e.line() >= 1 && static_cast<std::size_t>(e.line()) <= lengths.size() &&
                      e.column() >= 1 &&
                      static_cast<std::size_t>(e.column()) <= lengths[e.line() - 1] + 1;
  if (!inside)
    contract_broken(std::string("a table error names no place in the table: ") + e.what());
}

// read_prior_results on one table: only its documented error. The rows, or none.
std::optional<std::vector<inertc::StudyRow>> read_prior(const std::string& text) {
  try {
    return inertc::read_prior_results(text);
  } catch (const inertc::PriorResultsError& e) {
    check_position(e, text);
    return std::nullopt;
  }
}

// A shard table read alone, as compare_tables first reads each: only the documented errors.
// True when it reads.
bool read_shard(const std::string& text) {
  try {
    (void)inertc::merge_shard_tables({text}, 0);
  } catch (const inertc::PriorResultsError& e) {
    check_position(e, text);
    return false;
  } catch (const std::invalid_argument& e) {
    if (std::string_view(e.what()).empty()) contract_broken("a merge error without a message");
    return false;
  }
  return true;
}

// compare_tables as the command line runs it, the listing (json_path empty) or the JSON ("-")
// on `out`; `expected` are the exit statuses the readers' verdicts leave possible. The status.
int check_run(const std::vector<inertc::TableText>& tables, const std::string& json_path,
              std::initializer_list<int> expected) {
  const inertc::RunTime when{0, true};
  std::ostringstream out;
  std::ostringstream err;
  const int status = inertc::compare_tables(tables, json_path, 0.05, when, out, err);
  if (std::find(expected.begin(), expected.end(), status) == expected.end())
    contract_broken("compare_tables returned " + std::to_string(status) +
                    ", not what the readers said of the tables");
  if (status != inertc::kExitSuccess) {
    if (err.str().empty()) contract_broken("a failed comparison said nothing on standard error");
    if (!out.str().empty()) contract_broken("a failed comparison printed a listing");
    return status;
  }
  if (json_path.empty()) {
    if (out.str().find(" END OF INERTC") == std::string::npos)
      contract_broken("a comparison's listing is not whole");
  } else if (nlohmann::json::parse(out.str(), nullptr, false).is_discarded()) {
    contract_broken("a comparison's JSON does not parse");
  }
  return status;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using inertc::kExitDeckErrors, inertc::kExitSuccess, inertc::kExitUsage;
  const std::vector<std::string> texts =
      split_tables(std::string_view(reinterpret_cast<const char*>(data), size));
  std::vector<inertc::TableText> tables;
  for (const std::string& text : texts)
    tables.push_back({"table " + std::to_string(tables.size() + 1), text});
  const std::string json(inertc::kStandardStream);

  if (texts.size() == 1 && !inertc::is_shard_table(texts.front())) {
    const auto rows = read_prior(texts.front());
    if (rows && rows->size() > kMaxRowsToCompare) return 0;
    (void)check_run(tables, "", {rows ? kExitSuccess : kExitDeckErrors});
    if (rows) (void)check_run(tables, json, {kExitSuccess});
    return 0;
  }

  // Shard tables. The prior-results reader must take them too, on its own terms: run_compare
  // with one path reads any table as prior results, to which the "#!" lines are comments.
  bool all_shards = true;
  bool all_read = true;
  for (const std::string& text : texts) {
    (void)read_prior(text);
    if (!inertc::is_shard_table(text)) {
      all_shards = false;
      continue;
    }
    if (announced_members(text) > kMaxMembersToRead) return 0;
    all_read = read_shard(text) && all_read;
  }
  if (texts.size() > kMaxTablesToCompare) return 0;
  if (!all_shards) {
    (void)check_run(tables, "", {kExitUsage});  // several tables are merged only as shards
    return 0;
  }
  if (!all_read) {
    (void)check_run(tables, "", {kExitDeckErrors});
    return 0;
  }
  // Tables that read one by one may still leave a gap, overlap or disagree: 2.
  const int status = check_run(tables, "", {kExitSuccess, kExitDeckErrors});
  (void)check_run(tables, json, {status});
  return 0;
}
