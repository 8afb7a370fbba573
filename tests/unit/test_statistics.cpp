#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <map>
#include <string>

#include "inertc/adjustment/statistics.hpp"
#include "inertc/deck/allocation.hpp"
#include "support/thesis_network.hpp"
#include "support/thesis_tables.hpp"

using namespace inertc;

TEST_CASE("Chi-square bounds match printed tables", "[statistics]") {
  // Percentage points from standard chi-square tables (e.g. Abramowitz & Stegun 26.8).
  const ChiSquareTest t10 = chi_square_test(12.0, 10, 1.0, 0.05);
  CHECK(t10.lower == Approx(3.247).margin(0.0005));
  CHECK(t10.upper == Approx(20.483).margin(0.0005));
  CHECK(t10.statistic == 12.0);
  CHECK(t10.df == 10);
  CHECK(t10.alpha == 0.05);
  CHECK(t10.accepted);
  // The thesis' one-sided test at alpha = 0.05: chi-square(10) at 0.95 is 18.307.
  CHECK(t10.one_sided_upper == Approx(18.307).margin(0.0005));
  CHECK(t10.one_sided_accepted);

  const ChiSquareTest t30 = chi_square_test(60.0, 30, 1.0, 0.01);
  CHECK(t30.lower == Approx(13.787).margin(0.0005));
  CHECK(t30.upper == Approx(53.672).margin(0.0005));
  CHECK_FALSE(t30.accepted);

  const ChiSquareTest t100 = chi_square_test(70.0, 100, 1.0, 0.05);
  CHECK(t100.lower == Approx(74.222).margin(0.0005));
  CHECK(t100.upper == Approx(129.561).margin(0.0005));
  CHECK_FALSE(t100.accepted);  // too small a V'PV fails as well
  // ... the two-sided interval, not the one-sided test: chi-square(100) at 0.95 is 124.342.
  CHECK(t100.one_sided_upper == Approx(124.342).margin(0.0005));
  CHECK(t100.one_sided_accepted);
  // Between the one-sided and the two-sided upper bound: rejected one-sided only.
  const ChiSquareTest between = chi_square_test(126.0, 100, 1.0, 0.05);
  CHECK(between.accepted);
  CHECK_FALSE(between.one_sided_accepted);
}

TEST_CASE("Chi-square with two degrees of freedom has a closed form", "[statistics]") {
  // chi^2(2) is exponential with mean 2: quantile(p) = -2 ln(1 - p).
  const ChiSquareTest t = chi_square_test(3.0, 2, 4.0, 0.10);
  CHECK(t.statistic == Approx(0.75));  // V'PV / sigma0^2
  CHECK(t.lower == Approx(-2.0 * std::log(0.95)).epsilon(1e-12));
  CHECK(t.upper == Approx(-2.0 * std::log(0.05)).epsilon(1e-12));
  CHECK(t.accepted);
}

TEST_CASE("Every adjustment of Appendix 1 fails the chi-square test", "[statistics]") {
  // Thesis §6: "all failed to fall within the acceptable range at any significance level"
  // (a-priori variance of unit weight 1.0, §4.3.3).
  for (const auto& row : test::read_appendix1()) {
    for (double alpha : {0.10, 0.05, 0.01, 0.001}) {
      INFO(row.code << " alpha " << alpha);
      const ChiSquareTest t = chi_square_test(row.df * row.variance, row.df, 1.0, alpha);
      CHECK_FALSE(t.accepted);
      CHECK(t.statistic > t.upper);
    }
  }
}

TEST_CASE("F critical values match printed tables", "[statistics]") {
  // Upper percentage points of F from standard tables; (num, den) degrees of freedom are
  // (DF2 - DF1, DF1).
  struct Case {
    int num, den;
    double alpha, critical;
  };
  for (const Case c :
       {Case{1, 10, 0.05, 4.965}, Case{5, 10, 0.05, 3.326}, Case{10, 20, 0.05, 2.348},
        Case{5, 10, 0.01, 5.636}, Case{2, 30, 0.05, 3.316}, Case{60, 120, 0.05, 1.429}}) {
    INFO(c.num << ", " << c.den << " at " << c.alpha);
    const FTest t = f_test(c.den, c.den, c.den + c.num, c.den + c.num, c.alpha);
    CHECK(t.df_numerator == c.num);
    CHECK(t.df_denominator == c.den);
    CHECK(t.critical == Approx(c.critical).margin(0.0005));
    // V'PV grown by exactly the variance of unit weight per lost DF: F = 1.
    CHECK(t.statistic == Approx(1.0));
    CHECK_FALSE(t.rejected);
  }
}

TEST_CASE("F probability with two numerator degrees of freedom has a closed form", "[statistics]") {
  // F(2, d) distribution function: 1 - (1 + 2x/d)^(-d/2).
  const FTest t = f_test(100.0, 50, 110.0, 52, 0.05);
  CHECK(t.statistic == Approx((10.0 / 2) / (100.0 / 50)));
  CHECK(t.probability == Approx(1.0 - std::pow(1.0 + 2.0 * 2.5 / 50.0, -25.0)).epsilon(1e-10));
  // Critical value where that distribution function is 0.95, solved for x.
  CHECK(t.critical == Approx(25.0 * (std::pow(0.05, -2.0 / 50.0) - 1.0)).epsilon(1e-10));
  CHECK_FALSE(t.rejected);
  const FTest strong = f_test(100.0, 50, 130.0, 52, 0.05);
  CHECK(strong.statistic == Approx(7.5));
  CHECK(strong.rejected);
  CHECK(strong.probability > 0.95);
}

TEST_CASE("A coarse adjustment that fits better gives probability zero", "[statistics]") {
  const FTest t = f_test(100.0, 50, 95.0, 60, 0.05);
  CHECK(t.statistic < 0.0);
  CHECK(t.probability == 0.0);
  CHECK_FALSE(t.rejected);
}

TEST_CASE("Bad arguments to the tests throw", "[statistics]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_AS(chi_square_test(-1.0, 10, 1.0, 0.05), std::invalid_argument);
  CHECK_THROWS_AS(chi_square_test(nan, 10, 1.0, 0.05), std::invalid_argument);
  CHECK_THROWS_AS(chi_square_test(1.0, 0, 1.0, 0.05), std::invalid_argument);
  CHECK_THROWS_AS(chi_square_test(1.0, 10, 0.0, 0.05), std::invalid_argument);
  CHECK_THROWS_AS(chi_square_test(1.0, 10, 1.0, 0.0), std::invalid_argument);
  CHECK_THROWS_AS(chi_square_test(1.0, 10, 1.0, 1.0), std::invalid_argument);
  CHECK_THROWS_AS(chi_square_test(1.0, 10, 1.0, nan), std::invalid_argument);
  CHECK_THROWS_AS(f_test(0.0, 10, 5.0, 12, 0.05), std::invalid_argument);
  CHECK_THROWS_AS(f_test(1.0, 0, 5.0, 12, 0.05), std::invalid_argument);
  CHECK_THROWS_AS(f_test(1.0, 10, -5.0, 12, 0.05), std::invalid_argument);
  CHECK_THROWS_AS(f_test(1.0, 10, 5.0, 10, 0.05), std::invalid_argument);
  CHECK_THROWS_AS(f_test(1.0, 10, 5.0, 9, 0.05), std::invalid_argument);
  CHECK_THROWS_AS(f_test(1.0, 10, nan, 12, 0.05), std::invalid_argument);
  CHECK_THROWS_AS(f_test(1.0, 10, 5.0, 12, 1.5), std::invalid_argument);
}

namespace {

/// Checks every printed probability of an F-test appendix against Appendix 1 alone.
void check_appendix(const std::string& file, int expected_tables) {
  std::map<std::string, test::Appendix1Row> adjustments;
  for (const auto& row : test::read_appendix1()) adjustments[row.code] = row;
  const Network network = test::table2_network();
  const auto cells = test::read_ftest_appendix(file);
  REQUIRE(cells.size() == static_cast<std::size_t>(expected_tables) * 12 * 6);
  for (const auto& cell : cells) {
    INFO(file << " table " << cell.table << " row " << cell.row << " column " << cell.column << ": "
              << cell.fine << " : " << cell.coarse);
    REQUIRE(adjustments.count(cell.fine) == 1);
    REQUIRE(adjustments.count(cell.coarse) == 1);
    const auto& fine = adjustments[cell.fine];
    const auto& coarse = adjustments[cell.coarse];
    // Each comparison is a valid one (§3.3.1, Figure 2) on the thesis' network.
    CHECK(is_constraint_of(allocate(*SchemeCode::parse(cell.coarse), network),
                           allocate(*SchemeCode::parse(cell.fine), network)));
    const FTest t =
        f_test(fine.df * fine.variance, fine.df, coarse.df * coarse.variance, coarse.df, 0.05);
    // The thesis computed from the variances as printed: every value agrees to the rounding
    // of its last printed digit (well inside the required 0.001).
    CHECK(t.probability == Approx(cell.probability).margin(0.0005 + 1e-9));
  }
}

}  // namespace

TEST_CASE("Appendix 2: the 216 one-group F-tests are reproduced from Appendix 1",
          "[statistics][thesis]") {
  check_appendix("appendix2.txt", 3);
}

TEST_CASE("Appendix 3: the 216 two-group F-tests are reproduced from Appendix 1",
          "[statistics][thesis]") {
  check_appendix("appendix3.txt", 3);
}

TEST_CASE("Tiny significance levels: the upper quantiles come from the complement",
          "[statistics]") {
  // Closed forms: chi-square with 2 DF has P(X > x) = exp(-x / 2), so the upper bound at
  // alpha / 2 is -2 ln(alpha / 2); F(2, 2) has P(F > f) = 1 / (1 + f), so the critical value
  // at alpha is 1 / alpha - 1. Through 1 - alpha/2 the first lost about 4e-4 at alpha = 1e-12
  // and overflowed below alpha = 1e-16.
  for (const double alpha : {1e-3, 1e-9, 1e-12, 1e-16, 1e-20}) {
    INFO(alpha);
    const auto chi = inertc::chi_square_test(1.0, 2, 1.0, alpha);
    CHECK(chi.upper == Approx(-2.0 * std::log(alpha / 2.0)).epsilon(1e-12));
    CHECK(chi.lower == Approx(-2.0 * std::log1p(-alpha / 2.0)).epsilon(1e-9));
    // Boost's inverse incomplete beta loses digits far in the tail (3e-8 relative at 1e-9,
    // 2e-5 at 1e-12): the F-test is checked over ALPHA's range, down to 1e-9.
    if (alpha < 1e-9) continue;
    const auto f = inertc::f_test(1.0, 2, 2.0, 4, alpha);
    CHECK(f.critical == Approx(1.0 / alpha - 1.0).epsilon(1e-7));
  }
}
