#pragma once
/// \file preferred_allocation.hpp
/// The preferred allocation of a study (thesis §5.1: "the coarsest scheme not significantly
/// worse than a finer one"): the decision, as data (choose_preferred), and the sentences that
/// give its reasons (preference_reasons), apart so that the rule can be tested without its
/// wording and the wording changed without the rule.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "inertc/study/study_row.hpp"

namespace inertc {

/// A candidate the rule did not move to: an F-test rejects it at ALPHA.
struct RejectedCandidate {
  std::size_t scheme = 0;      ///< index into Study::rows
  std::size_t comparison = 0;  ///< index into Study::comparisons: the test that rejects it
};

/// What the rule did with one group.
struct GroupStep {
  int group = 0;         ///< 0-2 for groups 1-3 (kGroupNames)
  std::size_t from = 0;  ///< the current scheme before the step (index into Study::rows)
  std::size_t to = 0;    ///< after it: `from` when no candidate was acceptable
  /// The F-test (index into Study::comparisons) that accepted the move to `to`, against the
  /// finest scheme or, when `to` is not a constraint of it, against `from`; none: no move.
  std::optional<std::size_t> accepted;
  std::vector<RejectedCandidate> rejected;  ///< finest first
};

/// The preferred allocation and why, as data (the rule is documented at choose_preferred).
struct Preference {
  /// The finest scheme the rule started from (index into Study::rows); none when every
  /// scheme failed, and then there are no steps and no preferred scheme.
  std::optional<std::size_t> finest;
  std::vector<GroupStep> steps;       ///< groups 1, 2, 3 in turn
  std::optional<std::size_t> scheme;  ///< index into Study::rows; none: nothing to choose
  /// Schemes nested with the preferred one whose F-test against it is not rejected at ALPHA:
  /// the F-tests cannot tell them apart from it (indices into Study::rows, ascending).
  std::vector<std::size_t> indistinguishable;
};

/// The preferred allocation, from the study's rows and its F-tests between nested pairs
/// (each already decided at ALPHA). The rule:
///  1. Start from the finest scheme that did not fail (fewest degrees of freedom; the first
///     in the study on a tie).
///  2. For groups 1, 2, 3 in turn, each once (a single pass: a move in a later group does not
///     reopen an earlier one), the candidates are the F-tests from the current scheme to a
///     scheme that differs from it only in that group's categories, so a constraint of it
///     with more degrees of freedom; they are taken finest first. A candidate is rejected
///     when its F-test against the finest scheme rejects H0 (against the current one when it
///     is not a constraint of the finest), or when its F-test against a candidate of the
///     same group accepted before it rejects H0. Move to the acceptable candidate with the
///     most degrees of freedom (on a tie the lower probability of rejection, then the first
///     in the study); with none, keep the current scheme.
///  3. The schemes with an F-test against the result, either way, that does not reject H0
///     are indistinguishable from it.
/// One group at a time is the thesis' reading of Appendix 2 (§5.1.1). Testing against the
/// finest scheme rather than the current one tests all the constraints accepted so far
/// together, with the variance of unit weight of the model that has none of them: a chain of
/// separate tests at ALPHA would reject a true constraint about once in 1/ALPHA steps each.
/// The test against a finer acceptable candidate catches what one against the finest scheme,
/// diluted over more parameters, can miss.
[[nodiscard]] Preference choose_preferred(const std::vector<StudyRow>& rows,
                                          const std::vector<StudyComparison>& comparisons);

/// The reasons for `preference`, one sentence per step taken, in mixed case (the listing
/// prints them in capitals, section 11): where the rule started, what each group moved to or
/// why it stayed, and the preferred scheme with those the F-tests cannot tell from it.
/// `rows`, `comparisons` and `alpha` are those the preference was decided on.
[[nodiscard]] std::vector<std::string> preference_reasons(
    const Preference& preference, const std::vector<StudyRow>& rows,
    const std::vector<StudyComparison>& comparisons, double alpha);

}  // namespace inertc
