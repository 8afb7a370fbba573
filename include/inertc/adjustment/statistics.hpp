#pragma once
/// \file statistics.hpp
/// The statistical tests of an adjustment (thesis §3.3): the chi-square test of the variance of
/// unit weight (§3.3.4) and the F-test between two nested adjustments (§3.3.1), with the
/// distributions of Boost.Math. Pure functions; bad arguments throw std::invalid_argument.

#include <optional>

namespace inertc {

/// Result of the chi-square test of the a-posteriori variance of unit weight (§3.3.4, after
/// Uotila 1975). H0: the model is right and the a-priori variance of unit weight holds.
/// The thesis states the one-tailed form (reject when V'PV/sigma0^2 is too large); INERTC
/// prints the two-sided acceptance interval, whose upper bound is the one-tailed bound at
/// alpha/2.
struct ChiSquareTest {
  double statistic = 0.0;  ///< V'PV / sigma0^2 (dimensionless)
  int df = 0;              ///< degrees of freedom
  double lower = 0.0;      ///< chi-square quantile at alpha/2 with df degrees of freedom
  double upper = 0.0;      ///< chi-square quantile at 1 - alpha/2
  double alpha = 0.0;      ///< significance level
  bool accepted = false;   ///< lower <= statistic <= upper
  /// The thesis' one-sided test (§3.3.4): reject only when V'PV/sigma0^2 exceeds the
  /// chi-square quantile at 1 - alpha (too small a V'PV is not evidence against the model).
  double one_sided_upper = 0.0;
  bool one_sided_accepted = false;  ///< statistic <= one_sided_upper
};

/// The chi-square test for `vpv` = V'PV (sum of squared weighted residuals), `df` > 0 degrees of
/// freedom, a-priori variance of unit weight `sigma0_squared` > 0, and level 0 < `alpha` < 1.
[[nodiscard]] ChiSquareTest chi_square_test(double vpv, int df, double sigma0_squared,
                                            double alpha);

/// An adjustment's figures as the summary compares them: of the adjustment without the
/// suspects, or of the one with all readings (data_snooping.hpp).
struct CleanedSummary {
  int degrees_of_freedom = 0;
  double vtpv = 0.0;
  std::optional<double> variance_of_unit_weight;
  std::optional<ChiSquareTest> chi_square;
};

/// Result of the F-test between a fine adjustment (1) and a coarse one (2) that is a
/// constraint of it (§3.3.1, after Hamilton 1964). H0: the constrained parameters are equal.
struct FTest {
  double statistic = 0.0;  ///< F = ((V'PV2 - V'PV1) / (DF2 - DF1)) / (V'PV1 / DF1)
  int df_numerator = 0;    ///< DF2 - DF1
  int df_denominator = 0;  ///< DF1
  /// Probability of rejecting H0: the F(DF2 - DF1, DF1) distribution function at the statistic,
  /// 0 when the statistic is negative (V'PV2 < V'PV1). This is what Appendices 2 and 3 print.
  double probability = 0.0;
  double critical = 0.0;  ///< F quantile at 1 - alpha with (DF2 - DF1, DF1) degrees of freedom
  double alpha = 0.0;     ///< significance level
  bool rejected = false;  ///< statistic > critical: the parameters must be kept distinct
};

/// The F-test for a fine adjustment (`vpv_fine` = V'PV1 > 0, `df_fine` = DF1 > 0) against a
/// coarse one (`vpv_coarse` = V'PV2 >= 0, `df_coarse` = DF2 > DF1), at level 0 < `alpha` < 1.
/// Whether the coarse allocation really is a constraint of the fine one is the caller's
/// business (is_constraint_of in allocation.hpp).
[[nodiscard]] FTest f_test(double vpv_fine, int df_fine, double vpv_coarse, int df_coarse,
                           double alpha);

}  // namespace inertc
