#pragma once
/// \file confidence_set.hpp
/// The confidence set of the allocation search: every scheme whose F-test (§3.3.1) against the
/// finest scheme AAAAAAAAA is not rejected at ALPHA. Every scheme is a constraint of the finest
/// one, so for the true allocation that single test has size ALPHA: the set holds the truth
/// with probability 1 - ALPHA however many of the 6^9 schemes are looked at (no multiple-test
/// correction is needed, since the set is the truth's own test read off for every scheme).
///
/// The test is that of the rigorous adjustments (exact V'PV). The screen (allocation_search.hpp)
/// gives V'PV to a relative error `screen_error`, so a screened V'PV decides membership only when
/// it lies further than that from the test's bound; a scheme within it is adjusted rigorously
/// and decided by its exact V'PV. The allowance is widened until it covers the errors measured
/// on the schemes so adjusted (kWideningMargin).

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "inertc/adjustment/statistics.hpp"
#include "inertc/deck/allocation.hpp"

namespace inertc {

/// The F-test of a scheme against the finest, as a bound on V'PV for each number of degrees of
/// freedom: with F = ((V'PV - V'PV1) / (DF - DF1)) / (V'PV1 / DF1) rejected when F exceeds the
/// F(DF - DF1, DF1) quantile at 1 - ALPHA, a scheme of DF degrees of freedom is rejected when
///   V'PV > V'PV1 (1 + (DF - DF1) F_crit / DF1).
struct ConfidenceRule {
  double alpha = 0.05;
  int finest_df = 0;          ///< DF1
  double finest_vtpv = 0.0;   ///< V'PV1, of the rigorous adjustment of AAAAAAAAA
  double screen_error = 0.0;  ///< relative error allowed the screened V'PV
  std::vector<double> bound;  ///< bound[DF]: the largest V'PV not rejected (DF <= DF1: none)

  /// Bounds for DF up to `max_df` (the observations).
  [[nodiscard]] static ConfidenceRule make(double alpha, int finest_df, double finest_vtpv,
                                           double screen_error, int max_df);

  enum class Verdict { Inside, Outside, Undecided };
  /// By a screened V'PV: Inside when V'PV <= bound (1 - e), Outside when V'PV > bound (1 + e),
  /// otherwise Undecided (an exact V'PV within the relative error e of it could be either).
  [[nodiscard]] Verdict screened(int df, double vtpv) const;
  /// The F-test itself, of a (rigorous) V'PV against the finest; none for the finest (DF <= DF1).
  [[nodiscard]] std::optional<FTest> test(int df, double vtpv) const;
  /// Not rejected by test().
  [[nodiscard]] bool inside(int df, double vtpv) const;
};

/// The screen's relative error as the rule allows for it: kScreenErrorSafety times the largest
/// |screened - exact| / exact of the probe schemes (the six one-letter schemes AAAAAAAAA ...
/// FFFFFFFFF, from the finest to the coarsest, and kRandomProbes schemes drawn over the space
/// with a fixed seed, the same for every shard), and at least kScreenErrorFloor.
inline constexpr std::size_t kRandomProbes = 32;
inline constexpr double kScreenErrorSafety = 4.0;
inline constexpr double kScreenErrorFloor = 1e-7;
[[nodiscard]] double allowed_screen_error(const std::vector<double>& probe_relative_errors);

/// The probes are few and seldom near the bound, where the screen errs most (on the tutorial
/// deck by 2e-3 against a probes' allowance of 3.5e-4, wrongly excluding schemes the exact
/// F-test keeps). EXHAUSTIVE therefore measures the error again on the schemes it adjusts
/// (those within the allowance of the bound, and the most parsimonious members): while the
/// largest error seen exceeds the allowance / kWideningMargin, the allowance becomes
/// kWideningMargin times it and the slice is screened again, at most kMaxWidenings times (the
/// listing's WARNING says when that did not suffice).
inline constexpr double kWideningMargin = 2.0;
inline constexpr int kMaxWidenings = 4;

/// One scheme of the allocation search's report, and one member of its confidence set (the
/// listing shows the most parsimonious members): its screened figures and, when it was
/// adjusted rigorously, the exact ones.
struct SearchRow {
  SchemeCode scheme;
  std::string code;  ///< nine letters
  int parameters = 0;
  int observations = 0;
  int degrees_of_freedom = 0;
  double vtpv = 0.0;                     ///< screened
  double variance_of_unit_weight = 0.0;  ///< screened V'PV / DF
  double bic = 0.0;
  double aic = 0.0;
  /// F-test against the finest scheme (none: itself): of the screened V'PV in the ranking; of
  /// a member of the confidence set, the set's own test (ConfidenceRule::test), by the exact
  /// V'PV if there is one.
  std::optional<FTest> against_finest;
  bool rejected = false;                ///< H0 (the constraint holds) rejected at ALPHA
  std::optional<double> exact_vtpv;     ///< the rigorous adjustment's V'PV, if re-adjusted
  std::optional<int> exact_iterations;  ///< its Gauss-Newton iterations
  std::string exact_failure;            ///< why the re-adjustment failed, if it did
};

/// Orders members by parsimony: fewer parameters first, then the smaller V'PV (`exact`: the
/// exact one where there is one), then the search index.
[[nodiscard]] bool more_parsimonious(const SearchRow& a, const SearchRow& b, bool exact);

/// The confidence set of an EXHAUSTIVE search (of its slice).
struct ConfidenceSet {
  ConfidenceRule rule;
  std::uint64_t count = 0;             ///< members
  std::vector<std::uint32_t> members;  ///< their search indices, ascending
  std::uint64_t undecided = 0;         ///< schemes the screen left to a rigorous adjustment
  std::uint64_t undecided_inside = 0;  ///< of those, members
  std::uint64_t failed = 0;            ///< of those, whose adjustment failed (screen decided)
  double largest_error = 0.0;          ///< largest |screened - exact| / exact seen
  /// letters[category][letter]: members with that letter in that category.
  std::array<std::array<std::uint64_t, 6>, 9> letters{};
  /// The kParsimonious most parsimonious members (by screened V'PV among equal parameters),
  /// adjusted rigorously and ordered by more_parsimonious(exact); the first is the preferred.
  std::vector<SearchRow> parsimonious;
};
inline constexpr std::size_t kParsimonious = 20;

/// The letter counts of a set of search indices.
[[nodiscard]] std::array<std::array<std::uint64_t, 6>, 9> letter_counts(
    const std::vector<std::uint32_t>& members);

/// Runs of consecutive indices (first, count), the members as a shard table writes them.
[[nodiscard]] std::vector<std::pair<std::uint32_t, std::uint32_t>> index_runs(
    const std::vector<std::uint32_t>& members);

}  // namespace inertc
