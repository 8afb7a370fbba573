#include "inertc/study.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <map>
#include <sstream>
#include <thread>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "inertc/accuracy.hpp"
#include "inertc/adjustment.hpp"
#include "inertc/study_context.hpp"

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

// The twelve comparisons of Figure 2, in the thesis' order (fine, coarse).
constexpr std::array<std::pair<char, char>, 12> kFigure2{{{'A', 'B'},
                                                          {'A', 'C'},
                                                          {'A', 'D'},
                                                          {'A', 'E'},
                                                          {'A', 'F'},
                                                          {'B', 'D'},
                                                          {'B', 'F'},
                                                          {'C', 'D'},
                                                          {'C', 'E'},
                                                          {'C', 'F'},
                                                          {'D', 'F'},
                                                          {'E', 'F'}}};

constexpr std::string_view kGroupLetters = "ABCDEF";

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
    const AdjustmentResult r = context ? adjust(copy, context->ordering, AdjustmentDetail::Summary,
                                                OrderingFigures::Skipped)
                                       : adjust(copy, AdjustmentDetail::Summary);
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
// category alone (an off category nests in an off one). On the ALL216 Arizona study the 23 000
// whole-allocation tests took 634e6 instructions after the parallel part; these take ~1e6.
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

// A group code with the letter `letter` in the groups of `varied` and the column's letter
// elsewhere, written with '-' in place of the varied groups' letters for the headings.
std::string fill(const std::array<bool, 3>& varied, char varied_letter, char fixed_letter) {
  std::string code(3, ' ');
  for (int g = 0; g < 3; ++g) code[g] = varied[g] ? varied_letter : fixed_letter;
  return code;
}

std::string pattern(const std::array<bool, 3>& varied, char letter, bool varied_part) {
  std::string code(3, '-');
  for (int g = 0; g < 3; ++g)
    if (varied[g] == varied_part) code[g] = letter;
  return code;
}

std::string group_title(const std::array<bool, 3>& varied) {
  std::string cats;
  std::string groups;
  for (int c = 0; c < kCategories; ++c)
    if (varied[kGroupOfCategory[c]]) cats += (cats.empty() ? "S" : " S") + std::to_string(c + 1);
  for (int g = 0; g < 3; ++g)
    if (varied[g]) groups += (groups.empty() ? "GROUP " : " AND GROUP ") + std::to_string(g + 1);
  return cats + " - " + groups;
}

FTestTable make_table(int appendix, int number, const std::array<bool, 3>& varied,
                      const std::vector<StudyRow>& rows,
                      const std::vector<StudyComparison>& comparisons, const NestingTest& nested) {
  std::map<std::string, std::size_t> by_code;
  for (std::size_t i = 0; i < rows.size(); ++i)
    if (rows[i].scheme.is_group_code() && !rows[i].failed) by_code.emplace(rows[i].code, i);
  std::map<std::pair<std::size_t, std::size_t>, std::size_t> by_pair;
  for (std::size_t k = 0; k < comparisons.size(); ++k)
    by_pair.emplace(std::pair{comparisons[k].fine, comparisons[k].coarse}, k);

  FTestTable table;
  table.appendix = appendix;
  table.number = number;
  table.title = group_title(varied);
  for (char fixed : kGroupLetters) table.columns.push_back(pattern(varied, fixed, false));
  for (const auto& [fine_letter, coarse_letter] : kFigure2) {
    table.rows.push_back(pattern(varied, fine_letter, true) + " : " +
                         pattern(varied, coarse_letter, true));
    std::vector<FTestCell> line;
    for (char fixed : kGroupLetters) {
      FTestCell cell;
      cell.fine = fill(varied, fine_letter, fixed);
      cell.coarse = fill(varied, coarse_letter, fixed);
      const auto f = by_code.find(cell.fine);
      const auto c = by_code.find(cell.coarse);
      if (f == by_code.end() || c == by_code.end()) {
        cell.status = FTestCell::Status::Missing;
      } else if (const auto k = by_pair.find({f->second, c->second}); k != by_pair.end()) {
        cell.status = FTestCell::Status::Tested;
        cell.comparison = k->second;
      } else if (nested(c->second, f->second) &&
                 rows[c->second].degrees_of_freedom == rows[f->second].degrees_of_freedom) {
        cell.status = FTestCell::Status::Equivalent;
      } else {
        cell.status = FTestCell::Status::NotNested;
      }
      line.push_back(cell);
    }
    table.cells.push_back(std::move(line));
  }
  return table;
}

std::vector<FTestTable> appendix_tables(const std::vector<StudyRow>& rows,
                                        const std::vector<StudyComparison>& comparisons,
                                        const NestingTest& nested) {
  std::vector<FTestTable> tables;
  const std::array<std::array<bool, 3>, 3> one{
      {{true, false, false}, {false, true, false}, {false, false, true}}};
  const std::array<std::array<bool, 3>, 3> two{
      {{true, true, false}, {true, false, true}, {false, true, true}}};
  for (int t = 0; t < 3; ++t)
    tables.push_back(make_table(2, t + 1, one[t], rows, comparisons, nested));
  for (int t = 0; t < 3; ++t)
    tables.push_back(make_table(3, t + 1, two[t], rows, comparisons, nested));
  return tables;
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

bool differs_only_in_group(const SchemeCode& a, const SchemeCode& b, int group) {
  bool differs = false;
  for (int c = 0; c < kCategories; ++c) {
    if (a.letters[c] == b.letters[c]) continue;
    if (kGroupOfCategory[c] != group) return false;
    differs = true;
  }
  return differs;
}

std::string probability_words(const FTest& t) {
  std::ostringstream out;
  out.precision(3);
  out << std::fixed << t.probability;
  return out.str();
}

std::string alpha_words(double alpha) {
  std::ostringstream out;
  out << alpha;
  return out.str();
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

Preference choose_preferred(const std::vector<StudyRow>& rows,
                            const std::vector<StudyComparison>& comparisons, double alpha) {
  Preference p;
  std::optional<std::size_t> finest;
  for (std::size_t i = 0; i < rows.size(); ++i)
    if (!rows[i].failed &&
        (!finest || rows[i].degrees_of_freedom < rows[*finest].degrees_of_freedom))
      finest = i;
  if (!finest) {
    p.reasons.push_back("No scheme of the study was adjusted successfully: nothing to prefer.");
    return p;
  }
  std::map<std::pair<std::size_t, std::size_t>, const StudyComparison*> by_pair;
  for (const StudyComparison& k : comparisons) by_pair.emplace(std::pair{k.fine, k.coarse}, &k);
  const auto test_of = [&by_pair](std::size_t fine, std::size_t coarse) -> const StudyComparison* {
    const auto it = by_pair.find({fine, coarse});
    return it == by_pair.end() ? nullptr : it->second;
  };
  std::size_t current = *finest;
  p.reasons.push_back("Start from the finest scheme, " + rows[current].code + " (DF " +
                      std::to_string(rows[current].degrees_of_freedom) +
                      "); each coarser candidate is tested against it.");
  const std::string level = alpha_words(alpha);
  {
    for (int g = 0; g < 3; ++g) {
      // The coarsenings of the current scheme in this group, finest first.
      std::vector<const StudyComparison*> steps;
      for (const StudyComparison& step : comparisons)
        if (step.fine == current &&
            differs_only_in_group(rows[step.fine].scheme, rows[step.coarse].scheme, g))
          steps.push_back(&step);
      std::stable_sort(steps.begin(), steps.end(), [&rows](const auto* a, const auto* b) {
        return rows[a->coarse].degrees_of_freedom < rows[b->coarse].degrees_of_freedom;
      });
      const StudyComparison* best = nullptr;
      std::vector<std::size_t> acceptable;
      std::vector<std::string> rejected;
      for (const StudyComparison* step : steps) {
        // Against the finest scheme, whose variance of unit weight is free of every
        // constraint, so that the coarsenings accepted so far are tested together.
        const StudyComparison* k = test_of(*finest, step->coarse);
        if (!k) k = step;
        // ... and not significantly worse than a finer acceptable candidate it constrains,
        // which a test against the finest scheme, diluted over more parameters, can miss.
        const StudyComparison* worse = k->test.rejected ? k : nullptr;
        for (std::size_t a : acceptable)
          if (const StudyComparison* t = test_of(a, step->coarse); !worse && t && t->test.rejected)
            worse = t;
        if (worse) {
          rejected.push_back(rows[step->coarse].code + " (" + probability_words(worse->test) +
                             " against " + rows[worse->fine].code + ")");
          continue;
        }
        acceptable.push_back(step->coarse);
        const auto key = [&rows](const StudyComparison& c) {
          return std::pair{rows[c.coarse].degrees_of_freedom, -c.test.probability};
        };
        if (!best || key(*k) > key(*best)) best = k;
      }
      std::string sentence =
          "Group " + std::to_string(g + 1) + " from " + rows[current].code + ": ";
      if (!best) {
        if (rejected.empty()) continue;
        sentence += "every coarser allocation is significantly worse at ALPHA=" + level + " (";
        for (std::size_t i = 0; i < rejected.size(); ++i) sentence += (i ? ", " : "") + rejected[i];
        p.reasons.push_back(sentence + "); keep it.");
        continue;
      }
      sentence +=
          rows[best->coarse].code + " is not significantly worse than " + rows[best->fine].code +
          " (probability of rejecting equal parameters " + probability_words(best->test) + " < " +
          alpha_words(1.0 - alpha) + ") with " +
          std::to_string(rows[best->coarse].degrees_of_freedom - rows[current].degrees_of_freedom) +
          " parameters fewer than " + rows[current].code;
      if (!rejected.empty()) {
        sentence += "; significantly worse: ";
        for (std::size_t i = 0; i < rejected.size(); ++i) sentence += (i ? ", " : "") + rejected[i];
      }
      p.reasons.push_back(sentence + ".");
      current = best->coarse;
    }
  }
  p.scheme = current;
  for (const StudyComparison& k : comparisons) {
    if (k.test.rejected) continue;
    if (k.fine == current) p.indistinguishable.push_back(k.coarse);
    if (k.coarse == current) p.indistinguishable.push_back(k.fine);
  }
  std::sort(p.indistinguishable.begin(), p.indistinguishable.end());
  std::string last = "Preferred: " + rows[current].code + ".";
  if (p.indistinguishable.empty()) {
    last += " Every nested scheme of the study differs from it significantly.";
  } else {
    last += " The F-tests cannot distinguish it from:";
    for (std::size_t i : p.indistinguishable) last += " " + rows[i].code;
    last += ".";
  }
  p.reasons.push_back(last);
  return p;
}

Study analyse_study(std::vector<StudyRow> rows, const NestingTest& nested, NestingBasis basis,
                    double alpha) {
  Study s;
  s.basis = basis;
  s.alpha = alpha;
  s.comparisons = all_comparisons(rows, nested, alpha);
  s.tables = appendix_tables(rows, s.comparisons, nested);
  s.ranking = rank_by_shift(rows);
  s.preferred = choose_preferred(rows, s.comparisons, alpha);
  s.rows = std::move(rows);
  return s;
}

Study run_study(const Deck& deck, unsigned threads) {
  return run_study(deck, threads, SchemeReuse::Shared);
}

Study run_study(const Deck& deck, unsigned threads, SchemeReuse reuse) {
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  threads = std::min<unsigned>(threads, std::max<std::size_t>(1, deck.study.size()));
  std::vector<StudyRow> rows(deck.study.size());
  std::atomic<std::size_t> next{0};
  const auto start = Clock::now();
  std::optional<StudyContext> context;
  if (reuse == SchemeReuse::Shared) context = study_context(deck);
  // Each worker takes the next scheme; every result lands in its scheme's slot, so the order
  // of the rows, and everything after, does not depend on the scheduling.
  const auto work = [&] {
#ifdef _OPENMP
    // CHOLMOD's OpenMP teams would compete with the other workers for the same cores.
    omp_set_num_threads(1);
#endif
    for (std::size_t i = next++; i < rows.size(); i = next++)
      rows[i] = adjust_scheme(deck, deck.study[i], context ? &*context : nullptr);
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  const double wall = std::chrono::duration<double>(Clock::now() - start).count();

  std::vector<Allocation> allocations;
  allocations.reserve(deck.study.size());
  for (const SchemeCode& scheme : deck.study) allocations.push_back(allocate(scheme, deck.network));
  NestingTest nested = [&allocations](std::size_t coarse, std::size_t fine) {
    return is_constraint_of(allocations[coarse], allocations[fine]);
  };
  if (reuse == SchemeReuse::Shared) nested = CategoryNesting(allocations);
  Study s = analyse_study(std::move(rows), nested, NestingBasis::Allocations, deck.options.alpha);
  s.wall_seconds = wall;
  s.threads = static_cast<int>(threads);
  return s;
}

// ---------------------------------------------------------------------------------------------
// Tables of prior results

PriorResultsError::PriorResultsError(int line, int column, const std::string& message)
    : std::runtime_error("line " + std::to_string(line) + ", column " + std::to_string(column) +
                         ": " + message),
      line_(line),
      column_(column) {}

namespace {

struct Token {
  std::string text;
  int column = 0;  ///< 1-based
};

std::vector<Token> tokens_of(std::string_view line) {
  std::vector<Token> tokens;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    if (i >= line.size()) break;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
    tokens.push_back({std::string(line.substr(start, i - start)), static_cast<int>(start) + 1});
  }
  return tokens;
}

bool is_integer(const std::string& text) {
  return !text.empty() &&
         std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; });
}

int parse_df(const Token& t, int line) {
  if (!is_integer(t.text) || t.text.size() > 9)
    throw PriorResultsError(
        line, t.column,
        "expected the degrees of freedom, a whole number > 0, found \"" + t.text + "\"");
  const int df = std::stoi(t.text);
  if (df <= 0)
    throw PriorResultsError(line, t.column, "the degrees of freedom must be > 0, found " + t.text);
  return df;
}

double parse_number(const Token& t, int line, const std::string& what) {
  std::size_t used = 0;
  double value = 0.0;
  try {
    value = std::stod(t.text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != t.text.size() || !std::isfinite(value) || value < 0.0)
    throw PriorResultsError(line, t.column,
                            "expected " + what + ", a number >= 0, found \"" + t.text + "\"");
  return value;
}

}  // namespace

std::vector<StudyRow> read_prior_results(std::string_view text) {
  std::vector<StudyRow> rows;
  std::map<std::string, int> seen;
  int number = 0;
  for (std::size_t pos = 0; pos <= text.size();) {
    const std::size_t end = std::min(text.find('\n', pos), text.size());
    std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++number;
    if (const auto hash = line.find('#'); hash != std::string_view::npos)
      line = line.substr(0, hash);
    std::vector<Token> t = tokens_of(line);
    if (t.empty()) continue;
    // An optional leading adjustment number, as Appendix 1 prints it.
    if (is_integer(t.front().text)) t.erase(t.begin());
    if (t.size() < 3 || t.size() > 4)
      throw PriorResultsError(number, t.empty() ? 1 : t.front().column,
                              "expected CODE DF VARIANCE_OF_UNIT_WEIGHT or CODE DF VTPV "
                              "VARIANCE_OF_UNIT_WEIGHT, found " +
                                  std::to_string(t.size()) + " fields");
    StudyRow row;
    const auto code = SchemeCode::parse(t[0].text);
    if (!code)
      throw PriorResultsError(number, t[0].column,
                              "expected a scheme code of three or nine letters A-F ('-' for off), "
                              "found \"" +
                                  t[0].text + "\"");
    row.scheme = *code;
    row.code = code->to_string();
    if (const auto [it, fresh] = seen.emplace(row.code, number); !fresh)
      throw PriorResultsError(
          number, t[0].column,
          "scheme " + row.code + " already given on line " + std::to_string(it->second));
    row.degrees_of_freedom = parse_df(t[1], number);
    const double variance = parse_number(t.back(), number, "the variance of unit weight");
    row.variance_of_unit_weight = variance;
    row.vtpv =
        t.size() == 4 ? parse_number(t[2], number, "V'PV") : variance * row.degrees_of_freedom;
    if (!(row.vtpv > 0.0))
      throw PriorResultsError(number, t.back().column, "V'PV must be > 0 for an F-test");
    rows.push_back(std::move(row));
  }
  return rows;
}

Study compare_prior_results(std::vector<StudyRow> rows, double alpha) {
  std::vector<SchemeCode> schemes;
  for (const StudyRow& r : rows) schemes.push_back(r.scheme);
  const NestingTest nested = [schemes](std::size_t coarse, std::size_t fine) {
    return letters_nest(schemes[coarse], schemes[fine]);
  };
  return analyse_study(std::move(rows), nested, NestingBasis::Letters, alpha);
}

}  // namespace inertc
