// The shipped deck data/arizona-thesis.dat (inertc-sim --errors thesis, seed 1981) against the
// thesis' findings in pattern (data/README.md, "The thesis error model"): Appendix 1's
// variances, the chi-square verdicts, Appendix 2's group-1 signature and Table 3's shifts.
// tests/bench/thesis_calibration.py checks the same targets on further seeds.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <map>
#include <string>

#include "inertc/deck/deck_reader.hpp"
#include "inertc/results/run_results.hpp"
#include "support/run_process.hpp"
#include "support/thesis_tables.hpp"

using inertc::test::read_file;

TEST_CASE("The thesis error model reproduces the pattern of Appendices 1-2 and Table 3",
          "[simulator][thesis]") {
  const std::string text = read_file(std::string(INERTC_DATA_DIR) + "/arizona-thesis.dat");
  const inertc::Deck deck = inertc::read_deck(std::string_view(text));
  const inertc::RunResults results = inertc::compute_results(deck);
  REQUIRE(results.study.has_value());
  const inertc::Study& study = *results.study;
  std::map<std::string, std::size_t> row_of;
  for (std::size_t i = 0; i < study.rows.size(); ++i) row_of[study.rows[i].code] = i;

  // Appendix 1: log variances correlate, every scheme rejected by chi-square.
  std::vector<double> ours, thesis;
  int rejected = 0;
  std::vector<std::size_t> appendix_rows;
  for (const auto& a : inertc::test::read_appendix1()) {
    REQUIRE(row_of.count(a.code) == 1);
    const inertc::StudyRow& r = study.rows[row_of[a.code]];
    REQUIRE_FALSE(r.failed);
    ours.push_back(std::log(*r.variance_of_unit_weight));
    thesis.push_back(std::log(a.variance));
    rejected += r.chi_square->accepted ? 0 : 1;
    appendix_rows.push_back(row_of[a.code]);
  }
  const auto mean = [](const std::vector<double>& v) {
    double m = 0.0;
    for (double x : v) m += x;
    return m / static_cast<double>(v.size());
  };
  const double mo = mean(ours), mt = mean(thesis);
  double sxy = 0.0, sxx = 0.0, syy = 0.0;
  for (std::size_t i = 0; i < ours.size(); ++i) {
    sxy += (ours[i] - mo) * (thesis[i] - mt);
    sxx += (ours[i] - mo) * (ours[i] - mo);
    syy += (thesis[i] - mt) * (thesis[i] - mt);
  }
  CHECK(sxy / std::sqrt(sxx * syy) >= 0.95);
  CHECK(rejected == 96);

  // Appendix 2, group 1, column -AA: a scale that differs by direction.
  std::map<std::pair<std::string, std::string>, double> probability;
  for (const auto& c : study.comparisons)
    probability[{study.rows[c.fine].code, study.rows[c.coarse].code}] = c.test.probability;
  CHECK(probability.at({"AAA", "BAA"}) >= 0.9);
  CHECK(probability.at({"AAA", "DAA"}) >= 0.9);
  CHECK(probability.at({"AAA", "CAA"}) < 0.5);
  CHECK(probability.at({"BAA", "DAA"}) < 0.5);

  // Table 3: the 15 best minimum ratios from shifts, their shifts beyond 3 sigma-hat, the
  // best within the thesis' range.
  std::sort(appendix_rows.begin(), appendix_rows.end(), [&](std::size_t a, std::size_t b) {
    return study.rows[a].min_shift->ratio.denominator > study.rows[b].min_shift->ratio.denominator;
  });
  int beyond = 0;
  for (std::size_t k = 0; k < 15; ++k) {
    const auto& m = *study.rows[appendix_rows[k]].min_shift;
    beyond += std::abs(m.shift) > m.three_sigma ? 1 : 0;
  }
  CHECK(beyond >= 13);
  const double best = study.rows[appendix_rows.front()].min_shift->ratio.denominator;
  CHECK(best >= 10070.0);
  CHECK(best <= 28258.0);
}
