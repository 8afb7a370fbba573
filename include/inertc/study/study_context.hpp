#pragma once
/// \file study_context.hpp
/// What the schemes of one allocation study share (thesis §4.1, §4.3.1). Every scheme
/// adjusts the same readings of the same stations; only the parameter columns of the normal
/// matrix change. Computed once per deck, before the schemes run in parallel, and read-only
/// afterwards, so that the workers share it without locks.
///
/// What is reused: the ordering method (AMD, below), the directly connected lines (§3.3.3),
/// and the nesting of the schemes, tested category by category (study.cpp); each scheme also
/// skips the profile figures of listing section 3. What is not: the ordering of the stations,
/// because a per-leg parameter touches stations spread over the network and only an ordering
/// of each scheme's whole graph interleaves them well; nor, yet, the pattern of N, whose
/// station columns are the same in every scheme. tests/bench/bench_study.cpp has the
/// measurements behind these choices.

#include <vector>

#include "inertc/adjustment/length_relative_accuracy.hpp"
#include "inertc/deck/deck.hpp"
#include "inertc/solve/ordering.hpp"

namespace inertc {

struct StudyContext {
  /// The ordering every scheme's adjustment uses: CHOLMOD's AMD, whatever the deck's ORDER=.
  /// A scheme's results do not depend on the ordering (the tests hold every ORDER to 1e-9),
  /// the study lists no ordering figures, and AMD computes an ordering of about the same fill
  /// in about half of Banker's time (bench_study.cpp). ORDER= governs the deck's main
  /// adjustment, whose section 3 shows it.
  Ordering ordering;
  /// directly_connected_lines(deck.network).
  std::vector<Line> lines;
};

/// The context of a deck's study.
[[nodiscard]] StudyContext study_context(const Deck& deck);

}  // namespace inertc
