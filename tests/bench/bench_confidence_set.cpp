// The allocation search's confidence set on simulated decks with planted nine-letter truths
// (a different truth per deck, at least three different letters, drawn from the seed; the
// simulator plants it, the search never sees it).
//
// 1. Calibration: on DECKS Arizona decks (default 1000), how often the truth is in the set
//    (in_confidence_set: by the truth's rigorous adjustment, as EXHAUSTIVE decides it where its
//    widened allowance covers the screen's error). Target: (1 - ALPHA) +- 3 %. Beside it, how
//    often the screen with the probes' allowance alone (EXHAUSTIVE's first screening: screened
//    V'PV, rigorous only within the allowance of the bound) disagrees with that exact test.
// 2. SEARCH against the set: on SEEDS tutorial decks (default 100; the tutorial course, so that
//    EXHAUSTIVE over the 6^9 takes seconds, not a minute), whether SEARCH's best is in the set
//    (target: >= 90 of 100), whether it equals the set's preferred member (measured, reported),
//    and whether the preferred member is a member (always).
// Why 1000 and not the 200 the criterion allows: at 200 decks a set that holds the truth with
// probability exactly 0.95 still falls outside 95 +- 3 % with probability 0.033 (binomial: 3 or
// fewer, or 17 or more, misses), so the bench would print MISSED about once in 30 runs of a
// correct program; at 1000 that is 2e-5. (The first 200 decks from seed 20000 give 183, 91.5 %,
// such a case: P(17 or more) = 0.024.)
// Arguments: DECKS SEEDS [undisturbed|disturbed [FIRST_SEED]] (e.g. `bench_confidence_set 200 100`;
// 0 skips a part; `undisturbed`: the held stations at their true coordinates, the adjustment's
// model exact).

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "inertc/adjustment/adjustment.hpp"
#include "inertc/program/program.hpp"
#include "inertc/simulator/simulator.hpp"
#include "inertc/solve/ordering.hpp"
#include "inertc/study/allocation_search.hpp"
#include "inertc/study/study.hpp"
#include "support/truth_decks.hpp"

using namespace inertc;

namespace {

using inertc::test::adjusted_stations;
using inertc::test::drawn_truth;
using inertc::test::simulated_course;

// `undisturbed`: the held stations at their true coordinates (SimulationOptions::
// disturb_control false), so that the adjustment's model is the simulation's exactly.
bool undisturbed = false;

constexpr double kLevels[3] = {0.01, 0.05, 0.10};

// The Wilson score interval (95 %) of a binomial proportion k / n.
std::pair<double, double> wilson(int k, int n) {
  const double z = 1.959964, p = static_cast<double>(k) / n;
  const double centre = (p + z * z / (2.0 * n)) / (1.0 + z * z / n);
  const double half = z * std::sqrt(p * (1.0 - p) / n + z * z / (4.0 * n * n)) / (1.0 + z * z / n);
  return {centre - half, centre + half};
}

// The Kolmogorov-Smirnov distance of a sample from the uniform distribution on [0, 1]: under
// H0 the F-test's distribution function value at its statistic is uniform.
double ks_uniform(std::vector<double> u) {
  std::sort(u.begin(), u.end());
  double d = 0.0;
  const double n = static_cast<double>(u.size());
  for (std::size_t i = 0; i < u.size(); ++i)
    d = std::max({d, (static_cast<double>(i) + 1.0) / n - u[i], u[i] - static_cast<double>(i) / n});
  return d;
}

}  // namespace

int main(int argc, char** argv) {
  inertc::configure_process();
  const int decks = argc > 1 ? std::stoi(argv[1]) : 1000;
  const int seeds = argc > 2 ? std::stoi(argv[2]) : 100;
  undisturbed = argc > 3 && std::string(argv[3]) == "undisturbed";
  const std::uint64_t first_seed = argc > 4 ? std::stoull(argv[4]) : 20000;
  constexpr double kAlpha = 0.05;
  bool ok = true;
  if (decks > 0) {
    int inside = 0, done = 0, skipped = 0;
    // The truth's own F-test against AAAAAAAAA by the rigorous adjustments of both (the
    // finest's is the rule's), independent of the screen: it tells a miss that is the F-test's
    // own false alarm (exactly rejected) from one the screen makes (not rejected exactly).
    int exact_rejected = 0, exact_failed = 0, screen_out = 0, screen_in = 0;
    std::vector<double> probabilities;  // F(DF - DF1, DF1) distribution function at F
    int levels[3] = {0, 0, 0};          // exactly rejected at 0.01, 0.05, 0.10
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
      const ScreenedScheme s = screen.screen(t);
      if (s.singular) {
        ++skipped;
        continue;
      }
      std::string failure;
      const auto rule = make_confidence_rule(deck, screen, kAlpha, 0, failure);
      if (!rule) {
        ++skipped;
        continue;
      }
      const bool in = in_confidence_set(deck, screen, *rule, t);
      inside += in ? 1 : 0;
      ++done;
      // As the search re-adjusts a scheme (readjust in allocation_search.cpp).
      const AdjustmentResult exact =
          adjust(scheme_deck(deck, t), {.ordering = ordering_for(OrderingMethod::Amd),
                                        .observation_statistics = false,
                                        .ordering_figures = false});
      if (!exact.converged) {
        ++exact_failed;
        std::printf("seed %llu truth %s: %s, its rigorous adjustment failed\n",
                    static_cast<unsigned long long>(seed), truth.c_str(), in ? "in" : "OUT");
        continue;
      }
      const FTest f = *rule->test(s.degrees_of_freedom, exact.vtpv);
      probabilities.push_back(f.probability);
      for (int l = 0; l < 3; ++l) levels[l] += f.probability > 1.0 - kLevels[l] ? 1 : 0;
      exact_rejected += f.rejected ? 1 : 0;
      const ConfidenceRule::Verdict verdict = rule->screened(s.degrees_of_freedom, s.vtpv);
      const bool by_screen = verdict == ConfidenceRule::Verdict::Undecided
                                 ? !f.rejected
                                 : verdict == ConfidenceRule::Verdict::Inside;
      if (by_screen == f.rejected) (by_screen ? screen_in : screen_out) += 1;
      if (!in || f.rejected)
        std::printf(
            "seed %llu truth %s: %s the set; DF %d - %d, V'PV screened %.6g exact %.6g, bound "
            "%.6g (screen error %.3g, real %.3g), exact F %.4f, critical %.4f: %s\n",
            static_cast<unsigned long long>(seed), truth.c_str(), in ? "in" : "OUT of",
            s.degrees_of_freedom, rule->finest_df, s.vtpv, exact.vtpv,
            rule->bound[static_cast<std::size_t>(s.degrees_of_freedom)], rule->screen_error,
            std::abs(s.vtpv - exact.vtpv) / exact.vtpv, f.statistic, f.critical,
            by_screen == in ? "the screen agrees" : "the screen alone DISAGREES");
      std::fflush(stdout);
    }
    const double share = static_cast<double>(inside) / done;
    const bool met = std::abs(share - (1.0 - kAlpha)) <= 0.03;
    const auto [low, high] = wilson(done - inside, done);
    std::printf(
        "calibration: the truth in the confidence set in %d of %d Arizona decks (%.1f %%; "
        "target %.0f +- 3 %%; outside %.1f %%, 95 %% interval %.1f-%.1f %%), %d decks skipped "
        "(truth singular or no adjustment)%s: %s\n",
        inside, done, 100.0 * share, 100.0 * (1.0 - kAlpha), 100.0 * (done - inside) / done,
        100.0 * low, 100.0 * high, skipped,
        undisturbed ? ", held stations undisturbed"
                    : ", held stations off their truth by their published errors",
        met ? "met" : "MISSED");
    const int n = static_cast<int>(probabilities.size());
    std::printf(
        "the truth's exact F-test against AAAAAAAAA (rigorous adjustments of both) on %d decks "
        "(%d failed): rejected in %d (%.1f %%) at %.2f; the screen with the probes' allowance "
        "disagrees with it in %d (out though not rejected) and %d (in though rejected)\n",
        n, exact_failed, exact_rejected, 100.0 * exact_rejected / n, kAlpha, screen_out, screen_in);
    std::printf(
        "its rejection fractions at 0.01 / 0.05 / 0.10: %.3f / %.3f / %.3f; Kolmogorov-Smirnov "
        "distance of F's distribution function values from uniform (F(DF - DF1, DF1) exact): "
        "%.3f (5 %% critical value %.3f)\n",
        static_cast<double>(levels[0]) / n, static_cast<double>(levels[1]) / n,
        static_cast<double>(levels[2]) / n, ks_uniform(probabilities), 1.358 / std::sqrt(n));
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
