#pragma once
/// \file testing_theory.hpp
/// Critical values of the tests for outliers in the manner of Baarda's B-method (Baarda 1968)
/// and Teunissen's testing theory: one non-centrality parameter lambda0 for all tests, so that
/// every test, whatever its dimension q, detects a blunder of the size that lambda0 implies
/// with the same power beta0.
///
/// - The one-dimensional w-test (Baarda) of a residual at level alpha0, two-sided: reject when
///   |w| > z_(1 - alpha0/2); lambda0 = (z_(1 - alpha0/2) + z_beta0)^2 (the normal
///   approximation's exact form for the one-dimensional test).
/// - The q-dimensional test T_q ~ chi-square(q) under H0, chi-square(q, lambda) under the
///   alternative: its level alpha_q is the one at which the non-central chi-square(q, lambda0)
///   exceeds the critical value with probability beta0.
/// - Pope's tau-test: the w-statistic with the a-posteriori standard deviation of unit weight,
///   tau^2 / df ~ Beta(1/2, (df - 1)/2) under H0.
/// - The F form of T_q: (T_q / q) / ((V'PV/sigma0^2 - T_q) / (df - q)) ~ F(q, df - q), the
///   variance of unit weight being estimated from the adjustment with the blunder removed.
///
/// Pure functions (Boost.Math); bad arguments throw std::invalid_argument.

namespace inertc {

/// The B-method's levels for a q-dimensional test beside the one-dimensional one.
struct BMethodLevels {
  double alpha0 = 0.0;      ///< level of the one-dimensional w-test
  double beta0 = 0.0;       ///< power of every test against a blunder of size lambda0
  double lambda0 = 0.0;     ///< non-centrality parameter the levels share
  double critical_w = 0.0;  ///< z_(1 - alpha0/2): |w| above it rejects
  int q = 0;                ///< dimension of the multi-dimensional test
  double alpha_q = 0.0;     ///< level of the q-dimensional test with the same lambda0, beta0
  double critical_q = 0.0;  ///< chi-square(q) quantile at 1 - alpha_q: T_q above it rejects
};

/// The levels for 0 < alpha0 < 1, 0 < beta0 < 1 (beta0 > alpha0) and q >= 1.
[[nodiscard]] BMethodLevels b_method(double alpha0, double beta0, int q);

/// The levels for a q-dimensional test at level 0 < alpha_q < 1 with power 0 < beta0 < 1:
/// critical_q from alpha_q, lambda0 the non-centrality at which chi-square(q, lambda0) exceeds
/// it with probability beta0, and the one-dimensional w-test with the same lambda0 and beta0
/// (critical_w = sqrt(lambda0) - z_beta0). The inverse of b_method(): the B-method started
/// from the level of the reading test instead of the w-test's (SNOOPLEVEL=FAMILY). When
/// alpha_q >= beta0 the test has that power against no blunder at all: lambda0 = 0 and
/// critical_w = 0.
[[nodiscard]] BMethodLevels b_method_at_level_q(double alpha_q, double beta0, int q);

/// Sidak's level per test for `tests` >= 1 tests at family-wise level 0 < alpha_family < 1:
/// 1 - (1 - alpha_family)^(1/tests). Exact for independent tests. For the reading tests, whose
/// statistics are quadratic forms of one Gaussian residual vector, each acceptance region is a
/// symmetric convex set, and the Gaussian correlation inequality (Royen 2014; Latala and
/// Matlak 2017) gives P(all accept) >= the product of the single P(accept): the family-wise
/// level is then at most alpha_family, conservative under correlation.
[[nodiscard]] double sidak_level(double alpha_family, int tests);

/// The chance that at least one of `tests` >= 0 independent tests, each at level
/// 0 <= alpha_per_test <= 1, rejects when nothing is wrong: 1 - (1 - alpha_per_test)^tests, the
/// inverse of sidak_level(). For the reading tests an upper bound, as there.
[[nodiscard]] double family_level(double alpha_per_test, int tests);

/// Pope's tau critical value for a two-sided test at `alpha` with `df` >= 2 degrees of freedom:
/// sqrt(df t^2 / (df - 1 + t^2)), t the Student quantile at 1 - alpha/2 with df - 1.
[[nodiscard]] double tau_critical(double alpha, int df);

/// The F(q, df - q) quantile at 1 - alpha (df > q).
[[nodiscard]] double f_critical(double alpha, int q, int df);

/// The F form of T_q (see above); NaN when df <= q or the remaining V'PV is not positive.
[[nodiscard]] double f_statistic(double t_q, int q, double vtpv_over_sigma0_squared, int df);

/// P(chi-square(q) > statistic): the p-value of a T_q test.
[[nodiscard]] double chi_square_p_value(int q, double statistic);

/// Power of the chi-square(q) test with critical value `critical` against non-centrality
/// `lambda`: P(chi-square(q, lambda) > critical).
[[nodiscard]] double chi_square_power(int q, double critical, double lambda);

}  // namespace inertc
