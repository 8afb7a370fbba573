#pragma once
/// \file data_snooping.hpp
/// Iterated data snooping at the reading (Baarda 1968, extended to the q = 3 test of a
/// reading): test every reading (reading_tests.hpp); the reading with the largest T_q above its
/// critical value is the suspect; remove its card, adjust again, test again, until no reading
/// is rejected. Removing a card leaves the difference from the reading before it to the one
/// after it (eq. 3.2 adds up along a leg), with the deck's standard errors.

#include <optional>
#include <string>
#include <vector>

#include "inertc/adjustment.hpp"
#include "inertc/deck.hpp"
#include "inertc/reading_tests.hpp"
#include "inertc/variance_components.hpp"

namespace inertc {

/// A reading found suspect, as its card stands in the deck given to snoop().
struct Suspect {
  ReadingRef ref;
  int line = 0;
  std::string sequence;
  int ssn = 0;
  int leg_number = 0;
  int round = 0;                                      ///< 1 for the first suspect
  double statistic = 0.0;                             ///< T_q in the round it was found
  double critical = 0.0;                              ///< BMethodLevels::critical_q
  double f_statistic = 0.0;                           ///< its F form
  Eigen::Vector3d blunder = Eigen::Vector3d::Zero();  ///< estimated, metres north, east, up
};

/// The adjustment without the suspects, in figures.
struct CleanedSummary {
  int degrees_of_freedom = 0;
  double vtpv = 0.0;
  std::optional<double> variance_of_unit_weight;
  std::optional<ChiSquareTest> chi_square;
};

struct SnoopingResult {
  ReadingTests tests;                         ///< of the adjustment given (all readings)
  CleanedSummary all_readings;                ///< that adjustment's figures
  std::vector<ExternalReliability> external;  ///< same order as tests.readings
  std::vector<Suspect> suspects;              ///< most suspect first
  /// Why the snooping stopped with a reading still rejected (its removal would leave the
  /// adjustment undetermined, or no degrees of freedom); empty when no reading is rejected.
  std::string stopped;
  std::optional<Deck> cleaned_deck;         ///< the deck without the suspects' cards, if any
  std::optional<AdjustmentResult> cleaned;  ///< its adjustment, with the same weights model
  std::optional<CleanedSummary> cleaned_summary;
};

/// The largest number of suspects snooping removes.
inline constexpr int kSnoopRounds = 50;

/// Snoops `deck`, whose adjustment (Full detail, with the variance model `model`) is `result`.
/// With Options::snoop == SnoopMode::Off only the tests and reliability of `result` are made.
[[nodiscard]] SnoopingResult snoop(const Deck& deck, const AdjustmentResult& result,
                                   const VarianceModel& model = {});

/// The deck with the reading `ref` removed from its leg.
[[nodiscard]] Deck without_reading(const Deck& deck, ReadingRef ref);

}  // namespace inertc
