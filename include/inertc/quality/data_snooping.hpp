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

#include "inertc/adjustment/adjustment.hpp"
#include "inertc/adjustment/statistics.hpp"
#include "inertc/deck/deck.hpp"
#include "inertc/quality/reading_tests.hpp"
#include "inertc/quality/variance_components.hpp"
#include "inertc/solve/progress.hpp"

namespace inertc {

/// A reading found suspect, as its card stands in the deck given to snoop().
struct Suspect {
  ReadingRef ref;
  int line = 0;
  std::string sequence;
  int ssn = 0;
  int leg_number = 0;
  int round = 0;             ///< 1 for the first suspect
  double statistic = 0.0;    ///< T_q in the round it was found
  double critical = 0.0;     ///< BMethodLevels::critical_q
  double f_statistic = 0.0;  ///< its F form
  /// P(chi-square(3) > statistic): the probability of so large a T_q in one reading without
  /// a blunder; and for the list, 1 - (1 - p_value)^m over the m readings tested (Sidak).
  double p_value = 0.0;
  double p_value_family = 0.0;
  Eigen::Vector3d blunder = Eigen::Vector3d::Zero();  ///< estimated, metres north, east, up
  /// Standard deviation of the estimated blunder, metres north, east, up: sigma0 sqrt of the
  /// diagonal of M^-1 (reading_tests.hpp), the a-priori covariance of nabla^.
  Eigen::Vector3d blunder_sd = Eigen::Vector3d::Zero();
  /// A far reading left out before the snooping, because the deck with it did not converge,
  /// and tested back in (left_out_readings.hpp): its T_q is that of the deck with it,
  /// linearised at the solution without it.
  bool left_out = false;
};

/// An adjustment's figures as the summary compares them.
[[nodiscard]] CleanedSummary summary_of(const AdjustmentResult& result);

struct SnoopingResult {
  DetectionLevel level;            ///< the level the suspects are named at
  ReadingTests tests;              ///< of the adjustment given (all readings), at that level
  CleanedSummary all_readings;     ///< that adjustment's figures
  ExternalReliabilities external;  ///< of the adjustment given, by Options::external
  std::vector<Suspect> suspects;   ///< most suspect first
  /// Readings above the per-reading level (DetectionLevel::per_reading) but not at the level
  /// in force, in the adjustment without the suspects (the last round), largest T_q first;
  /// `round` is 0. Under SNOOPLEVEL=READING none.
  std::vector<Suspect> flagged;
  int suspect_limit = 0;  ///< the most suspects the rounds may name (suspect_limit())
  /// Why the snooping stopped with a reading still rejected (its removal would leave the
  /// adjustment undetermined, or no degrees of freedom); empty when no reading is rejected.
  std::string stopped;
  std::optional<Deck> cleaned_deck;         ///< the deck without the suspects' cards, if any
  std::optional<AdjustmentResult> cleaned;  ///< its adjustment, with the same weights model
  std::optional<CleanedSummary> cleaned_summary;
  int adjustments = 0;  ///< adjustments the rounds made (SnoopRounds: one per round or fewer)
};

/// The fewest suspects the snooping may name before it stops (SNOOPMAX=AUTO).
inline constexpr int kSnoopRounds = 50;

/// The most suspects the snooping names: SNOOPMAX= when the deck gives it, else the larger
/// of kSnoopRounds and 5 % of the `tested` readings, so that the limit grows with the survey
/// (a survey with more blunders than that is to be reobserved, not snooped).
[[nodiscard]] int suspect_limit(const Options& options, int tested);

/// How a round finds the tests of the deck without one more reading.
enum class SnoopRounds {
  /// As Updated, but a round whose removal the update cannot predict within the gate (the
  /// removal Updated adjusts for) names more suspects before it adjusts, all of them in that
  /// round: the next is the most significant reading of the update's prediction of the deck
  /// without the round's suspects so far, and it joins when the readings it could be confused
  /// with do not interact with them. The criterion: the linearisation holds (nonlinearity at
  /// most 1e-4 standard errors, the gate of a predicted round) at the candidate's own difference
  /// rows and at those of every reading whose predicted T_q is a quarter of the candidate's or
  /// more. The candidate's statistics and its rank are then as sure as a predicted round's (its
  /// figures agree with one removal a round's to 1e-5 relative); the readings where the
  /// linearisation fails, near the round's earlier removals, are those the removals reach, and
  /// their T_q is too far below (half the square root) for their nonlinearity to close. The
  /// round ends with one adjustment of the deck without all its suspects. It names the suspects
  /// of Updated in the same order (the tests compare them on every test deck; the estimated
  /// blunders of a round's later suspects agree to 1e-4 relative), with fewer adjustments where
  /// blunders far apart each move the solution by decimetres: on a 70 x 70 grid with 20 blunders
  /// of 10 MDB, Updated made 21 rounds and 6 adjustments in 33.9 s, Batched 10 rounds and one
  /// adjustment in 10.7 s (tests/bench/bench_snoop_batching.cpp measures both). Where every
  /// removal is predicted (a model that barely curves), both are the same rounds.
  Batched,
  /// From the adjustment with all readings, by a low-rank update of its cofactors: the rows the
  /// removals take away and the merged differences they add change A'PA by U S U', so
  /// Q' = Q - Q U (S^-1 + U'QU)^-1 U'Q (Sherman-Morrison-Woodbury) and the solution moves by
  /// -Q' g' (the gradient g' of the changed rows at the old solution). Each round applies only
  /// its own step, the rows that changed since the round before, to the previous round's Q', so
  /// a round costs the same whether it is the first or the fiftieth. This is the changed
  /// model linearised at the old solution: its statistics agree with the re-adjusted rounds'
  /// to 1e-5 relative (data/arizona.dat: 1.5e-7). A removal whose residuals at the predicted
  /// solution leave the linear prediction by more than 1e-4 standard errors (a blunder that
  /// moves the solution by decimetres) is adjusted instead. The rounds end with one
  /// adjustment of the cleaned deck; if its solution is farther than CONVERGE from the
  /// predicted one, the rounds go on from it.
  ///
  /// A round removes one reading (Batched takes several where that saves an adjustment).
  Updated,
  /// Each round adjusts the deck without the reading again and factors its cofactors again:
  /// the plain method, several times slower; the tests compare the two.
  Readjusted,
};

/// Snoops `deck`, whose adjustment (Full detail, with the variance model `model`) is `result`.
/// With Options::snoop == SnoopMode::Off only the tests and reliability of `result` are made.
/// `progress` hears the tests, the reliability and each round begin (progress.hpp). The
/// rounds' predicted tests run on up to `threads` threads (0: available_threads()).
[[nodiscard]] SnoopingResult snoop(const Deck& deck, const AdjustmentResult& result,
                                   const VarianceModel& model = {},
                                   SnoopRounds rounds = SnoopRounds::Batched,
                                   const ProgressSink& progress = {}, unsigned threads = 0);

/// The suspect that the test `test` names in round `round` at `levels`, with the a-priori
/// variance of unit weight `variance` and `tested` readings in the list (for its family-wise
/// p-value); `ref` is where its card stands in the deck the caller keeps.
[[nodiscard]] Suspect suspect_from(const ReadingTest& test, ReadingRef ref, int round,
                                   const BMethodLevels& levels, double variance, int tested);

/// The deck with the reading `ref` removed from its leg.
[[nodiscard]] Deck without_reading(const Deck& deck, ReadingRef ref);
/// `deck` without the readings `refs` (any order, each once however often given).
[[nodiscard]] Deck without_readings(const Deck& deck, std::vector<ReadingRef> refs);

}  // namespace inertc
