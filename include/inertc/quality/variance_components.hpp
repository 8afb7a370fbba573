#pragma once
/// \file variance_components.hpp
/// Variance component estimation (Helmert 1924; Förstner 1979): the inertial differences are
/// split into groups (one per component, or per component and direction of travel, day or
/// run), each with an unknown variance factor f_g multiplying its a-priori variance. Förstner's
/// estimator, iterated to convergence (where it equals Helmert's), updates
///   f_g <- f_g (V_g' P_g V_g / sigma0^2) / r_g,
/// r_g the sum of the redundancy numbers of the group's observations, and re-adjusts with the
/// weights P / f until every ratio is 1 within 1e-4. Held coordinates and `*PW*` weights keep
/// their a-priori variances.

#include <map>
#include <string>
#include <vector>

#include "inertc/adjustment/adjustment.hpp"
#include "inertc/deck/deck.hpp"
#include "inertc/deck/options.hpp"

namespace inertc {

/// The group of an inertial difference: its component and, per the grouping, the direction
/// letter, the run's day (YYYYMMDD) or the run number; 0 with COMPONENT.
struct VarianceGroup {
  Component component = Component::Latitude;
  int key = 0;
  friend auto operator<=>(const VarianceGroup&, const VarianceGroup&) = default;
};

/// The variance factors of the groups, and how the observations fall into them.
struct VarianceModel {
  VarianceGrouping grouping = VarianceGrouping::Off;
  std::map<VarianceGroup, double> factors;  ///< missing groups: 1

  /// The group of an inertial difference of `deck` (others have none).
  [[nodiscard]] VarianceGroup group_of(const Deck& deck, const Observation& observation) const;
  /// One factor per observation (1 outside the groups), for adjust(..., variance_factors).
  [[nodiscard]] std::vector<double> factors_for(const Deck& deck,
                                                const std::vector<Observation>& observations) const;
};

/// "latitude", "longitude", "elevation", followed by ", direction N", ", day 1981-03-10" or
/// ", run 7" when grouped so.
[[nodiscard]] std::string group_name(VarianceGrouping grouping, const VarianceGroup& group);

/// One estimated component.
struct VarianceComponent {
  VarianceGroup group;
  std::string name;         ///< group_name()
  int observations = 0;     ///< differences in the group
  double redundancy = 0.0;  ///< r_g at convergence
  double factor = 1.0;      ///< sigma_hat^2 / sigma_a-priori^2 (the estimate, applied or not)
  /// Whether the factor differs from 1 at ALPHA (factor_differs_from_one) and so weights the
  /// adjustment printed; a factor that does not is left at 1 (the a-priori standard error).
  bool applied = false;
  double factor_sd = 0.0;     ///< its standard deviation, sqrt(2 / r_g) f (asymptotic)
  double sd_a_priori = 0.0;   ///< metres (SDLAT, SDLON or SDHGT)
  double sd_estimated = 0.0;  ///< metres, sd_a_priori sqrt(factor)
};

struct VarianceEstimation {
  VarianceGrouping grouping = VarianceGrouping::Off;
  std::vector<VarianceComponent> components;  ///< in the order of the groups
  VarianceModel model;                        ///< the estimated factors
  int iterations = 0;                         ///< adjustments made
  bool converged = false;
  AdjustmentResult final;  ///< the adjustment with the estimated weights
};

/// Whether a factor estimated with redundancy r_g differs from 1 at level `alpha`: the
/// two-sided chi-square test of f r_g with r_g degrees of freedom. A group below a redundancy of
/// 0.5 is never estimated, and never differs.
[[nodiscard]] bool factor_differs_from_one(double factor, double redundancy, double alpha);

/// The largest number of re-adjustments the estimation makes.
inline constexpr int kVarianceIterations = 50;

/// Estimates the components of deck.options.vce (not OFF) starting from `first`, the deck's
/// adjustment with its a-priori weights (with observation statistics, the default). A group whose
/// redundancy is below 0.5 keeps its factor of 1 (too few observations to estimate it). Each
/// estimate is then tested against 1 at ALPHA (factor_differs_from_one); those that do not
/// differ are held at 1 and the others estimated again, so that `final` is weighted only by
/// the factors the data support.
[[nodiscard]] VarianceEstimation estimate_variance_components(const Deck& deck,
                                                              const AdjustmentResult& first);

/// The deck adjusted with the factors of `model` (their variance_factors replace those of
/// `options`; by default Full detail and the deck's ordering).
[[nodiscard]] AdjustmentResult adjust_with(const Deck& deck, const VarianceModel& model,
                                           AdjustmentOptions options = {});

}  // namespace inertc
