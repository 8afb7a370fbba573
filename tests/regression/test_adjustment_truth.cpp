// The adjustment against the simulated truth: parameters and station
// coordinates recovered within their standard deviations, the chi-square test accepting in
// about 1 - ALPHA of the decks, redundancies summing to DF, convergence, and independence of
// the ordering. The truth comes from the simulator, never from the adjustment.

#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "inertc/adjustment/adjustment.hpp"
#include "support/truth_decks.hpp"

using namespace inertc;
using namespace inertc::test;

namespace {

// Ten truth schemes of different shapes (per leg, run, direction per day, day, direction,
// all days, and mixtures), two seeds each, free and calibration: 40 independent decks.
const std::vector<std::string> kSchemes{"DCA", "AAA", "DDD", "BCA", "CCC",
                                        "BBB", "EEE", "DFA", "ADC", "FFF"};

std::vector<TruthDeck> simulated_decks() {
  std::vector<TruthDeck> decks;
  std::uint64_t seed = 1;
  for (const HeldMode held : {HeldMode::Free, HeldMode::All})
    for (const std::string& scheme : kSchemes)
      for (int k = 0; k < 2; ++k) decks.push_back(simulated_deck(scheme, seed++, held));
  return decks;
}

struct Adjusted {
  TruthDeck deck;
  AdjustmentResult result;
};

// The shipped decks and the 40 simulated ones, adjusted once for all the test cases.
const std::vector<Adjusted>& adjusted_decks() {
  static const std::vector<Adjusted> decks = [] {
    std::vector<Adjusted> out;
    std::vector<TruthDeck> inputs{shipped_deck("arizona"), shipped_deck("arizona-calibration")};
    for (TruthDeck& d : simulated_decks()) inputs.push_back(std::move(d));
    for (TruthDeck& d : inputs) {
      AdjustmentResult result = adjust(d.deck);
      out.push_back({std::move(d), std::move(result)});
    }
    return out;
  }();
  return decks;
}

double redundancy_sum(const AdjustmentResult& result) {
  double sum = 0.0;
  for (const ObservationResult& r : result.residuals) sum += r.redundancy;
  return sum;
}

Deck with_scheme(Deck deck, const std::string& code) {
  deck.scheme = *SchemeCode::parse(code);
  deck.scheme_text = code;
  deck.allocation = allocate(deck.scheme, deck.network);
  return deck;
}

}  // namespace

TEST_CASE("the true scheme recovers the simulated parameters within their sds", "[truth]") {
  RatioSummary all;
  for (const Adjusted& a : adjusted_decks()) {
    INFO(a.deck.label);
    REQUIRE(a.result.converged);
    const std::vector<double> ratios = parameter_ratios(a.result, a.deck.truth);
    REQUIRE(ratios.size() == static_cast<std::size_t>(a.result.unknowns.parameter_unknowns()));
    RatioSummary deck;
    deck.add(ratios);
    INFO("parameters " << deck.count << ", RMS " << deck.rms() << ", largest " << deck.largest);
    // Normal deviates: |z| > 4.5 has probability 6.8e-6, about 0.05 expected in ~7000.
    CHECK(deck.largest < 4.5);
    all.add(ratios);
  }
  // Pooled over the decks: within one deck the ratios are correlated (the estimates share
  // observations), so the RMS of a single deck scatters far more than 1/sqrt(2n).
  INFO("all decks: " << all.count << " parameters, RMS " << all.rms());
  CHECK(all.rms() > 0.8);
  CHECK(all.rms() < 1.2);
}

TEST_CASE("the adjusted coordinates of the free stations match the truth", "[truth]") {
  RatioSummary all;
  for (const Adjusted& a : adjusted_decks()) {
    const std::vector<double> ratios = station_ratios(a.deck.deck, a.result, a.deck.truth);
    if (ratios.empty()) continue;  // calibration: every station held
    INFO(a.deck.label);
    RatioSummary deck;
    deck.add(ratios);
    CHECK(deck.largest < 4.5);
    all.add(ratios);
  }
  INFO("free decks: " << all.count << " coordinates, RMS " << all.rms());
  CHECK(all.count == 21 * 19 * 3);  // 21 free decks, 19 stations not held
  CHECK(all.rms() > 0.8);
  CHECK(all.rms() < 1.2);
}

TEST_CASE("the chi-square test accepts in about 1 - ALPHA of the decks", "[truth]") {
  // The 40 simulated decks are independent (the shipped ones share one seed, left out here).
  // With H0 true, rejections ~ Binomial(40, 0.05): mean 2, P(more than 5) = 0.014.
  int rejected = 0, decks = 0;
  double variance_sum = 0.0;
  for (std::size_t i = 2; i < adjusted_decks().size(); ++i) {
    const AdjustmentResult& r = adjusted_decks()[i].result;
    REQUIRE(r.chi_square);
    CHECK(r.chi_square->alpha == 0.05);
    ++decks;
    if (!r.chi_square->accepted) ++rejected;
    variance_sum += *r.variance_of_unit_weight;
  }
  INFO(rejected << " of " << decks << " rejected, mean variance of unit weight "
                << variance_sum / decks);
  CHECK(decks == 40);
  CHECK(rejected <= 5);
  // Each variance of unit weight has sd sqrt(2/DF) < 0.046 (DF >= 954); the mean of 40, 0.0073.
  CHECK(std::abs(variance_sum / decks - 1.0) < 4 * 0.046 / std::sqrt(40.0));
  for (std::size_t i = 0; i < 2; ++i) {
    INFO(adjusted_decks()[i].deck.label);
    CHECK(adjusted_decks()[i].result.chi_square->accepted);
  }
}

TEST_CASE("a scheme coarser than the truth inflates the variance and is rejected", "[truth]") {
  // Truth DCA: scale per day, misalignment per direction per day, drift per leg. FFF and DFF
  // leave one drift set for all 36 legs (DCF: the drift alone coarser), which the spread
  // of the true drifts (sigma-hat of §6.1.1: 1-4 m over an 80-minute leg, against 0.1 m of
  // noise) cannot fit.
  std::vector<TruthDeck> decks{shipped_deck("arizona"), shipped_deck("arizona-calibration"),
                               simulated_deck("DCA", 77, HeldMode::Free)};
  for (const TruthDeck& d : decks)
    for (const char* coarse : {"FFF", "DFF", "DCF"}) {
      const AdjustmentResult r = adjust(with_scheme(d.deck, coarse));
      INFO(d.label << " adjusted as " << coarse << ": variance of unit weight "
                   << *r.variance_of_unit_weight);
      // sd of a variance of unit weight under H0: sqrt(2 / DF) < 0.046; 2 is > 20 sd away.
      CHECK(*r.variance_of_unit_weight > 2.0);
      REQUIRE(r.chi_square);
      CHECK_FALSE(r.chi_square->accepted);
      CHECK(r.chi_square->statistic > r.chi_square->upper);
    }
}

TEST_CASE("residual redundancy numbers sum to DF", "[truth]") {
  for (const Adjusted& a : adjusted_decks()) {
    INFO(a.deck.label);
    CHECK(std::abs(redundancy_sum(a.result) - a.result.degrees_of_freedom) < 1e-6);
    for (const ObservationResult& r : a.result.residuals) {
      CHECK(r.redundancy > -1e-9);
      CHECK(r.redundancy < 1.0 + 1e-9);
    }
  }
}

TEST_CASE("the Arizona free and calibration decks converge in a few iterations", "[truth]") {
  for (std::size_t i = 0; i < 2; ++i) {
    const Adjusted& a = adjusted_decks()[i];
    INFO(a.deck.label << ": " << a.result.iterations.size() << " iterations");
    CHECK(a.result.converged);
    CHECK(a.result.iterations.size() <= 3);
    CHECK(a.result.iterations.back().largest_correction < a.deck.deck.options.converge);
  }
}

TEST_CASE("the Arizona adjustment does not depend on the ordering", "[truth]") {
  const TruthDeck d = shipped_deck("arizona");
  const AdjustmentResult amd = adjust(d.deck, {.ordering = cholmod_amd_ordering()});
  const AdjustmentResult natural = adjust(d.deck, {.ordering = natural_ordering()});
  const AdjustmentResult banker =
      adjust(d.deck, {.ordering = ordering_for(OrderingMethod::Banker)});
  const AdjustmentResult rcm =
      adjust(d.deck, {.ordering = ordering_for(OrderingMethod::ReverseCuthillMcKee)});
  for (const AdjustmentResult* other : {&natural, &banker, &rcm}) {
    INFO("AMD against " << other->ordering_report.method);
    REQUIRE(other->converged);
    CHECK(other->iterations.size() == amd.iterations.size());
    CHECK(std::abs(other->vtpv - amd.vtpv) <= 1e-9 * amd.vtpv);
    for (int k = 0; k < amd.unknown_count(); ++k) {
      // The corrections X = Xa - X0 agree to 1e-9 of their size or of the unknown's sd.
      const double x = amd.values[k] - amd.initial[k];
      const double y = other->values[k] - other->initial[k];
      CHECK(std::abs(x - y) <= 1e-9 * std::max(std::abs(x), amd.standard_deviations[k]));
      CHECK(std::abs(other->standard_deviations[k] - amd.standard_deviations[k]) <=
            1e-9 * amd.standard_deviations[k]);
    }
  }
}
