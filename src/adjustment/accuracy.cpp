#include "inertc/adjustment/accuracy.hpp"

#include <array>
#include <cmath>
#include <stdexcept>

namespace inertc {

double posterior_factor(const AdjustmentResult& result) {
  if (!result.variance_of_unit_weight) return 1.0;
  return std::sqrt(*result.variance_of_unit_weight / result.a_priori_variance);
}

Eigen::Matrix4d line_covariance(const AdjustmentResult& result, const Line& line,
                                int* columns_solved) {
  const std::array<int, 4> unknowns{result.unknowns.station(line.from, Component::Latitude),
                                    result.unknowns.station(line.from, Component::Longitude),
                                    result.unknowns.station(line.to, Component::Latitude),
                                    result.unknowns.station(line.to, Component::Longitude)};
  const Eigen::MatrixXd q = result.cofactors.block(unknowns, columns_solved);
  return result.a_priori_variance * Eigen::Matrix4d(q);
}

LineCoordinates line_coordinates(const Deck& deck, const AdjustmentResult& result, const Line& line,
                                 int* columns_solved) {
  const Station& from = deck.network.stations[line.from];
  const Station& to = deck.network.stations[line.to];
  LineCoordinates c;
  c.adjusted_from = {result.station_value(line.from, Component::Latitude),
                     result.station_value(line.from, Component::Longitude)};
  c.adjusted_to = {result.station_value(line.to, Component::Latitude),
                   result.station_value(line.to, Component::Longitude)};
  c.preliminary_from = {from.latitude, from.longitude};
  c.preliminary_to = {to.latitude, to.longitude};
  c.covariance = line_covariance(result, line, columns_solved);
  return c;
}

AccuracyAnalysis analyse_accuracy(const Deck& deck, const AdjustmentResult& result) {
  return analyse_accuracy(deck, result, directly_connected_lines(deck.network));
}

AccuracyAnalysis analyse_accuracy(const Deck& deck, const AdjustmentResult& result,
                                  const std::vector<Line>& lines) {
  AccuracyAnalysis analysis;
  analysis.posterior_factor = posterior_factor(result);
  std::vector<LineAccuracy> accuracies;
  for (const Line& line : lines) {
    int solved = 0;
    const LineCoordinates c = line_coordinates(deck, result, line, &solved);
    analysis.columns_solved += solved;
    try {
      analysis.lines.push_back({line, line_accuracy(deck.ellipsoid, c, analysis.posterior_factor)});
    } catch (const CoincidentLineEnds& e) {
      // Adjusted ends that coincide have no length and no direction: the line is named with
      // the reason (section 9), not fatal, and left out of the minima.
      analysis.unevaluated.push_back({line, e.what()});
      continue;
    }
    accuracies.push_back(analysis.lines.back().accuracy);
  }
  analysis.summary = summarize_accuracies(accuracies);
  return analysis;
}

}  // namespace inertc
