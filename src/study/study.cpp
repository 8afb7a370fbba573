#include "inertc/study/study.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <map>
#include <thread>

#include "inertc/adjustment/accuracy.hpp"
#include "inertc/adjustment/adjustment.hpp"
#include "inertc/adjustment/covariance_cliques.hpp"
#include "inertc/solve/solver.hpp"
#include "inertc/solve/threads.hpp"
#include "inertc/study/study_context.hpp"

namespace inertc {

namespace {

using Clock = std::chrono::steady_clock;

// ---------------------------------------------------------------------------------------------
// Nesting by letters (Figure 2)

int letter_index(AllocationLetter letter) {
  return static_cast<int>(letter);
}

// reaches[f][c]: letter c is f or is reached from f along the arrows of Figure 2.
constexpr std::array<std::array<bool, 6>, 6> kReaches{{
    // A     B     C     D     E     F
    {true, true, true, true, true, true},       // A
    {false, true, false, true, false, true},    // B
    {false, false, true, true, true, true},     // C
    {false, false, false, true, false, true},   // D
    {false, false, false, false, true, true},   // E
    {false, false, false, false, false, true},  // F
}};

// ---------------------------------------------------------------------------------------------
// One scheme's adjustment

// The worst line by length shift, from the accuracy analysis of the scheme's adjustment.
std::optional<MinimumShift> minimum_shift(const Deck& deck, const AdjustmentResult& r,
                                          const StudyContext* context) {
  const AccuracyAnalysis analysis =
      context ? analyse_accuracy(deck, r, context->lines) : analyse_accuracy(deck, r);
  if (!analysis.summary) return std::nullopt;
  const LineResult& worst = analysis.lines[analysis.summary->from_shift.line];
  return MinimumShift{worst.line, worst.accuracy.length, worst.accuracy.shift,
                      worst.accuracy.from_shift, worst.accuracy.three_sigma};
}

// With a context the scheme reuses it; without, it is adjusted as adjust(deck) would.
StudyRow adjust_scheme(const Deck& deck, const SchemeCode& scheme, const StudyContext* context) {
  StudyRow row;
  row.scheme = scheme;
  row.code = scheme.to_string();
  const auto start = Clock::now();
  try {
    const Deck copy = scheme_deck(deck, scheme);
    row.parameters = copy.allocation.total();
    AdjustmentOptions options{.observation_statistics = false,
                              .covariance_cliques = listing_cliques(false)};
    if (context) {
      options.ordering = context->ordering;
      options.ordering_figures = false;
    }
    const AdjustmentResult r = adjust(copy, options);
    row.degrees_of_freedom = r.degrees_of_freedom;
    row.vtpv = r.vtpv;
    row.variance_of_unit_weight = r.variance_of_unit_weight;
    row.chi_square = r.chi_square;
    if (!r.converged) {
      row.failed = true;
      row.failure = convergence_failure(copy, r);
    } else if (r.degrees_of_freedom <= 0) {
      row.failed = true;
      row.failure = "no degrees of freedom (" + std::to_string(r.degrees_of_freedom) + ")";
    } else {
      row.min_shift = minimum_shift(copy, r, context);
      if (keeps_stations(scheme)) row.stations = adjusted_stations(copy, r);
    }
  } catch (const std::exception& e) {  // AdjustmentError, or a degenerate line
    row.failed = true;
    row.failure = e.what();
  }
  row.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return row;
}

// is_constraint_of, category by category. Whether one allocation constrains another is decided
// in each category separately, from that category's parameters of every leg (allocation.cpp),
// and the schemes of a study have few distinct ones per category (at most seven for group
// codes), so each distinct pair is tested once, by is_constraint_of on allocations holding that
// category alone (an off category nests in an off one), instead of every pair of whole
// allocations (what that saves: tests/bench/bench_study.cpp).
class CategoryNesting {
 public:
  explicit CategoryNesting(const std::vector<Allocation>& allocations)
      : column_of_(allocations.size()) {
    for (int c = 0; c < kCategories; ++c) {
      std::map<std::vector<std::optional<int>>, int> ids;
      std::vector<Allocation> alone;
      for (std::size_t s = 0; s < allocations.size(); ++s) {
        const Allocation& a = allocations[s];
        std::vector<std::optional<int>> column(a.leg_count());
        for (std::size_t leg = 0; leg < a.leg_count(); ++leg) column[leg] = a.parameter(leg, c);
        const auto [it, fresh] = ids.try_emplace(column, static_cast<int>(alone.size()));
        if (fresh) alone.push_back(only_category(a, c));
        column_of_[s][c] = it->second;
      }
      nests_[c].assign(alone.size(), std::vector<char>(alone.size(), 0));
      for (std::size_t i = 0; i < alone.size(); ++i)
        for (std::size_t j = 0; j < alone.size(); ++j)
          nests_[c][i][j] = is_constraint_of(alone[i], alone[j]) ? 1 : 0;
    }
  }
  [[nodiscard]] bool operator()(std::size_t coarse, std::size_t fine) const {
    for (int c = 0; c < kCategories; ++c)
      if (!nests_[c][column_of_[coarse][c]][column_of_[fine][c]]) return false;
    return true;
  }

 private:
  std::vector<std::array<int, kCategories>> column_of_;            // per scheme: its column's id
  std::array<std::vector<std::vector<char>>, kCategories> nests_;  // [category][coarse][fine]

  static Allocation only_category(const Allocation& a, int category) {
    std::vector<std::array<std::optional<int>, kCategories>> legs(a.leg_count());
    for (std::size_t leg = 0; leg < a.leg_count(); ++leg)
      legs[leg][category] = a.parameter(leg, category);
    std::array<int, kCategories> counts{};
    counts[category] = a.count(category);
    return Allocation(std::move(legs), counts);
  }
};

// ---------------------------------------------------------------------------------------------
// The analysis

std::vector<StudyComparison> all_comparisons(const std::vector<StudyRow>& rows,
                                             const NestingTest& nested, double alpha) {
  std::vector<StudyComparison> out;
  for (std::size_t f = 0; f < rows.size(); ++f) {
    if (rows[f].failed || rows[f].degrees_of_freedom <= 0 || !(rows[f].vtpv > 0.0)) continue;
    for (std::size_t c = 0; c < rows.size(); ++c) {
      if (c == f || rows[c].failed) continue;
      if (rows[c].degrees_of_freedom <= rows[f].degrees_of_freedom) continue;
      if (!nested(c, f)) continue;
      out.push_back({f, c,
                     f_test(rows[f].vtpv, rows[f].degrees_of_freedom, rows[c].vtpv,
                            rows[c].degrees_of_freedom, alpha)});
    }
  }
  return out;
}

std::vector<std::size_t> rank_by_shift(const std::vector<StudyRow>& rows) {
  std::vector<std::size_t> ranking;
  for (std::size_t i = 0; i < rows.size(); ++i)
    if (!rows[i].failed && rows[i].min_shift) ranking.push_back(i);
  std::stable_sort(ranking.begin(), ranking.end(), [&rows](std::size_t a, std::size_t b) {
    return rows[b].min_shift->ratio < rows[a].min_shift->ratio;
  });
  return ranking;
}

}  // namespace

// ---------------------------------------------------------------------------------------------

Deck scheme_deck(const Deck& deck, const SchemeCode& scheme) {
  Deck copy = deck;
  copy.allocation_source = AllocationSource::Scheme;
  copy.scheme = scheme;
  copy.scheme_text = scheme.to_string();
  copy.controls.clear();
  copy.allocation = allocate(scheme, deck.network);
  std::erase_if(copy.weights, [&copy](const ParameterWeight& w) {
    return copy.allocation.count(w.category) == 0 ||
           (w.number && *w.number > copy.allocation.count(w.category));
  });
  copy.study.clear();
  copy.study_cards.clear();
  return copy;
}

bool keeps_stations(const SchemeCode& scheme) {
  return scheme.letters[0] != AllocationLetter::Off &&
         std::all_of(scheme.letters.begin(), scheme.letters.end(),
                     [&scheme](AllocationLetter l) { return l == scheme.letters[0]; });
}

bool letters_nest(const SchemeCode& coarse, const SchemeCode& fine) {
  for (int c = 0; c < kCategories; ++c) {
    const AllocationLetter f = fine.letters[c];
    const AllocationLetter k = coarse.letters[c];
    if (k == AllocationLetter::Off) continue;
    if (f == AllocationLetter::Off) return false;
    if (!kReaches[letter_index(f)][letter_index(k)]) return false;
  }
  return true;
}

Study analyse_study(std::vector<StudyRow> rows, const NestingTest& nested, NestingBasis basis,
                    double alpha) {
  Study s;
  s.basis = basis;
  s.alpha = alpha;
  s.comparisons = all_comparisons(rows, nested, alpha);
  s.tables = appendix_tables(rows, s.comparisons, nested);
  s.ranking = rank_by_shift(rows);
  s.preferred = choose_preferred(rows, s.comparisons);
  // The confidence set of the study's finest scheme, read off the nested F-tests against it.
  s.in_confidence_set.assign(rows.size(), std::nullopt);
  for (std::size_t i = 0; i < rows.size(); ++i)
    if (!rows[i].failed && rows[i].degrees_of_freedom > 0 && rows[i].vtpv > 0.0 &&
        (!s.finest || rows[i].degrees_of_freedom < rows[*s.finest].degrees_of_freedom))
      s.finest = i;
  if (s.finest) {
    s.in_confidence_set[*s.finest] = true;
    for (const StudyComparison& k : s.comparisons)
      if (k.fine == *s.finest) s.in_confidence_set[k.coarse] = !k.test.rejected;
    // A scheme of the finest's degrees of freedom nested in it is the same model.
    for (std::size_t i = 0; i < rows.size(); ++i)
      if (i != *s.finest && !rows[i].failed &&
          rows[i].degrees_of_freedom == rows[*s.finest].degrees_of_freedom && nested(i, *s.finest))
        s.in_confidence_set[i] = true;
  }
  s.rows = std::move(rows);
  return s;
}

Study run_study(const Deck& deck, unsigned threads) {
  return run_study(deck, threads, SchemeReuse::Shared);
}

namespace {

// Each worker takes the next scheme; every result lands in its scheme's slot, so the order
// of the rows, and everything after, does not depend on the scheduling.
std::vector<StudyRow> adjust_schemes(const Deck& deck, unsigned threads,
                                     const StudyContext* context) {
  std::vector<StudyRow> rows(deck.study.size());
  std::atomic<std::size_t> next{0};
  const auto work = [&] {
    // CHOLMOD's OpenMP teams would compete with the other workers for the same cores.
    use_one_solver_thread();
    for (std::size_t i = next++; i < rows.size(); i = next++)
      rows[i] = adjust_scheme(deck, deck.study[i], context);
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  return rows;
}

// The nesting of the schemes' allocations, which must outlive it.
NestingTest allocation_nesting(const std::vector<Allocation>& allocations, SchemeReuse reuse) {
  if (reuse == SchemeReuse::Shared) return CategoryNesting(allocations);
  return [&allocations](std::size_t coarse, std::size_t fine) {
    return is_constraint_of(allocations[coarse], allocations[fine]);
  };
}

}  // namespace

Study run_study(const Deck& deck, unsigned threads, SchemeReuse reuse) {
  threads = pool_size(threads, deck.study.size());
  const auto start = Clock::now();
  std::optional<StudyContext> context;
  if (reuse == SchemeReuse::Shared) context = study_context(deck);
  std::vector<StudyRow> rows = adjust_schemes(deck, threads, context ? &*context : nullptr);
  const double wall = std::chrono::duration<double>(Clock::now() - start).count();

  std::vector<Allocation> allocations;
  allocations.reserve(deck.study.size());
  for (const SchemeCode& scheme : deck.study) allocations.push_back(allocate(scheme, deck.network));
  Study s = analyse_study(std::move(rows), allocation_nesting(allocations, reuse),
                          NestingBasis::Allocations, deck.options.alpha);
  s.wall_seconds = wall;
  s.threads = static_cast<int>(threads);
  return s;
}

}  // namespace inertc
