// How often SEARCH finds a planted nine-letter truth, over many seeds rather than the ten of the
// regression test: simulated Arizona decks with the truth DCBFEADBC (noise 0.1 m, the deck's
// own *AS* DCA), SEARCH run on each, and the scheme found judged against the truth by
// f_tests_cannot_tell_apart at ALPHA and at ALPHA/9.
//
// Why two levels: the truth is tested against its common refinement with the scheme found, a
// refinement the search chose because the data pointed to it. Such a test is not a test at
// ALPHA. The bench therefore also measures, for each seed, whether the truth is rejected
// against at least one of its single-category refinements (the letters a search could keep
// finer): at ALPHA that happens in about half the seeds, at ALPHA/9 (Bonferroni over the nine
// categories) in about ALPHA of them. Arguments: first and last seed (default 1000 1099).
// Target: the truth or a scheme the F-tests at ALPHA cannot tell from it in 9 of 10 seeds.

#include <cstdio>
#include <string>

#include "inertc/adjustment/adjustment.hpp"
#include "inertc/program/program.hpp"
#include "inertc/simulator/simulator.hpp"
#include "inertc/study/allocation_search.hpp"

using namespace inertc;

int main(int argc, char** argv) {
  inertc::configure_process();  // as inertc itself runs (program.hpp)
  const std::uint64_t first = argc > 1 ? std::stoull(argv[1]) : 1000;
  const std::uint64_t last = argc > 2 ? std::stoull(argv[2]) : 1099;
  constexpr const char* kTruth = "DCBFEADBC";
  const SchemeCode truth = *SchemeCode::parse(kTruth);
  constexpr double kAlpha = 0.05;
  const double levels[2] = {kAlpha, kAlpha / 9.0};
  int found[2] = {0, 0}, truth_refined[2] = {0, 0}, exact = 0, seeds = 0;
  for (std::uint64_t seed = first; seed <= last; ++seed) {
    SimulationOptions o;
    o.seed = seed;
    o.noise = 0.1;
    o.truth_scheme = truth;
    o.truth_scheme_text = kTruth;
    o.deck_scheme = "DCA";
    const Deck deck = simulate(o).deck;
    const AdjustmentResult main = adjust(deck);
    if (!main.converged) {
      std::printf("seed %llu: the deck's adjustment did not converge\n",
                  static_cast<unsigned long long>(seed));
      return 1;
    }
    const AllocationScreen screen(
        deck, {main.values.data(), main.values.data() + main.unknowns.station_unknowns()});
    SearchRequest request;
    request.exact = 0;
    const AllocationSearch search = run_allocation_search(deck, screen, request);
    const SchemeCode best = search.ranking[*search.best].scheme;
    ++seeds;
    exact += best == truth ? 1 : 0;
    const ScreenedScheme t = screen.screen(truth);
    for (int k = 0; k < 2; ++k) {
      found[k] +=
          best == truth || f_tests_cannot_tell_apart(screen, deck.network, truth, best, levels[k])
              ? 1
              : 0;
      bool refined = false;
      for (int c = 0; c < kCategories && !refined; ++c)
        for (const ScreenedScheme& s : screen.screen_variants(truth, c))
          if (!s.singular && s.degrees_of_freedom < t.degrees_of_freedom &&
              f_test(s.vtpv, s.degrees_of_freedom, t.vtpv, t.degrees_of_freedom, levels[k])
                  .rejected)
            refined = true;
      truth_refined[k] += refined ? 1 : 0;
    }
  }
  std::printf("seeds %llu to %llu (%d): SEARCH returned the truth itself in %d\n",
              static_cast<unsigned long long>(first), static_cast<unsigned long long>(last), seeds,
              exact);
  for (int k = 0; k < 2; ++k)
    std::printf(
        "level %.4f: truth or indistinguishable in %d (%.0f %%); the truth rejected against "
        "one of its single-category refinements in %d (%.0f %%)\n",
        levels[k], found[k], 100.0 * found[k] / seeds, truth_refined[k],
        100.0 * truth_refined[k] / seeds);
  const bool ok = found[0] >= 0.9 * seeds;
  std::printf("%s\n", ok ? "target met" : "TARGET MISSED");
  return ok ? 0 : 1;
}
