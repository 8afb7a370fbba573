// The confidence set's rule (confidence_set.hpp) against the F-test of §3.3.1 and hand counts.

#include <catch2/catch.hpp>

#include "inertc/study/allocation_search.hpp"
#include "inertc/study/confidence_set.hpp"

using namespace inertc;

TEST_CASE("the rule's bound is the V'PV at which the F-test reaches its critical value",
          "[confidence-set]") {
  // Finest: V'PV 12, DF 12. A scheme of DF 20 (8 constraints) is rejected when
  // ((V - 12) / 8) / (12 / 12) > F(8, 12; 0.95) = 2.8486 (tables: 2.85), i.e. V > 34.789.
  const ConfidenceRule rule = ConfidenceRule::make(0.05, 12, 12.0, 1e-3, 100);
  CHECK(rule.bound[20] == Approx(12.0 + 8.0 * 2.8486).epsilon(1e-4));
  CHECK(rule.inside(20, 34.7));
  CHECK_FALSE(rule.inside(20, 34.9));
  CHECK(rule.inside(12, 1e9));  // the finest itself: no test
  using V = ConfidenceRule::Verdict;
  const double b = rule.bound[20];
  CHECK(rule.screened(20, b * (1 - 2e-3)) == V::Inside);
  CHECK(rule.screened(20, b * (1 - 0.5e-3)) == V::Undecided);
  CHECK(rule.screened(20, b * (1 + 0.5e-3)) == V::Undecided);
  CHECK(rule.screened(20, b * (1 + 2e-3)) == V::Outside);
  // The bound rises with the constraints: more of them are allowed more V'PV.
  for (int df = 14; df <= 100; ++df) CHECK(rule.bound[df] > rule.bound[df - 1]);
}

TEST_CASE("the screen's error allowed is a safety factor over the probes, with a floor",
          "[confidence-set]") {
  CHECK(allowed_screen_error({}) == kScreenErrorFloor);
  CHECK(allowed_screen_error({1e-9, 2e-5, 1e-6}) == Approx(kScreenErrorSafety * 2e-5));
}

TEST_CASE("letter counts and runs of members, by hand", "[confidence-set]") {
  // AAAAAAAAA (0), AAAAAAAAB (1), AAAAAAAAC (2), BAAAAAAAA (6^8 = 1679616).
  const std::vector<std::uint32_t> members{0, 1, 2, 1679616};
  const auto counts = letter_counts(members);
  CHECK(counts[0][0] == 3);
  CHECK(counts[0][1] == 1);
  CHECK(counts[8][0] == 2);
  CHECK(counts[8][1] == 1);
  CHECK(counts[8][2] == 1);
  CHECK(counts[4][0] == 4);
  const auto runs = index_runs(members);
  REQUIRE(runs.size() == 2);
  CHECK(runs[0] == std::pair<std::uint32_t, std::uint32_t>{0, 3});
  CHECK(runs[1] == std::pair<std::uint32_t, std::uint32_t>{1679616, 1});
  CHECK(nine_letter_code(scheme_at(1679616)) == "BAAAAAAAA");
}

TEST_CASE("parsimony: fewer parameters, then the smaller V'PV, exact where asked",
          "[confidence-set]") {
  SearchRow a, b;
  a.scheme = *SchemeCode::parse("BAAAAAAAA");
  b.scheme = *SchemeCode::parse("CAAAAAAAA");
  a.parameters = b.parameters = 10;
  a.vtpv = 5.0;
  b.vtpv = 6.0;
  CHECK(more_parsimonious(a, b, false));
  a.exact_vtpv = 7.0;
  b.exact_vtpv = 6.5;
  CHECK(more_parsimonious(b, a, true));
  b.parameters = 11;
  CHECK(more_parsimonious(a, b, true));
}
