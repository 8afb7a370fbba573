// libFuzzer target: arbitrary bytes as a deck, through the deck reader and the whole run of
// inertc (check listing, adjustment, study, listing, JSON), as `inertc DECK` would do it but
// without files; a deck that asks for the exhaustive allocation search as
// `inertc --shard K/N DECK` runs it on one slice instead, and a deck with planned readings (blank
// positions) as `inertc --plan --simulate 2 --errors thesis DECK`. Whatever the bytes, each run
// must end in an exit status of the contract (0, 1 or 2) with no crash, sanitizer report, leak or
// internal error, a deck with errors must leave the listing empty, a failure must say why, and the
// table a shard writes must read back as a shard table.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>

#include "inertc/deck/deck_reader.hpp"
#include "inertc/program/program.hpp"
#include "inertc/simulator/error_model.hpp"
#include "inertc/study/allocation_search.hpp"
#include "inertc/study/prior_results.hpp"

namespace {

// The whole run is fuzzed on small decks only: a mutated 1000-reading deck (or a study of 216
// schemes) takes seconds per execution, which would starve the search; the reader sees every
// input whatever its size.
constexpr std::size_t kMaxReadingsToAdjust = 120;
constexpr std::size_t kMaxStudySchemesToAdjust = 8;
// `*ST*EXHAUSTIVE` screens all 6^9 schemes: 40 s for the tutorial deck without sanitizers, so
// such a deck is not run whole but screened on one slice of this many (about 100 schemes; 0.7 s
// under the sanitizers, most of it the confidence set's rigorous probes), chosen by its bytes.
constexpr int kShardSlices = 100000;
// Surveys the `--plan` run simulates and adjusts: two, so that its summary is of several.
constexpr int kPlanSimulations = 2;

// What the runs below do with a deck that reads.
struct Runs {
  bool adjust = false;  // small enough for the runs after --check
  bool shard = false;   // EXHAUSTIVE: one slice as --shard, not the whole run
  bool plan = false;    // a reading without a position: --plan
};

Runs runs_of(const inertc::Deck& deck) {
  Runs runs;
  std::size_t readings = 0;
  for (const auto& leg : deck.network.legs) {
    readings += leg.readings.size();
    for (const auto& reading : leg.readings) runs.plan = runs.plan || !reading.has_coordinates;
  }
  runs.adjust = readings <= kMaxReadingsToAdjust && deck.study.size() <= kMaxStudySchemesToAdjust;
  runs.shard = deck.search == inertc::SearchMode::Exhaustive;
  return runs;
}

[[noreturn]] void contract_broken(const std::string& what) {
  std::fputs(what.c_str(), stderr);
  std::fputc('\n', stderr);
  std::abort();
}

// One run of the deck; what it wrote on standard output when it succeeded.
std::string run(std::string_view text, const inertc::AdjustmentRequest& request) {
  const inertc::RunTime when{0, true};
  std::ostringstream out;
  std::ostringstream err;
  const int status = inertc::run_deck(text, request, when, out, err);
  if (status != inertc::kExitSuccess && status != inertc::kExitAdjustmentFailed &&
      status != inertc::kExitDeckErrors)
    contract_broken("run_deck returned an exit status outside 0, 1, 2");
  if (status == inertc::kExitDeckErrors && !out.str().empty())
    contract_broken("a deck with errors printed a listing");
  if (status != inertc::kExitSuccess && err.str().empty())
    contract_broken("a failed run said nothing on standard error");
  return status == inertc::kExitSuccess ? out.str() : std::string();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  Runs runs;
  try {
    runs = runs_of(inertc::read_deck(text));
  } catch (const inertc::DeckError&) {
    // a deck error: the run below must say the same
  }
  inertc::AdjustmentRequest request;
  request.check_only = true;
  (void)run(text, request);
  if (!runs.adjust) return 0;
  request.check_only = false;
  if (!runs.shard) {
    (void)run(text, request);
  } else {
    inertc::AdjustmentRequest shard;
    shard.shards = kShardSlices;
    shard.shard = 1 + static_cast<int>(std::hash<std::string_view>{}(text) % kShardSlices);
    const std::string table = run(text, shard);
    // What --shard writes, --compare reads: a shard's table that does not read back is a merge
    // that fails after the cluster's hours.
    if (!table.empty()) {
      try {
        (void)inertc::merge_shard_tables({table}, 0);
      } catch (const std::exception& e) {
        contract_broken(std::string("a shard's table does not read back: ") + e.what());
      }
    }
  }
  if (runs.plan) {
    inertc::AdjustmentRequest plan;
    plan.plan = inertc::PlanRequest{kPlanSimulations, inertc::error_model_by_name("thesis"), 1};
    (void)run(text, plan);
  }
  return 0;
}
