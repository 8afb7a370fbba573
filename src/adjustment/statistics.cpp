#include "inertc/adjustment/statistics.hpp"

#include <boost/math/distributions/chi_squared.hpp>
#include <boost/math/distributions/fisher_f.hpp>
#include <cmath>
#include <stdexcept>
#include <string>

namespace inertc {

namespace {

void require(bool condition, const std::string& what) {
  if (!condition) throw std::invalid_argument(what);
}

// The distributions in double precision. Boost's default policy promotes double to long double
// inside, which made the F quantile eight times slower for digits beyond double's: an ALL216
// study's 5,616 F-tests took 48 ms on one thread, most of the study's serial part.
using DoublePrecision = boost::math::policies::policy<boost::math::policies::promote_double<false>>;
using ChiSquared = boost::math::chi_squared_distribution<double, DoublePrecision>;
using FisherF = boost::math::fisher_f_distribution<double, DoublePrecision>;

void require_alpha(double alpha, const char* test) {
  require(std::isfinite(alpha) && alpha > 0.0 && alpha < 1.0,
          std::string(test) + ": significance level must lie strictly between 0 and 1, got " +
              std::to_string(alpha));
}

}  // namespace

ChiSquareTest chi_square_test(double vpv, int df, double sigma0_squared, double alpha) {
  require(std::isfinite(vpv) && vpv >= 0.0,
          "chi-square test: V'PV must be finite and >= 0, got " + std::to_string(vpv));
  require(df > 0, "chi-square test: degrees of freedom must be > 0, got " + std::to_string(df));
  require(std::isfinite(sigma0_squared) && sigma0_squared > 0.0,
          "chi-square test: a-priori variance of unit weight must be > 0, got " +
              std::to_string(sigma0_squared));
  require_alpha(alpha, "chi-square test");

  const ChiSquared distribution(df);
  ChiSquareTest test;
  test.statistic = vpv / sigma0_squared;
  test.df = df;
  // The upper quantile from the complement: 1 - alpha/2 rounds to 1 for alpha below about
  // 1e-16, where the quantile itself is still finite.
  test.lower = boost::math::quantile(distribution, alpha / 2.0);
  test.upper = boost::math::quantile(boost::math::complement(distribution, alpha / 2.0));
  test.alpha = alpha;
  test.accepted = test.lower <= test.statistic && test.statistic <= test.upper;
  test.one_sided_upper = boost::math::quantile(boost::math::complement(distribution, alpha));
  test.one_sided_accepted = test.statistic <= test.one_sided_upper;
  return test;
}

FTest f_test(double vpv_fine, int df_fine, double vpv_coarse, int df_coarse, double alpha) {
  require(std::isfinite(vpv_fine) && vpv_fine > 0.0,
          "F-test: V'PV of the fine adjustment must be finite and > 0, got " +
              std::to_string(vpv_fine));
  require(std::isfinite(vpv_coarse) && vpv_coarse >= 0.0,
          "F-test: V'PV of the coarse adjustment must be finite and >= 0, got " +
              std::to_string(vpv_coarse));
  require(df_fine > 0,
          "F-test: DF of the fine adjustment must be > 0, got " + std::to_string(df_fine));
  require(df_coarse > df_fine, "F-test: DF of the coarse adjustment (" + std::to_string(df_coarse) +
                                   ") must exceed the fine one's (" + std::to_string(df_fine) +
                                   ")");
  require_alpha(alpha, "F-test");

  FTest test;
  test.df_numerator = df_coarse - df_fine;
  test.df_denominator = df_fine;
  test.statistic = ((vpv_coarse - vpv_fine) / test.df_numerator) / (vpv_fine / test.df_denominator);
  const FisherF distribution(test.df_numerator, test.df_denominator);
  // A coarse adjustment that fits better than the fine one (rounding, or not truly nested)
  // gives no evidence against H0.
  // A statistic that overflows (a fine V'PV of 1e-300 against a coarse one of 1e+10) is
  // beyond every quantile: the coarse scheme is rejected with probability 1, where Boost's cdf
  // would throw on the infinite argument.
  if (std::isinf(test.statistic))
    test.probability = 1.0;
  else
    test.probability = test.statistic <= 0.0 ? 0.0 : boost::math::cdf(distribution, test.statistic);
  test.critical = boost::math::quantile(boost::math::complement(distribution, alpha));
  test.alpha = alpha;
  test.rejected = test.statistic > test.critical;
  return test;
}

}  // namespace inertc
