#include "inertc/quality/left_out_readings.hpp"

#include <algorithm>
#include <cstddef>
#include <stdexcept>

#include "inertc/solve/observation_equations.hpp"

namespace inertc {

ReadingTest test_left_out_reading(const Deck& deck, ReadingRef ref, const Eigen::VectorXd& solution,
                                  const BMethodLevels& levels) {
  // The deck with the reading, as an adjustment would hold it, at the solution without it.
  AdjustmentResult at;
  at.unknowns = UnknownIndex(deck.network.stations.size(), deck.allocation);
  if (solution.size() != at.unknown_count())
    throw std::invalid_argument("one value per unknown of the deck expected");
  at.observations = observations(deck, at.unknowns);
  at.values = solution;
  at.a_priori_variance = deck.options.variance;
  at.degrees_of_freedom = at.observation_count() - at.unknown_count();
  for (const Observation& o : at.observations)
    at.weights.push_back(weight(o, deck.options.variance));

  const std::vector<ReadingLayout> layouts = reading_layout(deck.network, at.observations);
  const auto layout = std::find_if(layouts.begin(), layouts.end(),
                                   [&](const ReadingLayout& l) { return l.ref == ref; });
  if (layout == layouts.end())
    throw std::invalid_argument("the reading left out enters no difference");

  // One Gauss-Newton step from the solution: w = L_b - F(X^), dx = Q A'P w, e^ = w - A dx.
  const Cofactors cofactors = reading_cofactors(at);
  const LinearisedSystem system = system_at_solution(at);
  const std::vector<LinearisedRow>& rows = system.rows;
  const Eigen::VectorXd misclosures = -system.misclosures;
  Eigen::VectorXd gradient = Eigen::VectorXd::Zero(at.unknown_count());
  const double wpw = system.weighted_square_sum();
  for (std::size_t i = 0; i < at.observations.size(); ++i) {
    const LinearisedRow& row = rows[i];
    const double w = misclosures[static_cast<Eigen::Index>(i)];
    for (int k = 0; k < row.size; ++k)
      gradient[row.unknowns[k]] += at.weights[i] * row.partials[k] * w;
  }
  const Eigen::VectorXd step = cofactors.solve(gradient);

  const std::vector<std::size_t>& tested = layout->rows.observations;
  std::vector<LinearisedRow> own;
  for (std::size_t i : tested) own.push_back(rows[i]);
  const LocalRows local = local_rows(own);
  // e^ = w - A dx of each of the reading's rows, after the one step.
  ReadingEvidence evidence = reading_evidence(
      tested, [&](std::size_t i) { return at.weights[i]; },
      [&](std::size_t i) {
        const LinearisedRow& row = rows[i];
        double moved = 0.0;
        for (int k = 0; k < row.size; ++k) moved += row.partials[k] * step[row.unknowns[k]];
        return misclosures[static_cast<Eigen::Index>(i)] - moved;
      });
  evidence.residual_cofactors = residual_cofactors(
      local, evidence.weights, [&cofactors](int a, int b) { return cofactors.at(a, b); });
  const double vtpv = wpw - gradient.dot(step);  // the step's own V'PV, linear
  return test_reading(deck, *layout, at.observations, evidence,
                      {at.a_priori_variance, vtpv, at.degrees_of_freedom}, levels);
}

std::vector<ReadingRef> readings_on_lines(const Deck& deck, const std::vector<int>& lines) {
  std::vector<ReadingRef> refs;
  for (const int line : lines)
    if (line > 0)  // a deck made in memory, not read, has no lines
      for (std::size_t l = 0; l < deck.network.legs.size(); ++l)
        for (std::size_t k = 0; k < deck.network.legs[l].readings.size(); ++k)
          if (deck.network.legs[l].readings[k].line == line) refs.push_back({l, k});
  return refs;
}

}  // namespace inertc
