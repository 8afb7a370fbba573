#pragma once
/// \file study.hpp
/// The allocation study (thesis §3.3.1, §5.1, §5.3, Appendices 1-3, Table 3): the same deck
/// adjusted under many allocation schemes, the F-tests between nested schemes, the ranking by
/// minimum length relative accuracy from shifts, and a preferred allocation.
///
/// Two sources feed the same analysis: a deck's `*ST*` schemes, adjusted here (run_study), and
/// a table of prior results read from text (prior_results.hpp, `inertc --compare`). Which
/// pairs are nested comes from the allocations themselves with a deck (is_constraint_of), and
/// from the letters of Figure 2 without one (letters_nest). The F-test tables are laid out in
/// f_test_tables.hpp, the preferred allocation chosen in preferred_allocation.hpp.

#include <cstddef>
#include <optional>
#include <vector>

#include "inertc/deck/allocation.hpp"
#include "inertc/deck/deck.hpp"
#include "inertc/study/f_test_tables.hpp"
#include "inertc/study/preferred_allocation.hpp"
#include "inertc/study/study_row.hpp"

namespace inertc {

/// Whether a study keeps the adjusted stations of `scheme`: those with one letter in every
/// category (AAA, BBB, ..., FFF), which the thesis compared in Figures 24-35 (§5.4). Only
/// these, so that a study of 216 schemes on a large network does not hold 216 networks.
[[nodiscard]] bool keeps_stations(const SchemeCode& scheme);

/// How a study decided which pairs are nested.
enum class NestingBasis {
  Allocations,  ///< is_constraint_of on the allocations the deck's network gives
  Letters,      ///< the letters' nesting of Figure 2 (a table of prior results has no network)
};

struct Study {
  std::vector<StudyRow> rows;                ///< in the order of the `*ST*` records
  std::vector<StudyComparison> comparisons;  ///< every nested pair, fine in row order
  std::vector<FTestTable> tables;            ///< Appendix 2 tables 1-3, then Appendix 3 1-3
  std::vector<std::size_t> ranking;          ///< rows with a minimum shift, best first
  Preference preferred;                      ///< preference_reasons() words it
  NestingBasis basis = NestingBasis::Allocations;
  double alpha = 0.05;
  double wall_seconds = 0.0;  ///< wall time of all the schemes' adjustments
  int threads = 1;            ///< threads the adjustments ran on
  /// The study's own finest scheme: the row with the fewest degrees of freedom (the first of
  /// equals) that did not fail; none when every row failed.
  std::optional<std::size_t> finest;
  /// For each row, whether it lies in the confidence set of `finest` (confidence_set.hpp):
  /// its F-test against that scheme is not rejected at ALPHA (the finest itself: true);
  /// none when the row failed or is not nested in the finest (no F-test compares them).
  std::vector<std::optional<bool>> in_confidence_set;
};

/// True when `coarse` is a constraint of `fine` by the letters alone (Figure 2): in every
/// category the coarse letter equals the fine one or is reached from it along the arrows
/// A->B, A->C, A->D, A->E, A->F, B->D, B->F, C->D, C->E, C->F, D->F, E->F; a category off in
/// the fine scheme is off in the coarse one, and one off only in the coarse is constrained to 0.
[[nodiscard]] bool letters_nest(const SchemeCode& coarse, const SchemeCode& fine);

/// The analysis common to a deck's study and a table of prior results: the F-tests between
/// every nested pair of rows that did not fail (fine: fewer degrees of freedom), the Appendix 2
/// and 3 tables, the ranking by minimum shift and the preferred allocation, at level `alpha`.
[[nodiscard]] Study analyse_study(std::vector<StudyRow> rows, const NestingTest& nested,
                                  NestingBasis basis, double alpha);

/// The deck as it would be with `scheme` as its `*AS*`, without its study: `*PW*` records
/// naming a parameter number the scheme does not have are left out (a weight of "all
/// parameters" of a category is kept).
[[nodiscard]] Deck scheme_deck(const Deck& deck, const SchemeCode& scheme);

/// Adjusts the deck under each of its `*ST*` schemes (a copy of the deck with the scheme's
/// allocation; the deck's `*PW*` records are kept only if every parameter they name exists in
/// the scheme), on `threads` threads (0: available_threads()), and analyses the results with
/// is_constraint_of. A scheme whose adjustment fails is a failed row, with the reason.
[[nodiscard]] Study run_study(const Deck& deck, unsigned threads = 0);

/// Whether the schemes of a study share what does not depend on the allocation.
enum class SchemeReuse {
  /// study_context(): the lines computed once, no ordering figures per scheme, the nesting
  /// tested category by category (the default)
  Shared,
  None,  ///< each scheme adjusted and analysed as adjust(deck) would, nesting pair by pair
};
/// run_study with the reuse given; the rows agree to rounding either way.
[[nodiscard]] Study run_study(const Deck& deck, unsigned threads, SchemeReuse reuse);

}  // namespace inertc
