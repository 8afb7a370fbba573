// The results of a run are computed once, by compute_results(), and the outputs only print
// them: the cofactor blocks asked for are counted by the adjustment's own Cofactors value, and
// writing the listing and the --json file asks for none. A study whose main adjustment does
// not converge is left out with that reason, which section 12 prints. In process (run_deck,
// write_outputs): no executable needed.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "inertc/adjustment/length_relative_accuracy.hpp"
#include "inertc/deck/deck_checks.hpp"
#include "inertc/deck/deck_reader.hpp"
#include "inertc/program/program.hpp"
#include "inertc/quality/reading_tests.hpp"
#include "inertc/results/run_results.hpp"
#include "support/deck_edits.hpp"
#include "support/run_process.hpp"
#include "support/truth_decks.hpp"

using namespace inertc;
using namespace inertc::test;

namespace {

// The distinct sets of parameters that the legs use (legs using none left out): the blocks
// of per-set correlations (correlations.hpp), counted here from the allocation alone.
std::size_t parameter_sets(const Deck& deck) {
  std::set<std::vector<std::optional<int>>> sets;
  for (std::size_t leg = 0; leg < deck.network.legs.size(); ++leg) {
    std::vector<std::optional<int>> set;
    bool any = false;
    for (int c = 0; c < kCategories; ++c) {
      set.push_back(deck.allocation.parameter(leg, c));
      any = any || set.back().has_value();
    }
    if (any) sets.insert(set);
  }
  return sets.size();
}

std::string line_starting(const std::string& text, const std::string& start) {
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (line.find_first_not_of(' ') != std::string::npos &&
        line.substr(line.find_first_not_of(' ')).starts_with(start))
      return line;
  return {};
}

}  // namespace

TEST_CASE("A --json run computes the accuracy analysis and the correlations once", "[results]") {
  const std::string text = with_options(arizona_text(), "PRINT=RESIDUALS,ACCURACY,CORRELATIONS");
  const Deck deck = read_deck(text);
  REQUIRE(deck.allocation.total() > kFullCorrelationLimit);  // per-set blocks
  const std::size_t lines = directly_connected_lines(deck.network).size();
  const std::size_t sets = parameter_sets(deck);
  REQUIRE(lines > 0);
  REQUIRE(sets > 1);

  CofactorCounters counted;
  const RunResults results =
      compute_results(deck, check_deck(deck, deck_check_options(deck)), {.counters = &counted});
  const CofactorCounters computed = counted;
  CHECK(computed.factorisations == 1);
  // One block per line (its 4x4 covariance), one per parameter set, one per station (its 3x3
  // error ellipse, which the network map shares) and one per line again (its 6x6 relative ellipse):
  // each analysis once.
  const std::size_t stations = deck.network.stations.size();
  CHECK(computed.blocks == static_cast<long>(lines + sets + stations + lines));
  REQUIRE(results.correlations.has_value());
  CHECK(computed.columns_solved ==
        results.accuracy.columns_solved + results.correlations->columns_solved);

  const std::filesystem::path json =
      std::filesystem::temp_directory_path() / "inertc-test-run-results.json";
  AdjustmentRequest request;
  request.json_path = json.string();
  std::ostringstream out, err;
  REQUIRE(write_outputs(deck, text, results, request, {0, true}, out, err) == kExitSuccess);
  // The listing (sections 9 and 10 printed) and the JSON asked the cofactors for nothing.
  const CofactorCounters printed = counted;
  CHECK(printed.blocks == computed.blocks);
  CHECK(printed.columns_solved == computed.columns_solved);
  CHECK(out.str().find(" 9. LENGTH RELATIVE ACCURACIES") != std::string::npos);
  CHECK(out.str().find("10. CORRELATIONS OF THE SYSTEM PARAMETERS") != std::string::npos);
  const nlohmann::json document = nlohmann::json::parse(read_file(json));
  std::filesystem::remove(json);
  CHECK(document["adjustments"][0]["length_relative_accuracies"].size() == lines);
  CHECK(document["adjustments"][0]["correlations"]["blocks"].size() == sets);
}

TEST_CASE("A study whose main adjustment does not converge: section 12 says why it is missing",
          "[results][study]") {
  // One Gauss-Newton step cannot converge: the preliminary elevations are whole metres off.
  const std::string text =
      with_options(read_file(INERTC_DATA_DIR "/arizona-study.dat"), "MAXITER=1");
  const std::filesystem::path json =
      std::filesystem::temp_directory_path() / "inertc-test-study-not-converged.json";
  AdjustmentRequest request;
  request.json_path = json.string();
  std::ostringstream out, err;
  CHECK(run_deck(text, request, {0, true}, out, err) == kExitAdjustmentFailed);
  const std::string listing = out.str();
  CHECK(listing.find("ADJUSTMENT NOT CONVERGED") != std::string::npos);
  CHECK(listing.find("\n11. ALLOCATION STUDY\n") == std::string::npos);  // no heading
  CHECK(line_starting(listing, "11. ALLOCATION STUDY") ==
        "   11. ALLOCATION STUDY                        not run: the main adjustment did not "
        "converge (section 4 says why)");
  CHECK(listing.find("not printed by this version") == std::string::npos);
  CHECK(line_starting(listing, "ADJUSTMENTS RUN").ends_with(" 1"));
  CHECK(err.str().find("did not converge") != std::string::npos);
  const nlohmann::json document = nlohmann::json::parse(read_file(json));
  std::filesystem::remove(json);
  CHECK(document["adjustments"][0]["converged"] == false);
  CHECK_FALSE(document.contains("study"));
}

TEST_CASE("With SNOOP=REMOVE the study is of the deck without the suspects' cards", "[results]") {
  // 15 m north in the third reading of the seventh leg of the study deck. SNOOP=REPORT studies
  // the deck as read; SNOOP=REMOVE must study the deck of record, without the suspects' cards.
  // Removing a reading merges the two differences it enters into one: three observations fewer
  // and the same unknowns, so every scheme loses three degrees of freedom per suspect.
  Deck deck = read_deck(read_file(std::string(INERTC_DATA_DIR) + "/arizona-study.dat"));
  REQUIRE_FALSE(deck.study.empty());
  Reading& reading = deck.network.legs[6].readings[2];
  reading.latitude += 15.0 / reading_metres_per_unit(deck, reading)[0];
  deck.options.snoop = SnoopMode::Report;
  const RunResults reported = compute_results(deck);
  deck.options.snoop = SnoopMode::Remove;
  const RunResults removed = compute_results(deck);
  REQUIRE(reported.blunders.has_value());
  const int suspects = static_cast<int>(reported.blunders->suspects.size());
  REQUIRE(suspects >= 1);
  CHECK(reported.blunders->suspects.front().line == reading.line);
  CHECK(removed.adjustment.degrees_of_freedom ==
        reported.adjustment.degrees_of_freedom - 3 * suspects);
  REQUIRE(reported.study.has_value());
  REQUIRE(removed.study.has_value());
  REQUIRE(removed.study->rows.size() == reported.study->rows.size());
  for (std::size_t i = 0; i < reported.study->rows.size(); ++i) {
    const StudyRow& with = reported.study->rows[i];
    const StudyRow& without = removed.study->rows[i];
    INFO(with.code);
    REQUIRE(without.code == with.code);
    if (with.failed || without.failed) continue;
    CHECK(without.degrees_of_freedom == with.degrees_of_freedom - 3 * suspects);
    CHECK(without.vtpv < with.vtpv);
  }
}

TEST_CASE("The thread count goes down to the study's pool, and no result depends on it",
          "[results][threads]") {
  // CTest runs every test with OMP_NUM_THREADS=1: a study on 2 threads has its count from
  // ComputeOptions, not from the environment.
  Deck deck = read_deck(read_file(std::string(INERTC_DATA_DIR) + "/arizona-study.dat"));
  REQUIRE(deck.study.size() >= 2);
  const DeckChecks checks = check_deck(deck, deck_check_options(deck));
  const RunResults one = compute_results(deck, checks, {.threads = 1});
  const RunResults two = compute_results(deck, checks, {.threads = 2});
  REQUIRE(one.study.has_value());
  REQUIRE(two.study.has_value());
  CHECK(one.study->threads == 1);
  CHECK(two.study->threads == 2);
  REQUIRE(one.study->rows.size() == two.study->rows.size());
  for (std::size_t i = 0; i < one.study->rows.size(); ++i) {
    INFO(one.study->rows[i].code);
    CHECK(one.study->rows[i].failed == two.study->rows[i].failed);
    CHECK(one.study->rows[i].vtpv == two.study->rows[i].vtpv);  // the same sums, bit for bit
  }
  CHECK(one.adjustment.vtpv == two.adjustment.vtpv);
}
