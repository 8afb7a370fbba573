// The study's analysis on hand-made tables: nesting by letters (Figure 2), reading tables of
// prior results, the F-tests and the rule that picks the preferred allocation.
#include <catch2/catch.hpp>
#include <set>
#include <string>
#include <vector>

#include "inertc/report/format.hpp"
#include "inertc/report/listing_study.hpp"
#include "inertc/study/prior_results.hpp"
#include "inertc/study/study.hpp"

using inertc::SchemeCode;

namespace {

SchemeCode code(const char* text) {
  return *SchemeCode::parse(text);
}

}  // namespace

TEST_CASE("letters_nest: the twelve arrows of Figure 2 and the six identities", "[study]") {
  const std::string letters = "ABCDEF";
  const std::set<std::string> arrows{"AB", "AC", "AD", "AE", "AF", "BD",
                                     "BF", "CD", "CE", "CF", "DF", "EF"};
  int nested = 0;
  for (char fine : letters)
    for (char coarse : letters) {
      const std::string f(3, fine);
      const std::string c(3, coarse);
      const bool expected = fine == coarse || arrows.count(std::string{fine, coarse}) == 1;
      CHECK(inertc::letters_nest(code(c.c_str()), code(f.c_str())) == expected);
      nested += expected;
    }
  CHECK(nested == 18);
  // Category by category: one category not nested spoils the pair.
  CHECK(inertc::letters_nest(code("DCA"), code("AAA")));
  CHECK_FALSE(inertc::letters_nest(code("DBA"), code("ACA")));  // C -> B is no arrow
  // A category left out of the coarse scheme is constrained to zero; not the other way round.
  CHECK(inertc::letters_nest(code("A-AA-AAAA"), code("AAAAAAAAA")));
  CHECK_FALSE(inertc::letters_nest(code("AAAAAAAAA"), code("A-AA-AAAA")));
}

TEST_CASE("read_prior_results: the accepted layouts", "[study]") {
  const auto rows = inertc::read_prior_results(
      "# a comment\n"
      "  1 AAA 954 3.09   # Appendix 1 layout, with the adjustment number\n"
      "\n"
      "BAA 990 3.18\n"
      "DCADCACCA 1080 1234.5 1.14\n");
  REQUIRE(rows.size() == 3);
  CHECK(rows[0].code == "AAA");
  CHECK(rows[0].degrees_of_freedom == 954);
  CHECK(rows[0].vtpv == Approx(954 * 3.09));  // V'PV = DF x variance
  CHECK(rows[1].code == "BAA");
  CHECK(rows[2].code == "DCA");   // a nine-letter group code is printed with three
  CHECK(rows[2].vtpv == 1234.5);  // the V'PV column wins over DF x variance
  CHECK(*rows[2].variance_of_unit_weight == 1.14);
}

TEST_CASE("read_prior_results: errors name the line and the column", "[study]") {
  const auto error_of = [](const std::string& text) {
    try {
      (void)inertc::read_prior_results(text);
    } catch (const inertc::PriorResultsError& e) {
      return std::pair{e.line(), e.column()};
    }
    return std::pair{0, 0};
  };
  CHECK(error_of("AAA 954 3.09\nXYZ 990 3.18\n") == std::pair{2, 1});
  CHECK(error_of("AAA 954 3.09\n  BAA 99x 3.18\n") == std::pair{2, 7});
  CHECK(error_of("AAA 954 three\n") == std::pair{1, 9});
  CHECK(error_of("AAA 954\n") == std::pair{1, 1});
  CHECK(error_of("AAA 954 3.09\nAAA 954 3.09\n") == std::pair{2, 1});
  CHECK(error_of("AAA 0 3.09\n") == std::pair{1, 5});
}

TEST_CASE("compare_prior_results: F statistic and probability by hand", "[study]") {
  // AAA: DF 100, V'PV 100; DAA: DF 110, V'PV 115.
  // F = ((115 - 100) / 10) / (100 / 100) = 1.5 with (10, 100) degrees of freedom; the F(10, 100)
  // distribution function at 1.5 is 0.8496.
  auto study = inertc::compare_prior_results(
      inertc::read_prior_results("AAA 100 100 1.0\nDAA 110 115 1.045\n"), 0.05);
  REQUIRE(study.comparisons.size() == 1);
  const auto& k = study.comparisons.front();
  CHECK(study.rows[k.fine].code == "AAA");
  CHECK(study.rows[k.coarse].code == "DAA");
  CHECK(k.test.statistic == Approx(1.5));
  CHECK(k.test.df_numerator == 10);
  CHECK(k.test.probability == Approx(0.8496).margin(0.0005));
  CHECK_FALSE(k.test.rejected);
  // The cell of Appendix 2 table 1, row "A-- : D--", column "-AA".
  const auto& cell = study.tables[0].cells[2][0];
  CHECK(cell.status == inertc::FTestCell::Status::Tested);
  CHECK(cell.fine == "AAA");
  CHECK(cell.coarse == "DAA");
  CHECK(study.tables[0].cells[0][0].status == inertc::FTestCell::Status::Missing);
}

TEST_CASE("choose_preferred: the rule on a hand-made table", "[study]") {
  // F-tests against AAA (DF 1000, V'PV 1000, so V'PV1/DF1 = 1), 95% points of F from tables:
  //   DAA DF 1050 V'PV 1055: F = (55/50)/1 = 1.10 < F(50, 1000) = 1.36: acceptable
  //   FAA DF 1060 V'PV 1200: F = (200/60)/1 = 3.33 > F(60, 1000) = 1.33: rejected
  //   so group 1 goes to DAA. Group 2 from DAA:
  //   DCA DF 1100 V'PV 1110: F = (110/100)/1 = 1.10 < F(100, 1000) = 1.26: acceptable
  //   DDA DF 1120 V'PV 1140: F = (140/120)/1 = 1.17 < F(120, 1000) = 1.24, and against the
  //       finer acceptable DCA F = (30/20)/(1110/1100) = 1.49 < F(20, 1100) = 1.58: acceptable,
  //       and coarser than DCA. Group 3 from DDA:
  //   DDB DF 1150 V'PV 1400: F = (400/150)/1 = 2.67 > F(150, 1000) = 1.22: rejected.
  const char* table =
      "AAA 1000 1000 1\n"
      "DAA 1050 1055 1\n"
      "FAA 1060 1200 1\n"
      "DCA 1100 1110 1\n"
      "DDA 1120 1140 1\n"
      "DDB 1150 1400 1\n";
  auto study = inertc::compare_prior_results(inertc::read_prior_results(table), 0.05);
  REQUIRE(study.preferred.scheme);
  CHECK(study.rows[*study.preferred.scheme].code == "DDA");

  // DCA V'PV 1105: F = 1.05 against AAA, acceptable; DDA V'PV 1145: against AAA F = 1.21 <
  // 1.24, but against DCA F = (40/20)/(1105/1100) = 1.99 > 1.58: significantly worse.
  const char* second =
      "AAA 1000 1000 1\n"
      "DAA 1050 1055 1\n"
      "DCA 1100 1105 1\n"
      "DDA 1120 1145 1\n";
  study = inertc::compare_prior_results(inertc::read_prior_results(second), 0.05);
  REQUIRE(study.preferred.scheme);
  CHECK(study.rows[*study.preferred.scheme].code == "DCA");
  // DCA against DDA is rejected, so DDA is not among the indistinguishable; AAA and DAA are.
  std::vector<std::string> indistinguishable;
  for (std::size_t i : study.preferred.indistinguishable)
    indistinguishable.push_back(study.rows[i].code);
  CHECK(indistinguishable == std::vector<std::string>{"AAA", "DAA"});
  CHECK(inertc::preference_reasons(study.preferred, study.rows, study.comparisons, study.alpha)
            .back()
            .find("Preferred: DCA") != std::string::npos);
}

TEST_CASE("choose_preferred: the decision as data, its reasons apart", "[study]") {
  // The second table above: DAA in group 1; DCA in group 2, DDA rejected against DCA.
  const auto rows = inertc::read_prior_results(
      "AAA 1000 1000 1\n"
      "DAA 1050 1055 1\n"
      "DCA 1100 1105 1\n"
      "DDA 1120 1145 1\n");
  const auto study = inertc::compare_prior_results(rows, 0.05);
  const inertc::Preference& p = study.preferred;
  REQUIRE(p.finest == 0u);
  REQUIRE(p.steps.size() == 3);
  const auto code = [&study](std::size_t i) { return study.rows[i].code; };
  const auto& comparisons = study.comparisons;
  CHECK(code(p.steps[0].from) == "AAA");
  CHECK(code(p.steps[0].to) == "DAA");
  REQUIRE(p.steps[0].accepted);
  CHECK(code(comparisons[*p.steps[0].accepted].fine) == "AAA");
  CHECK(p.steps[0].rejected.empty());
  CHECK(code(p.steps[1].to) == "DCA");
  REQUIRE(p.steps[1].rejected.size() == 1);
  CHECK(code(p.steps[1].rejected[0].scheme) == "DDA");
  CHECK(code(comparisons[p.steps[1].rejected[0].comparison].fine) == "DCA");
  CHECK_FALSE(p.steps[2].accepted);  // no coarsening of group 3 in the table
  CHECK(p.steps[2].to == p.steps[2].from);

  // A group without a candidate has no sentence: start, groups 1 and 2, the preferred.
  const auto reasons = inertc::preference_reasons(p, study.rows, comparisons, study.alpha);
  REQUIRE(reasons.size() == 4);
  CHECK(reasons[0] ==
        "Start from the finest scheme, AAA (DF 1000); each coarser candidate is tested against "
        "it.");
  CHECK(reasons[2].rfind("Group 2 from DAA: DCA is not significantly worse than AAA", 0) == 0);
  CHECK(reasons[2].find("; significantly worse: DDA (") != std::string::npos);
  CHECK(reasons[2].find(" against DCA)") != std::string::npos);

  // Every scheme failed: no finest, no steps, one sentence.
  auto failed = rows;
  for (auto& r : failed) r.failed = true;
  const inertc::Preference none = inertc::choose_preferred(failed, {});
  CHECK_FALSE(none.finest);
  CHECK_FALSE(none.scheme);
  CHECK(none.steps.empty());
  CHECK(inertc::preference_reasons(none, failed, {}, 0.05) ==
        std::vector<std::string>{
            "No scheme of the study was adjusted successfully: nothing to prefer."});
}

TEST_CASE("ratio_text and wrap_words", "[study]") {
  CHECK(inertc::ratio_text(inertc::RelativeAccuracy{28258.9}, inertc::kStudyRatio) == "1:28,258");
  CHECK(inertc::ratio_text(inertc::RelativeAccuracy{999.0}, inertc::kStudyRatio) == "1:999");
  CHECK(inertc::ratio_text(inertc::RelativeAccuracy{1234567.0}, inertc::kStudyRatio) ==
        "1:1,234,567");
  const auto lines = inertc::wrap_words("one two three four", 12, "  ", "  ");
  CHECK(lines == std::vector<std::string>{"  one two", "  three four"});
  // By hand: the first line unindented, blanks inside a line kept, those at a break dropped,
  // a word wider than the line alone on its own.
  CHECK(inertc::wrap_words("a  bb ccc", 5, "", "-") == std::vector<std::string>{"a  bb", "-ccc"});
  CHECK(inertc::wrap_words("abcdefgh ij", 4, "", "") == std::vector<std::string>{"abcdefgh", "ij"});
  CHECK(inertc::wrap_words("   ", 4, "x", "y").empty());
}
