#include "inertc/quality/robust_estimation.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <optional>

#include "inertc/adjustment/covariance_cliques.hpp"
#include "inertc/solve/observation_equations.hpp"

namespace inertc {

double robust_weight(Estimator estimator, double statistic, double critical) {
  if (!(statistic > critical) || !(critical > 0.0)) return 1.0;
  double w = 1.0;
  switch (estimator) {
    case Estimator::Lsq:
      return 1.0;
    case Estimator::Huber:
      w = std::sqrt(critical / statistic);
      break;
    case Estimator::Danish:
      w = std::exp(1.0 - statistic / critical);
      break;
  }
  return std::max(w, kRobustWeightFloor);
}

namespace {

// The readings of `deck` that enter a difference of `observations`, and, for every row, the
// readings (indices into the layout) whose tests include it: one or two.
struct RowReadings {
  std::vector<ReadingLayout> layout;
  std::vector<std::vector<std::size_t>> of_row;
};

RowReadings row_readings(const Deck& deck, const std::vector<Observation>& observations) {
  RowReadings out;
  out.layout = reading_layout(deck.network, observations);
  out.of_row.resize(observations.size());
  for (std::size_t k = 0; k < out.layout.size(); ++k)
    for (std::size_t i : out.layout[k].rows.observations) out.of_row[i].push_back(k);
  return out;
}

// The product of the weights of the readings whose tests include row i, leaving out reading
// `except` (none: all of them).
double row_factor(const RowReadings& rows, const std::vector<double>& weights, std::size_t i,
                  std::optional<std::size_t> except = std::nullopt) {
  double f = 1.0;
  for (std::size_t k : rows.of_row[i])
    if (k != except) f *= weights[k];
  return std::max(f, kRobustWeightFloor * kRobustWeightFloor);
}

// The test of reading k in the adjustment `current` (whose reading weights are `weights`) with
// reading k put back at its full weight: the weights of its rows raised from `current`'s to
// p0 times the other readings' weights, the misclosures and A Q A' on those rows updated for
// that change (robust_estimation.hpp).
ReadingTest restored_test(const Deck& deck, const AdjustmentResult& current,
                          const Cofactors& cofactors, const RowReadings& rows,
                          const std::vector<double>& base_weights,
                          const std::vector<double>& weights, std::size_t k,
                          const BMethodLevels& levels) {
  const ReadingLayout& layout = rows.layout[k];
  const std::vector<std::size_t>& obs = layout.rows.observations;
  std::vector<LinearisedRow> linear;
  linear.reserve(obs.size());
  for (std::size_t i : obs) linear.push_back(linearise(current.observations[i], current.values));
  const LocalRows local = local_rows(linear);
  const auto nu = static_cast<Eigen::Index>(local.unknowns.size());
  Eigen::MatrixXd q(nu, nu);
  for (Eigen::Index a = 0; a < nu; ++a)
    for (Eigen::Index b = a; b < nu; ++b)
      q(a, b) = q(b, a) = cofactors.at(local.unknowns[static_cast<std::size_t>(a)],
                                       local.unknowns[static_cast<std::size_t>(b)]);
  const Eigen::MatrixXd h = local.design * q * local.design.transpose();
  const auto nr = static_cast<Eigen::Index>(obs.size());
  Eigen::VectorXd restored(nr);
  Eigen::VectorXd added(nr);
  Eigen::VectorXd misclosures(nr);
  for (Eigen::Index r = 0; r < nr; ++r) {
    const std::size_t i = obs[static_cast<std::size_t>(r)];
    restored[r] = base_weights[i] * row_factor(rows, weights, i, k);
    added[r] = restored[r] - current.weights[i];
    misclosures[r] = -current.residuals[i].residual;
  }
  const Eigen::MatrixXd identity = Eigen::MatrixXd::Identity(nr, nr);
  ReadingEvidence evidence;
  evidence.weights = restored;
  evidence.misclosures = (identity + h * added.asDiagonal()).partialPivLu().solve(misclosures);
  // H' = H (I + dP H)^-1, symmetric in exact arithmetic.
  const Eigen::MatrixXd h_restored = (identity + added.asDiagonal() * h)
                                         .transpose()
                                         .partialPivLu()
                                         .solve(h.transpose())
                                         .transpose();
  evidence.residual_cofactors = -0.5 * (h_restored + h_restored.transpose());
  evidence.residual_cofactors.diagonal() += restored.cwiseInverse();
  return test_reading(deck, layout, current.observations, evidence,
                      {current.a_priori_variance, current.vtpv, current.degrees_of_freedom,
                       /*reliability=*/false},
                      levels);
}

// The largest horizontal and vertical shift of a station, `b` minus `a`, metres.
void largest_shifts(const Deck& deck, const AdjustmentResult& a, const AdjustmentResult& b,
                    RobustResult& out) {
  for (std::size_t s = 0; s < deck.network.stations.size(); ++s) {
    const double phi = a.station_value(s, Component::Latitude);
    const MetresPerRadian metres = deck.ellipsoid.metres_per_radian(phi);
    const double north = (b.station_value(s, Component::Latitude) - phi) * metres.latitude;
    const double east =
        (b.station_value(s, Component::Longitude) - a.station_value(s, Component::Longitude)) *
        metres.longitude;
    const double up =
        b.station_value(s, Component::Elevation) - a.station_value(s, Component::Elevation);
    const double horizontal = std::hypot(north, east);
    if (horizontal > out.largest_horizontal_shift) {
      out.largest_horizontal_shift = horizontal;
      out.largest_horizontal_ssn = deck.network.stations[s].ssn;
    }
    if (std::abs(up) > out.largest_vertical_shift) {
      out.largest_vertical_shift = std::abs(up);
      out.largest_vertical_ssn = deck.network.stations[s].ssn;
    }
  }
}

}  // namespace

RobustResult robust_estimate(const Deck& deck, const AdjustmentResult& lsq, Estimator estimator,
                             const BMethodLevels& levels, const VarianceModel& model,
                             const std::vector<Suspect>& suspects) {
  RobustResult out;
  out.estimator = estimator;
  out.critical = levels.critical_q;
  if (estimator == Estimator::Lsq) return out;
  const RowReadings rows = row_readings(deck, lsq.observations);
  const std::vector<double>& base_weights = lsq.weights;  // p0, with VCE='s factors
  const std::vector<double> model_factors = model.factors_for(deck, lsq.observations);
  std::vector<double> weights(rows.layout.size(), 1.0);
  std::vector<ReadingTest> tests(rows.layout.size());
  std::optional<AdjustmentResult> reweighted;
  const AdjustmentResult* current = &lsq;
  for (int number = 1; number <= kRobustIterations; ++number) {
    const Cofactors cofactors = reading_cofactors(*current);
    std::vector<double> next(weights.size(), 1.0);
    int tested = 0;
    for (std::size_t k = 0; k < rows.layout.size(); ++k) {
      tests[k] = restored_test(deck, *current, cofactors, rows, base_weights, weights, k, levels);
      if (!tests[k].testable) continue;  // absorbed whole: nothing to weigh it by
      ++tested;
      next[k] = robust_weight(estimator, tests[k].statistic, out.critical);
    }
    out.tested = tested;
    // A blunder raises the T of the readings beside it too, which share a difference with it.
    // Down-weighted together, they would leave the blunder without the differences that show
    // it, and all would come back to weight 1 in the next iteration (and so on, alternating).
    // So of neighbours that rise above c^2 in the same iteration from weight 1, only the one
    // with the larger T falls in that iteration; the others are judged again next time, with
    // it down-weighted.
    const std::vector<double> raw = next;
    for (std::size_t k = 0; k < raw.size(); ++k) {
      if (!(raw[k] < 1.0) || weights[k] < 1.0) continue;
      for (std::size_t i : rows.layout[k].rows.observations)
        for (std::size_t n : rows.of_row[i]) {
          if (n == k || !(raw[n] < 1.0) || weights[n] < 1.0) continue;
          const double tn = tests[n].statistic;
          const double tk = tests[k].statistic;
          if (tn > tk || (tn == tk && n < k)) next[k] = 1.0;
        }
    }
    RobustIteration it;
    it.number = number;
    it.vtpv = current->vtpv;
    for (std::size_t k = 0; k < weights.size(); ++k) {
      it.largest_change = std::max(it.largest_change, std::abs(next[k] - weights[k]));
      it.down_weighted += next[k] < 1.0 ? 1 : 0;
    }
    out.iterations.push_back(it);
    weights = std::move(next);
    if (it.largest_change <= kRobustWeightChange) {
      out.converged = true;
      break;
    }
    if (number == kRobustIterations) {
      out.stopped = "the weights still changed by " + std::to_string(it.largest_change) +
                    " after " + std::to_string(kRobustIterations) + " iterations";
      break;
    }
    AdjustmentOptions options;
    options.ordering_figures = false;
    options.covariance_cliques = listing_cliques(true);
    options.start = current->values;
    options.variance_factors = model_factors;
    for (std::size_t i = 0; i < options.variance_factors.size(); ++i)
      if (!rows.of_row[i].empty()) options.variance_factors[i] /= row_factor(rows, weights, i);
    try {
      AdjustmentResult next_adjustment = adjust(deck, options);
      if (!next_adjustment.converged) {
        out.stopped = "the reweighted adjustment of iteration " + std::to_string(number + 1) +
                      " did not converge";
        break;
      }
      reweighted = std::move(next_adjustment);
      current = &*reweighted;
    } catch (const AdjustmentError& e) {
      out.stopped = std::string("the reweighted adjustment is undetermined: ") + e.what();
      break;
    }
  }
  out.vtpv = current->vtpv;
  if (reweighted) largest_shifts(deck, lsq, *reweighted, out);
  for (std::size_t k = 0; k < weights.size(); ++k) {
    if (!(weights[k] < 1.0)) continue;
    const ReadingTest& t = tests[k];
    RobustReading r;
    r.ref = t.ref;
    r.line = t.line;
    r.sequence = t.sequence;
    r.ssn = t.ssn;
    r.leg_number = t.leg_number;
    r.weight = weights[k];
    r.statistic = t.statistic;
    r.blunder = t.blunder;
    r.also_suspect = std::any_of(suspects.begin(), suspects.end(),
                                 [&](const Suspect& s) { return s.line == t.line; });
    out.readings.push_back(std::move(r));
  }
  return out;
}

}  // namespace inertc
