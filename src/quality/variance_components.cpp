#include "inertc/quality/variance_components.hpp"

#include <fmt/format.h>

#include <cmath>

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

VarianceEstimation estimate_variance_components(const Deck& deck, const AdjustmentResult& first) {
  VarianceEstimation out;
  out.grouping = deck.options.vce;
  out.model.grouping = deck.options.vce;
  const double variance = deck.options.variance;
  AdjustmentResult current = first;
  for (int iteration = 1; iteration <= kVarianceIterations; ++iteration) {
    double largest_change = 0.0;
    for (const auto& [group, s] : group_sums(deck, out.model, current)) {
      if (s.redundancy < 0.5) continue;
      const double ratio = s.vtpv / variance / s.redundancy;
      // A group whose residuals vanish (an exact fit, as a deck whose readings are their *80*
      // positions) would get a variance of 0 and infinite weights, and the next adjustment
      // would call every station undetermined; say what it is instead.
      if (!(ratio > 1e-12))
        throw AdjustmentError(fmt::format(
            "the observations fit exactly (V'PV = {:.3g} in the group \"{}\", redundancy {:.1f}); "
            "no variance component can be estimated: give the survey's real readings, or "
            "adjust without VCE",
            s.vtpv, group_name(out.grouping, group), s.redundancy));
      double& f = out.model.factors.try_emplace(group, 1.0).first->second;
      f *= ratio;
      largest_change = std::max(largest_change, std::abs(ratio - 1.0));
    }
    // An iteration's adjustment serves the next group sums alone, whose redundancy numbers
    // need no pair off the pattern of N; the last one is the run's, which the reading tests
    // and the snooping take their cofactors from, with the pairs they need.
    out.converged = largest_change < 1e-4;
    const bool last = out.converged || iteration == kVarianceIterations;
    current = adjust_with(deck, out.model, {.reading_tests = last});
    out.iterations = iteration;
    if (out.converged) break;
  }
  for (const auto& [group, s] : group_sums(deck, out.model, current)) {
    VarianceComponent c;
    c.group = group;
    c.name = group_name(out.grouping, group);
    c.observations = s.count;
    c.redundancy = s.redundancy;
    const auto it = out.model.factors.find(group);
    c.factor = it == out.model.factors.end() ? 1.0 : it->second;
    c.factor_sd = s.redundancy > 0.0 ? c.factor * std::sqrt(2.0 / s.redundancy) : 0.0;
    c.sd_a_priori = a_priori_sd(deck.options, group.component);
    c.sd_estimated = c.sd_a_priori * std::sqrt(c.factor);
    out.components.push_back(c);
  }
  out.final = std::move(current);
  return out;
}

}  // namespace inertc
