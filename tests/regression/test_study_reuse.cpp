// The reuse between the schemes of a study (study_context.hpp): what the schemes share must
// not change the study's rows beyond rounding. The reference is the
// study without reuse, each scheme ordered on its own as adjust(deck) orders it.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "inertc/deck/deck_reader.hpp"
#include "inertc/simulator/simulator.hpp"
#include "inertc/solve/profile_ordering.hpp"
#include "inertc/study/study.hpp"
#include "inertc/study/study_context.hpp"
#include "support/run_process.hpp"
#include "support/truth_decks.hpp"

namespace {

using inertc::test::arizona_study_deck;

bool close(double a, double b, double relative) {
  return std::abs(a - b) <= relative * std::max(std::abs(a), std::abs(b));
}

void check_same_rows(const inertc::Deck& deck) {
  const inertc::Study alone = inertc::run_study(deck, 0, inertc::SchemeReuse::None);
  const inertc::Study shared = inertc::run_study(deck, 0, inertc::SchemeReuse::Shared);
  REQUIRE(alone.rows.size() == deck.study.size());
  REQUIRE(shared.rows.size() == alone.rows.size());
  for (std::size_t i = 0; i < alone.rows.size(); ++i) {
    const inertc::StudyRow& a = alone.rows[i];
    const inertc::StudyRow& s = shared.rows[i];
    INFO(a.code << ": " << a.failure << " / " << s.failure);
    REQUIRE(a.failed == s.failed);
    if (a.failed) continue;
    CHECK(a.degrees_of_freedom == s.degrees_of_freedom);
    // The shared path factors with AMD, the other with the deck's ORDER=: the project holds
    // results of different orderings to 1e-9 relative.
    CHECK(close(a.vtpv, s.vtpv, 1e-9));
    REQUIRE(a.min_shift.has_value() == s.min_shift.has_value());
    if (!a.min_shift) continue;
    CHECK(a.min_shift->line == s.min_shift->line);
    CHECK(close(a.min_shift->ratio.denominator, s.min_shift->ratio.denominator, 1e-9));
    CHECK(close(a.min_shift->three_sigma, s.min_shift->three_sigma, 1e-9));
  }
  REQUIRE(alone.comparisons.size() == shared.comparisons.size());
  for (std::size_t k = 0; k < alone.comparisons.size(); ++k) {
    CHECK(alone.comparisons[k].fine == shared.comparisons[k].fine);
    CHECK(alone.comparisons[k].coarse == shared.comparisons[k].coarse);
  }
  REQUIRE(alone.tables.size() == shared.tables.size());
  for (std::size_t t = 0; t < alone.tables.size(); ++t)
    for (std::size_t r = 0; r < alone.tables[t].cells.size(); ++r)
      for (std::size_t c = 0; c < alone.tables[t].cells[r].size(); ++c)
        CHECK(alone.tables[t].cells[r][c].status == shared.tables[t].cells[r][c].status);
  REQUIRE(alone.preferred.scheme.has_value() == shared.preferred.scheme.has_value());
  if (alone.preferred.scheme) CHECK(*alone.preferred.scheme == *shared.preferred.scheme);
}

}  // namespace

TEST_CASE("Arizona study (ALL96): the same rows with and without reuse", "[study][reuse]") {
  const inertc::Deck deck = arizona_study_deck();
  REQUIRE(deck.study.size() == 96);
  check_same_rows(deck);
}

TEST_CASE("Reuse with RCM and with categories off (no cross-coordinate terms)", "[study][reuse]") {
  inertc::Deck deck = arizona_study_deck();
  deck.options.ordering = inertc::OrderingMethod::ReverseCuthillMcKee;
  deck.study.clear();
  for (const char* code : {"DCA", "AAA", "D-CA-AA-A", "D-C---A--", "DDDDDDDDD", "FFF"})
    deck.study.push_back(*inertc::SchemeCode::parse(code));
  check_same_rows(deck);
}

TEST_CASE("Simulated grid deck: the same rows with and without reuse", "[study][reuse][sim]") {
  inertc::SimulationOptions options;
  options.course = "grid";
  options.grid_lines = 8;
  options.seed = 7;
  options.deck_scheme = "DCA";
  inertc::Deck deck = inertc::simulate(options).deck;
  for (const char* code : {"AAA", "DCA", "BDB", "CCE", "FFF", "EFA"})
    deck.study.push_back(*inertc::SchemeCode::parse(code));
  check_same_rows(deck);
}
