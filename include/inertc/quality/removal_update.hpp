#pragma once
/// \file removal_update.hpp
/// The reading tests of a deck without some of its readings, predicted from the adjustment
/// with all of them instead of adjusting again: the data snooping's rounds (SnoopRounds::Updated,
/// data_snooping.hpp) remove one suspect at a time, and each removal changes A'PA by a few rows.
///
/// The rows that go (a removed reading's differences; every difference of its leg when the
/// leg's first reading, its time origin, goes) and the rows that come (the merged difference
/// across the gap) form U and the signed weights S, so that the normal matrix without the
/// readings is N + U S U'. Its inverse is then Q - Q U (S^-1 + U'Q U)^-1 U'Q (Sherman, Morrison
/// and Woodbury), whose K = S^-1 + U'Q U has the order of the changed rows, not of N. The
/// solution moves by -Q' g' from the gradient g' = A'P v at the old solution, and each reading's
/// residual cofactors Q_vv' = P^-1 - A Q' A' take the update over its own unknowns only.
///
/// The prediction is the model linearised at the solution with all readings (eq. 3.2 is not
/// linear: it multiplies the system parameters with coordinate differences), so its figures
/// differ from an adjustment's by the model's curvature: Prediction::nonlinearity measures it,
/// and the caller adjusts instead when it is large.
///
/// Reference: Golub and Van Loan, Matrix Computations, the Sherman-Morrison-Woodbury formula.

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <vector>

#include "inertc/adjustment/adjustment.hpp"
#include "inertc/deck/deck.hpp"
#include "inertc/quality/reading_tests.hpp"
#include "inertc/quality/testing_theory.hpp"
#include "inertc/quality/variance_components.hpp"

namespace inertc {

/// The low-rank update of an adjustment for the removal of readings. Made once per base
/// adjustment; each call predicts the deck it is given, which must be the base deck without some
/// readings (the same stations, legs and allocation). Successive calls may remove more readings:
/// the update keeps its steps, and each call adds only the rows that changed since the last.
/// The references it is made with must outlive it. Not for concurrent calls.
class RemovalUpdate {
 public:
  /// `base` is the adjustment of `deck` with `model`; `cofactors` its Q (reading_cofactors()).
  /// The predicted tests run on up to `threads` threads (0: available_threads()).
  RemovalUpdate(const Deck& deck, const AdjustmentResult& base, const Cofactors& cofactors,
                const VarianceModel& model, unsigned threads = 0);
  RemovalUpdate(RemovalUpdate&&) noexcept;
  RemovalUpdate& operator=(RemovalUpdate&&) noexcept;
  ~RemovalUpdate();

  /// What the adjustment of the deck without the readings would give, to first order.
  struct Prediction {
    ReadingTests tests;      ///< of the readings only (no difference tests), at `levels`
    Eigen::VectorXd values;  ///< the unknowns, in the base's order and units
    double vtpv = 0.0;       ///< V'PV
    int degrees_of_freedom = 0;
    /// The largest difference between a residual at the predicted solution and its linear
    /// prediction, in standard errors: how far the linearisation is from holding.
    double nonlinearity = 0.0;
    /// The same, over each reading's own difference rows (parallel to tests.readings): where
    /// the linearisation holds although it fails elsewhere (SnoopRounds::Batched).
    std::vector<double> reading_nonlinearity;
  };

  /// Nothing when the removal changes the unknowns (a station or a parameter loses its last
  /// observation), changes more rows than an update is cheaper for, or leaves the update
  /// singular: the caller adjusts instead.
  [[nodiscard]] std::optional<Prediction> operator()(const Deck& without,
                                                     const BMethodLevels& levels) const;

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace inertc
