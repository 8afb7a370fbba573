#include "inertc/quality/variance_components.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <boost/math/distributions/chi_squared.hpp>
#include <cmath>
#include <set>

#include "inertc/adjustment/covariance_cliques.hpp"

namespace inertc {

VarianceGroup VarianceModel::group_of(const Deck& deck, const Observation& o) const {
  VarianceGroup g{o.component, 0};
  const Leg& leg = deck.network.legs[o.leg];
  switch (grouping) {
    case VarianceGrouping::Off:
    case VarianceGrouping::Component:
      break;
    case VarianceGrouping::Direction:
      g.key = direction_letter(leg.direction);
      break;
    case VarianceGrouping::Day:
      g.key = deck.network.run_of(leg).day.yyyymmdd();
      break;
    case VarianceGrouping::Run:
      g.key = leg.run;
      break;
  }
  return g;
}

std::vector<double> VarianceModel::factors_for(const Deck& deck,
                                               const std::vector<Observation>& observations) const {
  std::vector<double> f(observations.size(), 1.0);
  if (grouping == VarianceGrouping::Off) return f;
  for (std::size_t i = 0; i < observations.size(); ++i) {
    if (observations[i].kind != ObservationKind::InertialDifference) continue;
    const auto it = factors.find(group_of(deck, observations[i]));
    if (it != factors.end()) f[i] = it->second;
  }
  return f;
}

std::string group_name(VarianceGrouping grouping, const VarianceGroup& group) {
  std::string name = to_string(group.component);
  switch (grouping) {
    case VarianceGrouping::Off:
    case VarianceGrouping::Component:
      break;
    case VarianceGrouping::Direction:
      name += fmt::format(", direction {}", static_cast<char>(group.key));
      break;
    case VarianceGrouping::Day:
      name += fmt::format(", day {:04}-{:02}-{:02}", group.key / 10000, group.key / 100 % 100,
                          group.key % 100);
      break;
    case VarianceGrouping::Run:
      name += fmt::format(", run {}", group.key);
      break;
  }
  return name;
}

AdjustmentResult adjust_with(const Deck& deck, const VarianceModel& model,
                             AdjustmentOptions options) {
  options.variance_factors.clear();
  if (model.grouping != VarianceGrouping::Off) {
    const UnknownIndex index(deck.network.stations.size(), deck.allocation);
    options.variance_factors = model.factors_for(deck, observations(deck, index));
  }
  return adjust(deck, options);
}

namespace {

struct GroupSums {
  int count = 0;
  double vtpv = 0.0;
  double redundancy = 0.0;
};

std::map<VarianceGroup, GroupSums> group_sums(const Deck& deck, const VarianceModel& model,
                                              const AdjustmentResult& result) {
  std::map<VarianceGroup, GroupSums> sums;
  for (std::size_t i = 0; i < result.observations.size(); ++i) {
    const Observation& o = result.observations[i];
    if (o.kind != ObservationKind::InertialDifference) continue;
    GroupSums& s = sums[model.group_of(deck, o)];
    const double v = result.residuals[i].residual;
    ++s.count;
    s.vtpv += result.weights[i] * v * v;
    s.redundancy += result.residuals[i].redundancy;
  }
  return sums;
}

double a_priori_sd(const Options& o, Component c) {
  switch (c) {
    case Component::Latitude:
      return o.sd_latitude;
    case Component::Longitude:
      return o.sd_longitude;
    case Component::Elevation:
      return o.sd_height;
  }
  return 0.0;
}

}  // namespace

namespace {

// Förstner's iteration: every group's factor not in `fixed` times its V'PV / (sigma0^2 r_g),
// re-adjusting until every ratio is 1 within 1e-4 or `budget` adjustments are made. `current`
// is the adjustment with `model`'s factors; so is the result.
struct Iterated {
  AdjustmentResult last;
  int adjustments = 0;
  bool converged = false;
};

Iterated iterate(const Deck& deck, VarianceModel& model, AdjustmentResult current,
                 const std::set<VarianceGroup>& fixed, int budget) {
  const double variance = deck.options.variance;
  Iterated out;
  for (int iteration = 1; iteration <= budget; ++iteration) {
    double largest_change = 0.0;
    for (const auto& [group, s] : group_sums(deck, model, current)) {
      if (s.redundancy < 0.5 || fixed.contains(group)) continue;
      const double ratio = s.vtpv / variance / s.redundancy;
      // A group whose residuals vanish (an exact fit, as a deck whose readings are their *80*
      // positions) would get a variance of 0 and infinite weights, and the next adjustment
      // would call every station undetermined; say what it is instead.
      if (!(ratio > 1e-12))
        throw AdjustmentError(fmt::format(
            "the observations fit exactly (V'PV = {:.3g} in the group \"{}\", redundancy {:.1f}); "
            "no variance component can be estimated: give the survey's real readings, or "
            "adjust without VCE",
            s.vtpv, group_name(model.grouping, group), s.redundancy));
      double& f = model.factors.try_emplace(group, 1.0).first->second;
      f *= ratio;
      largest_change = std::max(largest_change, std::abs(ratio - 1.0));
    }
    // An iteration's adjustment serves the next group sums alone, whose redundancy numbers
    // need no pair off the pattern of N; the last one is the run's, which the reading tests
    // and the snooping take their cofactors from, with the pairs they need.
    out.converged = largest_change < 1e-4;
    const bool last = out.converged || iteration == budget;
    current = adjust_with(deck, model, {.covariance_cliques = listing_cliques(last)});
    out.adjustments = iteration;
    if (out.converged) break;
  }
  out.last = std::move(current);
  return out;
}

}  // namespace

bool factor_differs_from_one(double factor, double redundancy, double alpha) {
  // Under H0 (the a-priori variance is right) V'P_gV / sigma0^2 = f r_g is chi-square with
  // r_g degrees of freedom (Förstner 1979; Koch 1999, Parameter estimation and hypothesis
  // testing in linear models, 3.6.4): the two-sided test at alpha.
  if (!(redundancy >= 0.5)) return false;
  const boost::math::chi_squared null(redundancy);
  const double statistic = factor * redundancy;
  return statistic < boost::math::quantile(null, alpha / 2.0) ||
         statistic > boost::math::quantile(boost::math::complement(null, alpha / 2.0));
}

VarianceEstimation estimate_variance_components(const Deck& deck, const AdjustmentResult& first) {
  VarianceEstimation out;
  out.grouping = deck.options.vce;
  out.model.grouping = deck.options.vce;
  Iterated pass = iterate(deck, out.model, first, {}, kVarianceIterations);
  out.iterations = pass.adjustments;
  out.converged = pass.converged;
  // Each estimate is tested against 1 at ALPHA; a factor the data do not tell from 1 is not
  // applied (the a-priori standard error stands), and the others are estimated again with
  // those held at 1. One pass: the test is of the estimates with every group free.
  struct Estimate {
    double factor = 1.0;
    double redundancy = 0.0;
  };
  std::map<VarianceGroup, Estimate> estimates;
  std::set<VarianceGroup> kept_at_one;
  for (const auto& [group, s] : group_sums(deck, out.model, pass.last)) {
    const auto it = out.model.factors.find(group);
    const double f = it == out.model.factors.end() ? 1.0 : it->second;
    estimates[group] = {f, s.redundancy};
    if (it != out.model.factors.end() &&
        !factor_differs_from_one(f, s.redundancy, deck.options.alpha))
      kept_at_one.insert(group);
  }
  if (!kept_at_one.empty()) {
    for (const VarianceGroup& g : kept_at_one) out.model.factors[g] = 1.0;
    const bool others = kept_at_one.size() < out.model.factors.size();
    AdjustmentResult start =
        adjust_with(deck, out.model, {.covariance_cliques = listing_cliques(!others)});
    ++out.iterations;
    if (others) {
      pass = iterate(deck, out.model, std::move(start), kept_at_one,
                     std::max(1, kVarianceIterations - out.iterations));
      out.iterations += pass.adjustments;
      out.converged = out.converged && pass.converged;
    } else {
      pass.last = std::move(start);
    }
  }
  for (const auto& [group, s] : group_sums(deck, out.model, pass.last)) {
    VarianceComponent c;
    c.group = group;
    c.name = group_name(out.grouping, group);
    c.observations = s.count;
    c.redundancy = s.redundancy;
    const auto it = out.model.factors.find(group);
    c.applied = it != out.model.factors.end() && !kept_at_one.contains(group);
    // The factor in force where applied; where not, the estimate the test found no different
    // from 1, with its redundancy.
    const auto e = estimates.find(group);
    c.factor = c.applied ? it->second : e != estimates.end() ? e->second.factor : 1.0;
    const double r = c.applied || e == estimates.end() ? s.redundancy : e->second.redundancy;
    c.factor_sd = r > 0.0 ? c.factor * std::sqrt(2.0 / r) : 0.0;
    c.sd_a_priori = a_priori_sd(deck.options, group.component);
    c.sd_estimated = c.sd_a_priori * std::sqrt(c.factor);
    out.components.push_back(c);
  }
  out.final = std::move(pass.last);
  return out;
}

}  // namespace inertc
