#pragma once
/// \file allocation_search.hpp
/// The allocation search: every per-category allocation of the nine system parameters (6^9 =
/// 10,077,696 schemes, letters A-F in each of S1..S9), screened without adjusting them one by
/// one (thesis §3.3.1, §4.3.1, §5.1).
///
/// Every scheme is a linear constraint of the finest one (A in every category): a coarse
/// parameter is one value shared by the per-leg parameters of its legs, X_p = G y, G an
/// aggregation of columns. The finest normal equations, linearised once at fixed station
/// coordinates and zero parameters (a point every scheme contains), are reduced onto the
/// parameters by eliminating the station coordinates (the Schur complement, computed in the
/// scaled system D N D of normal_equations.hpp); a scheme's V'PV is then
///   V'PV = c - (G'r)' (G'RG)^-1 (G'r)
/// with R, r, c the reduced matrix, right-hand side and constant. The space is a product of
/// nine choices, so the elimination is done category by category down a tree: a node holds
/// the reduction of the remaining categories' per-leg parameters given the letters chosen
/// above it, and the six children of a node share it. Each node's block is equilibrated (unit
/// diagonal by the unreduced N_kk of its parameters) before it is factored; a pivot ratio
/// below kSingularPivotRatio makes the scheme (and every scheme under the node) singular.
///
/// The screened V'PV is that of one Gauss-Newton step from the linearisation point: exact
/// where eq. 3.2 is linear. Eq. 3.2 multiplies parameters by coordinate differences, so the
/// best schemes are re-adjusted rigorously (adjust(), iterated) and both values reported.

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "inertc/adjustment/statistics.hpp"
#include "inertc/deck/allocation.hpp"
#include "inertc/deck/deck.hpp"
#include "inertc/study/confidence_set.hpp"

namespace inertc {

struct AdjustmentResult;  // adjustment.hpp

/// Letters per category in the search space (A-F; '-' is not searched).
inline constexpr int kSearchLetters = 6;
/// 6^9, the number of per-category allocations.
inline constexpr std::uint64_t kSearchSpaceSize = 10077696;

/// A scheme's position in the search space: the letters read as a base-6 number, S1 the most
/// significant digit (AAAAAAAAA = 0, FFFFFFFFF = 6^9 - 1).
[[nodiscard]] std::uint64_t search_index(const SchemeCode& scheme);
/// The scheme at a position of the search space; throws std::out_of_range beyond it.
[[nodiscard]] SchemeCode scheme_at(std::uint64_t index);
/// Nine letters, always (SchemeCode::to_string shortens group codes to three).
[[nodiscard]] std::string nine_letter_code(const SchemeCode& scheme);

/// The k-th (1-based) of N equal, deterministic slices of the space: [first, last).
struct SearchSlice {
  std::uint64_t first = 0;
  std::uint64_t last = kSearchSpaceSize;
};
/// Slice k of n (1 <= k <= n): first = floor((k - 1) 6^9 / n), last = floor(k 6^9 / n).
[[nodiscard]] SearchSlice shard_slice(int k, int n);

/// One screened scheme.
struct ScreenedScheme {
  SchemeCode scheme;
  bool singular = false;  ///< the observations do not determine its parameters
  int parameters = 0;     ///< system parameters of the scheme
  int observations = 0;   ///< n, including its `*PW*` rows
  int degrees_of_freedom = 0;
  double vtpv = 0.0;  ///< screened V'PV (linearised), meaningless when singular
};

/// The information criteria of a scheme (Gaussian likelihood with the variance of unit weight
/// estimated, constants dropped): BIC = n ln(V'PV / n) + u ln n, AIC = n ln(V'PV / n) + 2u,
/// u = n - DF unknowns. Lower is better.
[[nodiscard]] double bic(double vtpv, int observations, int degrees_of_freedom);
[[nodiscard]] double aic(double vtpv, int observations, int degrees_of_freedom);

/// The finest allocation's normal equations reduced onto its parameters, and the tree walk.
class AllocationScreen {
 public:
  /// Linearises the deck's observations with the finest allocation at the station coordinates
  /// `stations` (3 per station, radians and metres, Network::stations order; e.g. the values
  /// of an adjustment of the deck) and zero parameters, and eliminates the stations. Throws
  /// AdjustmentError when the station coordinates are not determined with the parameters held
  /// at zero (a datum defect).
  AllocationScreen(const Deck& deck, const std::vector<double>& stations);
  /// The same at the station coordinates an adjustment of the deck reached (the first
  /// station_unknowns() of `adjusted`'s values), where the search linearises.
  AllocationScreen(const Deck& deck, const AdjustmentResult& adjusted);

  /// The screened V'PV etc. of one scheme (nine letters A-F).
  [[nodiscard]] ScreenedScheme screen(const SchemeCode& scheme) const;
  /// The six schemes that differ from `base` at most in `category` (0..8), letters A-F in
  /// order; the levels above the category are reduced once for all six.
  [[nodiscard]] std::array<ScreenedScheme, kSearchLetters> screen_variants(const SchemeCode& base,
                                                                           int category) const;
  /// Every scheme of the slice [first, last) in index order, passed to `visit`. Singular
  /// schemes are passed too (singular = true).
  void screen_all(SearchSlice slice, const std::function<void(const ScreenedScheme&)>& visit) const;

  [[nodiscard]] int station_unknowns() const { return station_unknowns_; }
  [[nodiscard]] std::size_t leg_count() const { return legs_; }

 private:
  struct Letter {                   // one letter of one category
    std::vector<int> set_of_leg;    // coarse parameter (0-based) of each leg
    int sets = 0;                   // its number of parameters
    std::vector<double> diagonal;   // unreduced N_kk of each coarse parameter (with *PW*)
    std::vector<double> pw_weight;  // the *PW* weight on each coarse parameter
    std::vector<double> pw_rhs;     // and its -A'PL
    double pw_constant = 0.0;       // and L'PL
    int pw_rows = 0;
  };
  std::size_t legs_ = 0;
  int station_unknowns_ = 0;
  int base_observations_ = 0;  // without *PW*
  // letters_[category][letter]
  std::vector<std::vector<Letter>> letters_;
  std::vector<double> reduced_;  // R, (9 legs)^2, column major, unscaled
  std::vector<double> rhs_;      // r
  double constant_ = 0.0;        // c

  struct Walk;
  friend struct Walk;
};

/// The common refinement of two schemes, category by category: the coarsest letter of which
/// both schemes' letters are constraints (A always is). It is the finer of the two where one
/// letter nests the other.
[[nodiscard]] SchemeCode common_refinement(const Network& network, const SchemeCode& a,
                                           const SchemeCode& b);

/// True when the F-tests (§3.3.1) at `alpha` cannot tell two schemes apart: each, tested
/// against their common refinement, is not rejected (a scheme equal to the refinement is not
/// tested). For nested schemes this is the one F-test of the coarser against the finer.
[[nodiscard]] bool f_tests_cannot_tell_apart(const AllocationScreen& screen, const Network& network,
                                             const SchemeCode& a, const SchemeCode& b,
                                             double alpha);

/// The confidence set's rule for a deck (confidence_set.hpp): the finest scheme's rigorous
/// V'PV and DF, and the screen's error from the rigorous adjustments of the six one-letter
/// and random probes (allowed_screen_error), run on `threads` threads (0: available_threads()).
/// None, with the reason in `failure`, when the finest scheme's rigorous adjustment fails.
[[nodiscard]] std::optional<ConfidenceRule> make_confidence_rule(const Deck& deck,
                                                                 const AllocationScreen& screen,
                                                                 double alpha, unsigned threads,
                                                                 std::string& failure);

/// Whether one scheme is in the confidence set: by the F-test of its rigorous adjustment (a
/// failed adjustment: by the screened V'PV against the bound itself), as EXHAUSTIVE decides it
/// wherever its widened allowance covers the screen's error. A singular scheme is not.
[[nodiscard]] bool in_confidence_set(const Deck& deck, const AllocationScreen& screen,
                                     const ConfidenceRule& rule, const SchemeCode& scheme);

/// "SEARCH" or "EXHAUSTIVE", as on the `*ST*` card.
[[nodiscard]] std::string to_string(SearchMode mode);

/// The result of an allocation search.
struct AllocationSearch {
  SearchMode mode = SearchMode::Search;
  double alpha = 0.05;
  std::uint64_t schemes_screened = 0;  ///< every scheme looked at (singular ones included)
  std::uint64_t singular = 0;          ///< of those, singular (or without degrees of freedom)
  std::size_t keep = 20;               ///< EXHAUSTIVE: rows of the ranking kept
  SearchSlice slice;                   ///< EXHAUSTIVE: the part of the space screened
  SearchRow finest;                    ///< AAAAAAAAA, the reference of the F-tests
  std::optional<std::size_t> best;     ///< index into ranking
  /// SEARCH: the steps taken, best last; EXHAUSTIVE: the best by BIC, best first.
  std::vector<SearchRow> ranking;
  /// Codes nested with the best whose F-test against it does not reject H0 (among the rows).
  std::vector<std::string> indistinguishable;
  std::optional<std::string> bic_choice;  ///< SEARCH: where the BIC stepwise path ends
  std::optional<std::string> aic_choice;  ///< SEARCH: where the AIC stepwise path ends
  std::vector<std::string> steps;         ///< SEARCH: one sentence per move, in order
  /// EXHAUSTIVE: the confidence set of the slice (confidence_set.hpp); none when the finest
  /// scheme's rigorous adjustment failed (`confidence_set_failure` says why) or not asked.
  std::optional<ConfidenceSet> confidence_set;
  std::string confidence_set_failure;
  /// SEARCH: the one F-test that says whether the walk's best is in the confidence set, of
  /// the rigorous V'PV of the best against that of the finest (the screened ones when either
  /// adjustment failed: `best_test_screened`); none when the best is the finest itself.
  std::optional<FTest> best_test;
  bool best_test_screened = false;
  std::optional<bool> best_in_confidence_set;
  double processor_seconds = 0.0;  ///< of the screening (not printed when reproducible)
};

/// Options of a search.
struct SearchRequest {
  SearchMode mode = SearchMode::Search;
  SearchSlice slice;      ///< EXHAUSTIVE only
  std::size_t keep = 20;  ///< EXHAUSTIVE: rows of the ranking kept
  std::size_t exact = 5;  ///< rows re-adjusted rigorously (the best first)
  unsigned threads = 0;   ///< EXHAUSTIVE: screening threads (0: available_threads())
  /// EXHAUSTIVE: also the confidence set (rigorous adjustments of the finest, the probes of
  /// allowed_screen_error, the schemes the screen leaves undecided and the most parsimonious
  /// members, whatever `exact` says).
  bool confidence_set = true;
};

/// Stepwise SEARCH from the finest scheme (the rule is that of choose_preferred, category by
/// category): in each pass over S1..S9, the candidates for a category are the current scheme
/// with that category's letter changed to one that is a constraint of it (is_constraint_of);
/// a candidate is acceptable when neither its F-test against the finest scheme (all the
/// constraints so far together) nor that against the current scheme (the constraint added, the
/// sharper test of it) rejects H0 at ALPHA, nor that against a finer acceptable candidate of
/// the same category that it is a constraint of; move to the coarsest acceptable candidate (most
/// DF, then the lower F probability, then the letter order). Passes repeat until one changes
/// nothing. The same walk with "lower BIC (AIC) than the current scheme" as the acceptance gives
/// the criteria's second opinion. EXHAUSTIVE: every scheme of the slice, the `keep` best by BIC
/// (ties by index) kept. The `exact` best rows are then re-adjusted rigorously (adjust()) when
/// `deck` is given.
[[nodiscard]] AllocationSearch run_allocation_search(const Deck& deck,
                                                     const AllocationScreen& screen,
                                                     const SearchRequest& request);

/// The table a shard writes: the `--compare` format (`CODE DF VTPV VARIANCE` rows, the finest
/// first, then the ranking) with `#!` lines, comments to read_prior_results, that carry what
/// the merge needs: `#! search EXHAUSTIVE first=F last=L screened=S singular=Z alpha=A
/// keep=K`, before each row `#! row CODE PARAMETERS OBSERVATIONS`, and last `#! end rows=R`
/// (the rows, the finest included), without which a table is taken as truncated. V'PV is
/// written with 17 significant digits so that a merge reproduces the figures bit for bit.
[[nodiscard]] std::string shard_table(const AllocationSearch& search);

/// True when a table of prior results is a shard table (it has a `#! search` line).
[[nodiscard]] bool is_shard_table(std::string_view text);

/// What is wrong with the slices of shard tables named `names` (the i-th slice is that of
/// names[i]; "table i" without a name): the ranges no table covers, the tables that overlap
/// and those given twice, all of them, in words; empty when they cover their span (with
/// `whole_space`, the 6^9 schemes) once.
[[nodiscard]] std::string shard_coverage_problem(const std::vector<SearchSlice>& slices,
                                                 const std::vector<std::string>& names,
                                                 bool whole_space);

/// Merges shard tables into the search one process over their slices would give: the rows
/// ranked by BIC (ties by index), the `keep` best, F-tests against the finest. Throws
/// PriorResultsError (prior_results.hpp) naming the table's line and column, what was expected
/// and what was found, when a table cannot be read (a bad or impossible number, a row outside
/// its slice or given twice, a table truncated); and std::invalid_argument, naming the tables
/// by `names`, when their slices leave a gap or overlap (shard_coverage_problem; with
/// `whole_space`, when they do not cover the 6^9 schemes) or disagree on the finest scheme.
[[nodiscard]] AllocationSearch merge_shard_tables(const std::vector<std::string>& tables,
                                                  std::size_t keep = 20,
                                                  const std::vector<std::string>& names = {},
                                                  bool whole_space = false);

}  // namespace inertc
