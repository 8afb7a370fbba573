#include "inertc/quality/testing_theory.hpp"

#include <algorithm>
#include <boost/math/distributions/chi_squared.hpp>
#include <boost/math/distributions/fisher_f.hpp>
#include <boost/math/distributions/non_central_chi_squared.hpp>
#include <boost/math/distributions/normal.hpp>
#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace inertc {

BMethodLevels b_method(double alpha0, double beta0, int q) {
  if (!(alpha0 > 0.0 && alpha0 < 1.0)) throw std::invalid_argument("alpha0 outside (0, 1)");
  if (!(beta0 > 0.0 && beta0 < 1.0)) throw std::invalid_argument("beta0 outside (0, 1)");
  // A power below the level is no test. Equal is the one corner the deck's ranges share
  // (ALPHA0 up to 0.5, BETA0 from 0.5): a blunder found as often as missed at a level of 0.5,
  // weak but well defined (lambda0 = z(0.75)^2 = 0.455), so it is computed, not refused.
  if (beta0 < alpha0) throw std::invalid_argument("beta0 must be at least alpha0");
  if (q < 1) throw std::invalid_argument("q must be at least 1");
  const boost::math::normal normal;
  BMethodLevels levels;
  levels.alpha0 = alpha0;
  levels.beta0 = beta0;
  levels.q = q;
  levels.critical_w = boost::math::quantile(boost::math::complement(normal, alpha0 / 2.0));
  const double z_beta = boost::math::quantile(normal, beta0);
  levels.lambda0 = std::pow(levels.critical_w + z_beta, 2);
  // The one-dimensional lambda0 above neglects the far tail (w < -z): the q = 1 power at it is
  // beta0 to within alpha0/2 of the rejection on the wrong side, which is negligible.
  const boost::math::non_central_chi_squared alternative(q, levels.lambda0);
  levels.critical_q = boost::math::quantile(boost::math::complement(alternative, beta0));
  const boost::math::chi_squared null(q);
  levels.alpha_q = boost::math::cdf(boost::math::complement(null, levels.critical_q));
  return levels;
}

BMethodLevels b_method_at_level_q(double alpha_q, double beta0, int q) {
  if (!(alpha_q > 0.0 && alpha_q < 1.0)) throw std::invalid_argument("alpha_q outside (0, 1)");
  if (!(beta0 > 0.0 && beta0 < 1.0)) throw std::invalid_argument("beta0 outside (0, 1)");
  if (q < 1) throw std::invalid_argument("q must be at least 1");
  const boost::math::normal normal;
  const boost::math::chi_squared null(q);
  BMethodLevels levels;
  levels.beta0 = beta0;
  levels.q = q;
  levels.alpha_q = alpha_q;
  levels.critical_q = boost::math::quantile(boost::math::complement(null, alpha_q));
  // A level at or above the power asked for (the deck's corner ALPHAF = BETA0 = 0.5 with one
  // reading tested, or a simulated quantile a little past it): the test rejects with
  // probability beta0 already without a blunder, so every blunder is found with at least
  // that power and lambda0 is 0, the MDB zero. Computed, not refused, as in b_method().
  // Otherwise P(chi-square(q, lambda0) <= critical_q) = 1 - beta0.
  levels.lambda0 = beta0 <= alpha_q ? 0.0
                                    : boost::math::non_central_chi_squared::find_non_centrality(
                                          static_cast<double>(q), levels.critical_q, 1.0 - beta0);
  const double z_beta = boost::math::quantile(normal, beta0);
  // With lambda0 = 0 the w-test that shares it rejects every residual (beta0 >= 0.5 in a deck).
  levels.critical_w = std::max(0.0, std::sqrt(levels.lambda0) - z_beta);
  levels.alpha0 = 2.0 * boost::math::cdf(boost::math::complement(normal, levels.critical_w));
  return levels;
}

double sidak_level(double alpha_family, int tests) {
  if (!(alpha_family > 0.0 && alpha_family < 1.0))
    throw std::invalid_argument("alpha_family outside (0, 1)");
  if (tests < 1) throw std::invalid_argument("at least one test");
  // -expm1(log1p(-a) / m): no loss of digits for small levels and many tests.
  return -std::expm1(std::log1p(-alpha_family) / static_cast<double>(tests));
}

double family_level(double alpha_per_test, int tests) {
  if (!(alpha_per_test >= 0.0 && alpha_per_test <= 1.0))
    throw std::invalid_argument("alpha_per_test outside [0, 1]");
  if (tests < 0) throw std::invalid_argument("a negative number of tests");
  // -expm1(m log1p(-a)): no loss of digits for small levels and many tests.
  return -std::expm1(static_cast<double>(tests) * std::log1p(-alpha_per_test));
}

double tau_critical(double alpha, int df) {
  if (!(alpha > 0.0 && alpha < 1.0)) throw std::invalid_argument("alpha outside (0, 1)");
  if (df < 2) throw std::invalid_argument("the tau-test needs at least 2 degrees of freedom");
  const boost::math::students_t student(df - 1);
  const double t = boost::math::quantile(boost::math::complement(student, alpha / 2.0));
  return std::sqrt(df * t * t / (df - 1 + t * t));
}

double f_critical(double alpha, int q, int df) {
  if (!(alpha > 0.0 && alpha < 1.0)) throw std::invalid_argument("alpha outside (0, 1)");
  if (q < 1 || df <= q) throw std::invalid_argument("the F form needs df > q >= 1");
  const boost::math::fisher_f f(q, df - q);
  return boost::math::quantile(boost::math::complement(f, alpha));
}

double f_statistic(double t_q, int q, double vtpv_over_sigma0_squared, int df) {
  const double rest = vtpv_over_sigma0_squared - t_q;
  if (df <= q || !(rest > 0.0)) return std::numeric_limits<double>::quiet_NaN();
  return (t_q / q) / (rest / (df - q));
}

double chi_square_p_value(int q, double statistic) {
  if (!(statistic > 0.0)) return 1.0;
  const boost::math::chi_squared null(q);
  return boost::math::cdf(boost::math::complement(null, statistic));
}

double chi_square_power(int q, double critical, double lambda) {
  if (lambda <= 0.0) {
    const boost::math::chi_squared null(q);
    return boost::math::cdf(boost::math::complement(null, critical));
  }
  const boost::math::non_central_chi_squared alternative(q, lambda);
  return boost::math::cdf(boost::math::complement(alternative, critical));
}

}  // namespace inertc
