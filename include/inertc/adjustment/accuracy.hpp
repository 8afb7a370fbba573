#pragma once
/// \file accuracy.hpp
/// The accuracy analysis of one adjustment (thesis §3.3.3, §5.3, Table 3): the length relative
/// accuracies of every directly connected line between stations of known (`*80*`) coordinates,
/// and their minima with the FGCC order and class they reach. The adapter between the
/// adjustment (AdjustmentResult) and the pure functions of length_relative_accuracy.hpp.
///
/// Units: radians (longitude positive east), radians^2, metres.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "inertc/adjustment/adjustment.hpp"
#include "inertc/adjustment/length_relative_accuracy.hpp"
#include "inertc/deck/deck.hpp"

namespace inertc {

/// One line with its accuracies.
struct LineResult {
  Line line;
  LineAccuracy accuracy;
};

/// A line whose accuracy cannot be computed (coincident adjusted ends, a covariance that gives
/// its length a negative variance), with the reason in words.
struct UnevaluatedLine {
  Line line;
  std::string reason;
};

/// Every line's accuracies, in the order of directly_connected_lines(), and their minima.
struct AccuracyAnalysis {
  std::vector<LineResult> lines;
  std::vector<UnevaluatedLine> unevaluated;  ///< left out of `lines` and of the minima
  std::optional<AccuracySummary> summary;    ///< none without lines
  double posterior_factor = 1.0;             ///< sigma0_hat / sigma0 used for 3 sigma
  /// Cofactor columns solved for because an entry of a line's 4x4 block was off the factor's
  /// pattern (0 when every block lies on it, as it does when the two stations share a reading).
  int columns_solved = 0;
};

/// sigma0_hat / sigma0: the square root of the variance of unit weight (eq. 3.9) over the
/// a-priori variance. Without degrees of freedom there is no estimate, and 1 is used: the
/// 3 sigma level then rests on the a-priori variance.
[[nodiscard]] double posterior_factor(const AdjustmentResult& result);

/// Covariance sigma0^2 Q of the adjusted (phi1, lambda1, phi2, lambda2) of a line, radians^2,
/// cross-covariances included (eq. 3.10). `columns_solved` as in Cofactors::block().
[[nodiscard]] Eigen::Matrix4d line_covariance(const AdjustmentResult& result, const Line& line,
                                              int* columns_solved = nullptr);

/// The adjusted, preliminary (`*80*`) positions and the covariance of a line's two ends.
[[nodiscard]] LineCoordinates line_coordinates(const Deck& deck, const AdjustmentResult& result,
                                               const Line& line, int* columns_solved = nullptr);

/// The length relative accuracies of every directly connected line of the deck's network, on
/// the deck's ellipsoid, from an adjustment of that deck.
[[nodiscard]] AccuracyAnalysis analyse_accuracy(const Deck& deck, const AdjustmentResult& result);
/// The same for `lines`, directly_connected_lines(deck.network) computed once (the schemes of a
/// study share them, study_context.hpp).
[[nodiscard]] AccuracyAnalysis analyse_accuracy(const Deck& deck, const AdjustmentResult& result,
                                                const std::vector<Line>& lines);

}  // namespace inertc
