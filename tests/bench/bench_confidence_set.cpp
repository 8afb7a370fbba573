// The allocation search's confidence set on simulated decks with planted nine-letter truths
// (a different truth per deck, at least three different letters, drawn from the seed; the
// simulator plants it, the search never sees it).
//
// 1. Calibration: on DECKS Arizona decks (default 200), how often the truth is in the set, as
//    EXHAUSTIVE decides membership (in_confidence_set: the screen, and a rigorous adjustment
//    near the bound). Target: (1 - ALPHA) +- 3 %.
// 2. SEARCH against the set: on SEEDS tutorial decks (default 100; the tutorial course, so that
//    EXHAUSTIVE over the 6^9 takes seconds, not a minute), whether SEARCH's best is in the set
//    (target: >= 90 of 100), whether it equals the set's preferred member (measured, reported),
//    and whether the preferred member is a member (always).
// Arguments: DECKS SEEDS [undisturbed|disturbed [FIRST_SEED]] (e.g. `bench_confidence_set 200 100`;
// 0 skips a part; `undisturbed`: the held stations at their true coordinates, the adjustment's
// model exact).

#include <cmath>
#include <cstdio>
#include <set>
#include <string>

#include "inertc/adjustment/adjustment.hpp"
#include "inertc/program/program.hpp"
#include "inertc/simulator/simulator.hpp"
#include "inertc/study/allocation_search.hpp"
#include "support/truth_decks.hpp"

using namespace inertc;

namespace {

using inertc::test::adjusted_stations;
using inertc::test::drawn_truth;
using inertc::test::simulated_course;

// `undisturbed`: the held stations at their true coordinates (SimulationOptions::
// disturb_control false), so that the adjustment's model is the simulation's exactly.
bool undisturbed = false;

}  // namespace

int main(int argc, char** argv) {
  inertc::configure_process();
  const int decks = argc > 1 ? std::stoi(argv[1]) : 200;
  const int seeds = argc > 2 ? std::stoi(argv[2]) : 100;
  undisturbed = argc > 3 && std::string(argv[3]) == "undisturbed";
  const std::uint64_t first_seed = argc > 4 ? std::stoull(argv[4]) : 20000;
  constexpr double kAlpha = 0.05;
  bool ok = true;
  if (decks > 0) {
    int inside = 0, done = 0, skipped = 0;
    for (std::uint64_t seed = first_seed; done < decks; ++seed) {
      const std::string truth = drawn_truth(seed);
      const Deck deck = simulated_course("arizona", seed, truth, "DCA", !undisturbed);
      const auto stations = adjusted_stations(deck);
      if (!stations) {
        ++skipped;
        continue;
      }
      const AllocationScreen screen(deck, *stations);
      const SchemeCode t = *SchemeCode::parse(truth);
      if (screen.screen(t).singular) {
        ++skipped;
        continue;
      }
      std::string failure;
      const auto rule = make_confidence_rule(deck, screen, kAlpha, 0, failure);
      if (!rule) {
        ++skipped;
        continue;
      }
      inside += in_confidence_set(deck, screen, *rule, t) ? 1 : 0;
      ++done;
    }
    const double share = static_cast<double>(inside) / done;
    const bool met = std::abs(share - (1.0 - kAlpha)) <= 0.03;
    std::printf(
        "calibration: the truth in the confidence set in %d of %d Arizona decks (%.1f %%; "
        "target %.0f +- 3 %%), %d decks skipped (truth singular or no adjustment)%s: %s\n",
        inside, done, 100.0 * share, 100.0 * (1.0 - kAlpha), skipped,
        undisturbed ? ", held stations undisturbed"
                    : ", held stations off their truth by their published errors",
        met ? "met" : "MISSED");
    ok = ok && met;
  }
  if (seeds > 0) {
    int in_set = 0, preferred = 0, preferred_member = 0, truth_in = 0, done = 0;
    double set_sizes = 0.0;
    for (std::uint64_t seed = 30000; done < seeds; ++seed) {
      const std::string truth = drawn_truth(seed);
      const Deck deck = simulated_course("tutorial", seed, truth, "BBB", !undisturbed);
      const auto stations = adjusted_stations(deck);
      if (!stations) continue;
      const AllocationScreen screen(deck, *stations);
      SearchRequest walk;
      walk.exact = 0;
      const AllocationSearch search = run_allocation_search(deck, screen, walk);
      SearchRequest all;
      all.mode = SearchMode::Exhaustive;
      all.exact = 0;
      const AllocationSearch exhaustive = run_allocation_search(deck, screen, all);
      if (!search.best || !exhaustive.confidence_set) continue;
      const ConfidenceSet& set = *exhaustive.confidence_set;
      const std::set<std::uint32_t> members(set.members.begin(), set.members.end());
      const SchemeCode best = search.ranking[*search.best].scheme;
      in_set += members.count(static_cast<std::uint32_t>(search_index(best))) ? 1 : 0;
      truth_in += members.count(static_cast<std::uint32_t>(search_index(*SchemeCode::parse(truth))))
                      ? 1
                      : 0;
      if (!set.parsimonious.empty()) {
        preferred += set.parsimonious.front().scheme == best ? 1 : 0;
        preferred_member +=
            members.count(static_cast<std::uint32_t>(search_index(set.parsimonious.front().scheme)))
                ? 1
                : 0;
      }
      set_sizes += static_cast<double>(set.count);
      ++done;
      std::printf("seed %llu truth %s: SEARCH %s, preferred %s, set %llu, truth %s\n",
                  static_cast<unsigned long long>(seed), truth.c_str(),
                  nine_letter_code(best).c_str(),
                  set.parsimonious.empty() ? "-" : set.parsimonious.front().code.c_str(),
                  static_cast<unsigned long long>(set.count),
                  members.count(static_cast<std::uint32_t>(search_index(*SchemeCode::parse(truth))))
                      ? "in"
                      : "out");
      std::fflush(stdout);
    }
    std::printf(
        "SEARCH on %d tutorial decks: its best in the confidence set in %d (target >= 90 %%), "
        "equal to the preferred member in %d (%.0f %%); the preferred a member in %d; the "
        "truth in the set in %d; mean set size %.0f\n",
        done, in_set, preferred, 100.0 * preferred / done, preferred_member, truth_in,
        set_sizes / done);
    ok = ok && in_set >= 0.9 * done && preferred_member == done;
  }
  std::printf("%s\n", ok ? "targets met" : "TARGET MISSED");
  return ok ? 0 : 1;
}
