#pragma once
/// \file study.hpp
/// The allocation study (thesis §3.3.1, §5.1, §5.3, Appendices 1-3, Table 3): the same deck
/// adjusted under many allocation schemes, the F-tests between nested schemes, the ranking by
/// minimum length relative accuracy from shifts, and a preferred allocation.
///
/// Two sources feed the same analysis: a deck's `*ST*` schemes, adjusted here (run_study), and
/// a table of prior results read from text (read_prior_results, `inertc --compare`). Which
/// pairs are nested comes from the allocations themselves with a deck (is_constraint_of), and
/// from the letters of Figure 2 without one (letters_nest).

#include <cstddef>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "inertc/adjustment_report.hpp"
#include "inertc/allocation.hpp"
#include "inertc/deck.hpp"
#include "inertc/length_relative_accuracy.hpp"
#include "inertc/statistics.hpp"

namespace inertc {

/// The worst line of a scheme by length shift (§5.3, Table 3).
struct MinimumShift {
  Line line;                 ///< stations of the line (indices into Network::stations)
  double length = 0.0;       ///< adjusted geodesic length, metres
  double shift = 0.0;        ///< adjusted minus preliminary length, metres
  RelativeAccuracy ratio;    ///< 1:(length / |shift|)
  double three_sigma = 0.0;  ///< a-posteriori 3 sigma of the length, metres (Table 3's 3 sigma-hat)
};

/// One scheme of a study: an Appendix 1 row.
struct StudyRow {
  SchemeCode scheme;
  std::string code;  ///< three letters for a group code, else nine
  /// The adjustment could not be made (singular, diverged, not converged); `failure` says why
  /// and the numbers below are meaningless.
  bool failed = false;
  std::string failure;
  int parameters = 0;  ///< system parameters of the allocation
  int degrees_of_freedom = 0;
  double vtpv = 0.0;                              ///< V'PV
  std::optional<double> variance_of_unit_weight;  ///< V'PV / DF (eq. 3.9)
  std::optional<ChiSquareTest> chi_square;        ///< §3.3.4; none from a table of prior results
  std::optional<MinimumShift> min_shift;          ///< none without lines, or from a table
  double seconds = 0.0;                           ///< wall time of this scheme's adjustment
  /// The adjusted stations, for the schemes keeps_stations() names (else empty): the plots
  /// draw them (Figures 24-35) from here rather than adjusting the schemes again.
  std::vector<AdjustedStation> stations;
};

/// Whether a study keeps the adjusted stations of `scheme`: those with one letter in every
/// category (AAA, BBB, ..., FFF), which the thesis compared in Figures 24-35 (§5.4). Only
/// these, so that a study of 216 schemes on a large network does not hold 216 networks.
[[nodiscard]] bool keeps_stations(const SchemeCode& scheme);

/// One F-test between two schemes of the study (§3.3.1): `coarse` is a constraint of `fine`.
struct StudyComparison {
  std::size_t fine = 0;    ///< index into Study::rows
  std::size_t coarse = 0;  ///< index into Study::rows
  FTest test;
};

/// A cell of an Appendix 2 or 3 table.
struct FTestCell {
  enum class Status {
    Tested,      ///< both schemes adjusted, nested: `comparison` is the test
    Missing,     ///< a scheme of the cell is not in the study, or its adjustment failed
    NotNested,   ///< the coarse allocation is not a constraint of the fine one here
    Equivalent,  ///< the two allocations have equal degrees of freedom: nothing to test
  };
  Status status = Status::Missing;
  std::optional<std::size_t> comparison;  ///< index into Study::comparisons
  std::string fine;                       ///< code of the fine scheme of the cell
  std::string coarse;
};

/// A table laid out as in Appendix 2 (one group varied) or Appendix 3 (two groups varied
/// together): rows the twelve comparisons of Figure 2, columns the six allocations of the
/// groups held fixed.
struct FTestTable {
  int appendix = 2;
  int number = 1;                             ///< 1-3 within the appendix
  std::string title;                          ///< "S1 S4 - GROUP 1"
  std::vector<std::string> rows;              ///< "A-- : B--"
  std::vector<std::string> columns;           ///< "-AA"
  std::vector<std::vector<FTestCell>> cells;  ///< [row][column]
};

/// The preferred allocation and why (the rule is documented at choose_preferred).
struct Preference {
  std::optional<std::size_t> scheme;  ///< index into Study::rows; none: nothing to choose
  std::vector<std::string> reasons;   ///< sentences, in the order of the steps taken
  /// Schemes nested with the preferred one whose F-test against it is not rejected at ALPHA:
  /// the F-tests cannot tell them apart from it (indices into Study::rows).
  std::vector<std::size_t> indistinguishable;
};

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
  Preference preferred;
  NestingBasis basis = NestingBasis::Allocations;
  double alpha = 0.05;
  double wall_seconds = 0.0;  ///< wall time of all the schemes' adjustments
  int threads = 1;            ///< threads the adjustments ran on
};

/// True when `coarse` is a constraint of `fine` by the letters alone (Figure 2): in every
/// category the coarse letter equals the fine one or is reached from it along the arrows
/// A->B, A->C, A->D, A->E, A->F, B->D, B->F, C->D, C->E, C->F, D->F, E->F; a category off in
/// the fine scheme is off in the coarse one, and one off only in the coarse is constrained to 0.
[[nodiscard]] bool letters_nest(const SchemeCode& coarse, const SchemeCode& fine);

/// Which pairs are nested: nested(coarse, fine) over indices into the rows.
using NestingTest = std::function<bool(std::size_t coarse, std::size_t fine)>;

/// The analysis common to a deck's study and a table of prior results: the F-tests between
/// every nested pair of rows that did not fail (fine: fewer degrees of freedom), the Appendix 2
/// and 3 tables, the ranking by minimum shift and the preferred allocation, at level `alpha`.
[[nodiscard]] Study analyse_study(std::vector<StudyRow> rows, const NestingTest& nested,
                                  NestingBasis basis, double alpha);

/// The preferred allocation (§5.1: "the coarsest scheme not significantly worse than a finer
/// one"). Rule, at level ALPHA:
///  1. Start from the finest scheme of the study (fewest degrees of freedom; first on a tie).
///  2. For each group 1, 2, 3 in turn: the candidates are the schemes that differ from the
///     current one only in that group's categories and are constraints of it. A candidate is
///     acceptable when its F-test against the finest scheme does not reject H0 (against the
///     current one when it is not a constraint of the finest). Move to the coarsest acceptable
///     candidate (most degrees of freedom; on a tie the lower probability of rejection, then
///     the first in the study).
///  3. Repeat step 2 until a pass over the three groups changes nothing.
/// One group at a time is the thesis' reading of Appendix 2 (§5.1.1). Testing against the
/// finest scheme rather than the current one tests all the constraints accepted so far
/// together, with the variance of unit weight of the model that has none of them: a chain of
/// separate tests at ALPHA would reject a true constraint about once in 1/ALPHA steps each.
/// The schemes nested with the result whose F-test against it does not reject H0 are listed as
/// indistinguishable from it.
[[nodiscard]] Preference choose_preferred(const std::vector<StudyRow>& rows,
                                          const std::vector<StudyComparison>& comparisons,
                                          double alpha);

/// The deck as it would be with `scheme` as its `*AS*`, without its study: `*PW*` records
/// naming a parameter number the scheme does not have are left out (a weight of "all
/// parameters" of a category is kept).
[[nodiscard]] Deck scheme_deck(const Deck& deck, const SchemeCode& scheme);

/// Adjusts the deck under each of its `*ST*` schemes (a copy of the deck with the scheme's
/// allocation; the deck's `*PW*` records are kept only if every parameter they name exists in
/// the scheme), on `threads` threads (0: all cores), and analyses the results with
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

/// A table of prior results could not be read; the message names the line and the field.
class PriorResultsError : public std::runtime_error {
 public:
  PriorResultsError(int line, int column, const std::string& message);
  [[nodiscard]] int line() const { return line_; }
  [[nodiscard]] int column() const { return column_; }

 private:
  int line_;
  int column_;
};

/// Reads a table of prior results, one scheme per line: `CODE DF VARIANCE_OF_UNIT_WEIGHT` or
/// `CODE DF VTPV VARIANCE_OF_UNIT_WEIGHT`, optionally preceded by an adjustment number (as in
/// tests/data/appendix1.txt); `#` starts a comment; blank lines are skipped. Without a V'PV
/// column V'PV = DF x variance (the thesis prints the variance to two decimals, which is why
/// its Appendices 2 and 3 follow from Appendix 1 alone). Throws PriorResultsError.
[[nodiscard]] std::vector<StudyRow> read_prior_results(std::string_view text);

/// The study of a table of prior results: nesting by the letters (letters_nest).
[[nodiscard]] Study compare_prior_results(std::vector<StudyRow> rows, double alpha);

}  // namespace inertc
