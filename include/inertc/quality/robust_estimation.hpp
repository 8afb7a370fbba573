#pragma once
/// \file robust_estimation.hpp
/// Robust estimation at the reading (`ESTIMATOR=HUBER` or `DANISH`): iteratively reweighted
/// least squares in which each reading's weight follows from its q = 3 statistic T
/// (reading_tests.hpp), the unit in which an inertial survey's blunders happen. It is printed
/// beside least squares (listing section 13A, JSON `robust`), never instead of it: the
/// positions printed stay least squares'.
///
/// The iteration. It starts from the least squares adjustment with every weight 1. Each
/// iteration tests every reading in the adjustment in hand and gives it the weight w = f(T)
/// (robust_weight()); the rows of a difference are then weighted by p0 times the weights of the
/// readings it joins (a difference enters the tests of both its readings), p0 the a-priori
/// weight (with VCE=, the estimated one), and the deck is adjusted again by Gauss-Newton from
/// the solution in hand. It stops when no weight changes by more than kRobustWeightChange, or
/// after kRobustIterations.
///
/// The statistic. T of reading j is its test in the adjustment in hand with j itself put back
/// at full weight: its rows weighted by p0 times the weights of the other readings only. So a
/// reading is judged by the readings around it as they are weighted now, never by its own
/// down-weighting (which would shrink its own T and undo it), and a neighbour of a blunder,
/// whose shared difference carries the blunder's small weight, is judged on its other
/// difference. That adjustment differs from the one in hand by the weights of j's 3 or 6 rows
/// alone, so it needs no adjustment of its own: with H = A Q A' on those rows (Q from the
/// adjustment in hand) and dP the weights added, the misclosures there become
/// (I + H dP)^-1 e^ and A Q A' becomes H (I + dP H)^-1 (Sherman-Morrison-Woodbury), exact for
/// the linearised model. In the first iteration dP = 0 and T is the reading test of least
/// squares itself.
///
/// Neighbours. A blunder raises the T of the readings beside it too (they share a difference
/// with it). Down-weighted together, they would leave the blunder without the differences that
/// show it, and all would return to weight 1 in the next iteration, and so on, alternating. So
/// of readings sharing a difference that rise above c^2 from weight 1 in the same iteration,
/// only the one with the larger T falls then; the others are judged again in the next
/// iteration, with it down-weighted (as the snooping removes one suspect a round, but locally).
///
/// The weight functions, with s = sqrt(T) the length of the reading's standardised misclosure
/// (T ~ chi-square(3) without a blunder) and c^2 the critical value of the reading test at the
/// level in force (DetectionLevel::in_force.critical_q: SNOOPLEVEL=, ALPHAF=), so that a
/// reading the test accepts keeps its full weight:
///  - HUBER: w = min(1, c / s), Huber's psi(s)/s (Huber 1964, "Robust estimation of a location
///    parameter", Ann. Math. Statist. 35; Huber 1981, "Robust Statistics", Wiley), applied, as
///    for multivariate M-estimates (Huber 1981, ch. 8), to the length of the q = 3 vector. It
///    bounds a blunder's influence but never removes it: a reading of 5 MDB keeps about c /
///    (5 sqrt(lambda0)), some 0.18 at the family-wise level of 481 readings (lambda0 = 27.2).
///  - DANISH: w = 1 for T <= c^2, w = exp(1 - T / c^2) beyond: the exponential decay of the
///    Danish method (Krarup, Juhl and Kubik 1980, "Goetterdaemmerung over least squares
///    adjustment", 14th ISP Congress, Hamburg; Kubik, Weng and Frederiksen 1985, "Oh, gross
///    errors!", Australian Journal of Geodesy, Photogrammetry and Surveying 42), here on T and
///    continuous at c^2. w = 0.1 at T = 3.3 c^2: a reading of 2 MDB or more (T about 4 lambda0,
///    lambda0 > c^2) falls below 0.1; a reading of a deck without blunders exceeds c^2 with
///    probability ALPHAF over the whole deck and 3.3 c^2 practically never.
/// No weight falls below kRobustWeightFloor, so that the normal equations stay regular.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "inertc/adjustment/adjustment.hpp"
#include "inertc/deck/deck.hpp"
#include "inertc/deck/options.hpp"
#include "inertc/quality/data_snooping.hpp"
#include "inertc/quality/reading_tests.hpp"
#include "inertc/quality/testing_theory.hpp"
#include "inertc/quality/variance_components.hpp"

namespace inertc {

/// The most iterations of the reweighting.
inline constexpr int kRobustIterations = 20;
/// The reweighting has converged when no reading's weight changes by more than this.
inline constexpr double kRobustWeightChange = 1e-3;
/// The least weight a reading is given.
inline constexpr double kRobustWeightFloor = 1e-6;

/// The weight of a reading with statistic `statistic` (T, chi-square(3) without a blunder) under
/// `estimator`, `critical` the critical value c^2 of T (> 0). 1 for LSQ and for T <= c^2.
[[nodiscard]] double robust_weight(Estimator estimator, double statistic, double critical);

/// One iteration: the statistics of the adjustment in hand and the weights they give.
struct RobustIteration {
  int number = 0;               ///< 1-based; 1 tests the least squares adjustment
  int down_weighted = 0;        ///< readings given a weight below 1
  double largest_change = 0.0;  ///< largest change of a reading's weight from the iteration before
  double vtpv = 0.0;            ///< V'PV of the adjustment tested, with its weights
};

/// A reading the robust estimation down-weighted.
struct RobustReading {
  ReadingRef ref;
  int line = 0;  ///< deck line of its card
  std::string sequence;
  int ssn = 0;
  int leg_number = 0;
  double weight = 1.0;     ///< its final weight, kRobustWeightFloor to 1
  double statistic = 0.0;  ///< T of the last iteration (with the reading at full weight)
  /// Its estimated blunder nabla^ in that test, metres north, east, up.
  Eigen::Vector3d blunder = Eigen::Vector3d::Zero();
  bool also_suspect = false;  ///< also named suspect by the iterated data snooping
};

/// The robust estimation of a deck.
struct RobustResult {
  Estimator estimator = Estimator::Lsq;
  double critical = 0.0;  ///< c^2, the T above which a weight falls below 1
  int tested = 0;         ///< testable readings (the others keep weight 1)
  bool converged = false;
  std::string stopped;  ///< why it stopped before converging, if it did
  std::vector<RobustIteration> iterations;
  std::vector<RobustReading> readings;  ///< weight below 1, legs and readings in deck order
  /// The largest horizontal and vertical difference of an adjusted station position, robust
  /// minus least squares, metres, and the stations (SSN) they are at (0 for none).
  double largest_horizontal_shift = 0.0;
  int largest_horizontal_ssn = 0;
  double largest_vertical_shift = 0.0;
  int largest_vertical_ssn = 0;
  double vtpv = 0.0;  ///< V'PV of the last adjustment, with its weights
};

/// The robust estimation of `deck` by `estimator`, from its least squares adjustment `lsq`
/// (Full detail: observation statistics and the readings' cofactors) with the variance model
/// `model`, the reading tests judged at `levels` (the level in force), `suspects` the
/// snooping's (for RobustReading::also_suspect). LSQ gives an empty result.
[[nodiscard]] RobustResult robust_estimate(const Deck& deck, const AdjustmentResult& lsq,
                                           Estimator estimator, const BMethodLevels& levels,
                                           const VarianceModel& model = {},
                                           const std::vector<Suspect>& suspects = {});

}  // namespace inertc
