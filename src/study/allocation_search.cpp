#include "inertc/study/allocation_search.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <ctime>
#include <exception>
#include <iomanip>
#include <limits>
#include <map>
#include <optional>
#include <queue>
#include <random>
#include <sstream>
#include <thread>

#include "inertc/adjustment/adjustment.hpp"
#include "inertc/adjustment/covariance_cliques.hpp"
#include "inertc/deck/deck_error.hpp"
#include "inertc/deck/option_ranges.hpp"
#include "inertc/solve/normal_equations.hpp"
#include "inertc/solve/observation_equations.hpp"
#include "inertc/solve/solver.hpp"
#include "inertc/solve/threads.hpp"
#include "inertc/study/prior_results.hpp"
#include "inertc/study/study.hpp"

namespace inertc {

namespace {

constexpr std::array<AllocationLetter, kSearchLetters> kSearchLetterValues{
    AllocationLetter::A, AllocationLetter::B, AllocationLetter::C,
    AllocationLetter::D, AllocationLetter::E, AllocationLetter::F};

constexpr std::string_view kLetterChars = "ABCDEF";

// 6^k for k = 0..9.
constexpr std::array<std::uint64_t, kCategories + 1> kPowers{
    1, 6, 36, 216, 1296, 7776, 46656, 279936, 1679616, 10077696};

SchemeCode uniform_scheme(AllocationLetter letter) {
  SchemeCode code;
  code.letters.fill(letter);
  return code;
}

double cpu_seconds() {
  return static_cast<double>(std::clock()) / CLOCKS_PER_SEC;
}

}  // namespace

std::uint64_t search_index(const SchemeCode& scheme) {
  std::uint64_t index = 0;
  for (int c = 0; c < kCategories; ++c) {
    const auto letter = static_cast<std::uint64_t>(scheme.letters[c]);
    if (scheme.letters[c] == AllocationLetter::Off)
      throw std::invalid_argument("search_index: a category is off");
    index = index * kSearchLetters + letter;
  }
  return index;
}

SchemeCode scheme_at(std::uint64_t index) {
  if (index >= kSearchSpaceSize) throw std::out_of_range("scheme_at: beyond 6^9");
  SchemeCode code;
  for (int c = kCategories - 1; c >= 0; --c) {
    code.letters[c] = kSearchLetterValues[index % kSearchLetters];
    index /= kSearchLetters;
  }
  return code;
}

std::string nine_letter_code(const SchemeCode& scheme) {
  std::string text;
  for (AllocationLetter letter : scheme.letters)
    text += letter == AllocationLetter::Off ? '-' : kLetterChars[static_cast<std::size_t>(letter)];
  return text;
}

SearchSlice shard_slice(int k, int n) {
  if (n < 1 || k < 1 || k > n) throw std::invalid_argument("shard_slice: k must be in 1..n");
  const auto nn = static_cast<std::uint64_t>(n);
  return {static_cast<std::uint64_t>(k - 1) * kSearchSpaceSize / nn,
          static_cast<std::uint64_t>(k) * kSearchSpaceSize / nn};
}

double bic(double vtpv, int observations, int degrees_of_freedom) {
  const double n = observations;
  return n * std::log(vtpv / n) + (n - degrees_of_freedom) * std::log(n);
}

double aic(double vtpv, int observations, int degrees_of_freedom) {
  const double n = observations;
  return n * std::log(vtpv / n) + 2.0 * (n - degrees_of_freedom);
}

// ---------------------------------------------------------------------------------------------
// The reduced finest system

AllocationScreen::AllocationScreen(const Deck& deck, const std::vector<double>& stations) {
  const Network& network = deck.network;
  legs_ = network.legs.size();
  const int legs = static_cast<int>(legs_);
  Deck fine = deck;
  fine.allocation_source = AllocationSource::Scheme;
  fine.scheme = uniform_scheme(AllocationLetter::A);
  fine.scheme_text = nine_letter_code(fine.scheme);
  fine.controls.clear();
  fine.allocation = allocate(fine.scheme, network);
  fine.weights.clear();  // *PW* rows depend on the scheme: added per node (Letter)
  const UnknownIndex index(network.stations.size(), fine.allocation);
  station_unknowns_ = index.station_unknowns();
  if (stations.size() != static_cast<std::size_t>(station_unknowns_))
    throw std::invalid_argument("AllocationScreen: three coordinates per station expected");
  const std::vector<Observation> obs = observations(fine, index);
  base_observations_ = static_cast<int>(obs.size());
  std::vector<double> weights;
  for (const Observation& o : obs) weights.push_back(weight(o, deck.options.variance));
  Eigen::VectorXd x = Eigen::VectorXd::Zero(index.size());
  for (int k = 0; k < station_unknowns_; ++k) x[k] = stations[static_cast<std::size_t>(k)];
  const LinearisedSystem system = linearised_system(obs, std::move(weights), x);
  const double ltpl = system.weighted_square_sum();
  NormalEquations normal(obs, index.size());
  normal.assemble(system.rows, system.weights, system.misclosures);

  // Split the scaled system D N D into stations (s) and parameters (p).
  const int ns = station_unknowns_;
  const int np = index.size() - ns;
  const Eigen::SparseMatrix<double>& scaled = normal.scaled_matrix();  // upper
  const Eigen::VectorXd b = normal.scaled_rhs();
  Eigen::SparseMatrix<double> nss = scaled.topLeftCorner(ns, ns);
  Eigen::MatrixXd nsp = Eigen::MatrixXd(scaled.topRightCorner(ns, np));
  Eigen::MatrixXd npp = Eigen::MatrixXd(scaled.bottomRightCorner(np, np));
  npp = npp.selfadjointView<Eigen::Upper>();
  CholeskySolver solver;
  solver.analyse(nss, std::nullopt);
  bool determined = solver.factorise(nss);
  if (determined) {
    const Eigen::VectorXd ratios = solver.pivot_ratios();
    determined = ratios.minCoeff() >= kSingularPivotRatio;
  }
  if (!determined)
    throw AdjustmentError(
        "the allocation search cannot eliminate the station coordinates: with the system "
        "parameters held at zero the observations do not determine them");
  Eigen::MatrixXd z(ns, np);
  for (int j = 0; j < np; ++j) z.col(j) = solver.solve(nsp.col(j));
  const Eigen::VectorXd zb = solver.solve(b.head(ns));
  Eigen::MatrixXd reduced = npp - nsp.transpose() * z;
  Eigen::VectorXd rhs = b.tail(np) - nsp.transpose() * zb;
  constant_ = ltpl - b.head(ns).dot(zb);
  // Back to the unknowns' own units: the aggregation sums parameters, not scaled ones.
  const Eigen::VectorXd inverse_scale = normal.scale().tail(np).cwiseInverse();
  reduced = inverse_scale.asDiagonal() * reduced * inverse_scale.asDiagonal();
  rhs = inverse_scale.cwiseProduct(rhs);
  reduced_.assign(reduced.data(), reduced.data() + reduced.size());
  rhs_.assign(rhs.data(), rhs.data() + rhs.size());
  const Eigen::VectorXd diagonal = Eigen::VectorXd(normal.matrix().diagonal()).tail(np);

  letters_.assign(kCategories, std::vector<Letter>(kSearchLetters));
  for (int l = 0; l < kSearchLetters; ++l) {
    const Allocation allocation = allocate(uniform_scheme(kSearchLetterValues[l]), network);
    for (int c = 0; c < kCategories; ++c) {
      Letter& letter = letters_[c][l];
      letter.sets = allocation.count(c);
      letter.set_of_leg.resize(legs_);
      letter.diagonal.assign(static_cast<std::size_t>(letter.sets), 0.0);
      letter.pw_weight.assign(static_cast<std::size_t>(letter.sets), 0.0);
      letter.pw_rhs.assign(static_cast<std::size_t>(letter.sets), 0.0);
      for (int leg = 0; leg < legs; ++leg) {
        const int set = *allocation.parameter(static_cast<std::size_t>(leg), c) - 1;
        letter.set_of_leg[static_cast<std::size_t>(leg)] = set;
        letter.diagonal[static_cast<std::size_t>(set)] += diagonal[c * legs + leg];
      }
      // *PW* records as scheme_deck keeps them: all of a category's parameters, or one that
      // exists in this allocation. Observation p at x = 0: L = -value.
      for (const ParameterWeight& w : deck.weights) {
        if (w.category != c) continue;
        if (w.number && *w.number > letter.sets) continue;
        const double p = deck.options.variance / (w.sd * w.sd);
        const int first = w.number ? *w.number - 1 : 0;
        const int last = w.number ? *w.number : letter.sets;
        for (int k = first; k < last; ++k) {
          letter.pw_weight[static_cast<std::size_t>(k)] += p;
          letter.diagonal[static_cast<std::size_t>(k)] += p;
          letter.pw_rhs[static_cast<std::size_t>(k)] += p * w.value;
          letter.pw_constant += p * w.value * w.value;
          ++letter.pw_rows;
        }
      }
    }
  }
}

AllocationScreen::AllocationScreen(const Deck& deck, const AdjustmentResult& adjusted)
    : AllocationScreen(deck, std::vector<double>(
                                 adjusted.values.data(),
                                 adjusted.values.data() + adjusted.unknowns.station_unknowns())) {}

// The walk down the tree of categories. Level k holds, for categories k..8, the per-leg
// parameters' normal equations with the stations and the coarse parameters of categories
// 0..k-1 eliminated: matrix (9-k)L square, right-hand side, constant.
struct AllocationScreen::Walk {
  const AllocationScreen& screen;
  int legs;
  std::array<Eigen::MatrixXd, kCategories + 1> matrix;
  std::array<Eigen::VectorXd, kCategories + 1> rhs;
  std::array<double, kCategories + 1> constant{};
  std::array<int, kCategories + 1> parameters{};
  std::array<int, kCategories + 1> extra_rows{};
  SchemeCode code;
  // Work space of one step.
  Eigen::MatrixXd block;
  Eigen::VectorXd block_rhs;
  Eigen::MatrixXd coupling;
  Eigen::VectorXd equilibration;

  explicit Walk(const AllocationScreen& s) : screen(s), legs(static_cast<int>(s.legs_)) {
    const int n = kCategories * legs;
    matrix[0] = Eigen::Map<const Eigen::MatrixXd>(s.reduced_.data(), n, n);
    rhs[0] = Eigen::Map<const Eigen::VectorXd>(s.rhs_.data(), n);
    constant[0] = s.constant_;
    code = uniform_scheme(AllocationLetter::A);
  }

  // Eliminates category k's coarse parameters under letter l from level k into level k + 1.
  // Returns false when the scheme is singular there.
  bool step(int k, int l) {
    const Letter& letter =
        screen.letters_[static_cast<std::size_t>(k)][static_cast<std::size_t>(l)];
    const int m = letter.sets;
    const Eigen::MatrixXd& r = matrix[static_cast<std::size_t>(k)];
    const Eigen::VectorXd& v = rhs[static_cast<std::size_t>(k)];
    const int rest = static_cast<int>(r.rows()) - legs;
    const std::vector<int>& set = letter.set_of_leg;
    block.setZero(m, m);
    block_rhs.setZero(m);
    if (m == legs && l == 0) {  // letter A: no aggregation
      block = r.topLeftCorner(legs, legs);
      block_rhs = v.head(legs);
    } else {
      for (int j = 0; j < legs; ++j) {
        const int sj = set[static_cast<std::size_t>(j)];
        block_rhs[sj] += v[j];
        for (int i = 0; i < legs; ++i) block(set[static_cast<std::size_t>(i)], sj) += r(i, j);
      }
    }
    for (int a = 0; a < m; ++a) {
      block(a, a) += letter.pw_weight[static_cast<std::size_t>(a)];
      block_rhs[a] += letter.pw_rhs[static_cast<std::size_t>(a)];
    }
    // Equilibrate by the unreduced diagonal: the pivots are then the pivot ratios.
    equilibration.resize(m);
    for (int a = 0; a < m; ++a) {
      const double d = letter.diagonal[static_cast<std::size_t>(a)];
      if (!(d > 0.0)) return false;
      equilibration[a] = 1.0 / std::sqrt(d);
    }
    block = equilibration.asDiagonal() * block * equilibration.asDiagonal();
    block_rhs = equilibration.cwiseProduct(block_rhs);
    Eigen::LLT<Eigen::MatrixXd, Eigen::Lower> llt(block);
    if (llt.info() != Eigen::Success) return false;
    const auto factor = llt.matrixL();
    const Eigen::MatrixXd& lower = llt.matrixLLT();
    for (int a = 0; a < m; ++a)
      if (!(lower(a, a) * lower(a, a) >= kSingularPivotRatio)) return false;
    factor.solveInPlace(block_rhs);  // L^-1 E G'r
    const auto next = static_cast<std::size_t>(k + 1);
    constant[next] =
        constant[static_cast<std::size_t>(k)] + letter.pw_constant - block_rhs.squaredNorm();
    parameters[next] = parameters[static_cast<std::size_t>(k)] + m;
    extra_rows[next] = extra_rows[static_cast<std::size_t>(k)] + letter.pw_rows;
    code.letters[static_cast<std::size_t>(k)] = kSearchLetterValues[static_cast<std::size_t>(l)];
    if (rest == 0) return true;
    // coupling' = L^-1 E G' R_k,rest  (m x rest)
    if (m == legs && l == 0) {
      coupling = r.bottomLeftCorner(rest, legs).transpose();
    } else {
      coupling.setZero(m, rest);
      for (int j = 0; j < legs; ++j)
        coupling.row(set[static_cast<std::size_t>(j)]) +=
            r.bottomLeftCorner(rest, legs).col(j).transpose();
    }
    coupling = equilibration.asDiagonal() * coupling;
    factor.solveInPlace(coupling);
    Eigen::MatrixXd& out = matrix[next];
    out = r.bottomRightCorner(rest, rest);
    out.selfadjointView<Eigen::Lower>().rankUpdate(coupling.transpose(), -1.0);
    out.triangularView<Eigen::StrictlyUpper>() = out.transpose();
    rhs[next] = v.tail(rest) - coupling.transpose() * block_rhs;
    return true;
  }

  ScreenedScheme result(bool singular, int depth) const {
    ScreenedScheme s;
    s.scheme = code;
    s.singular = singular;
    if (singular) return s;
    s.parameters = parameters[static_cast<std::size_t>(depth)];
    s.observations = screen.base_observations_ + extra_rows[static_cast<std::size_t>(depth)];
    s.degrees_of_freedom = s.observations - screen.station_unknowns_ - s.parameters;
    s.vtpv = constant[static_cast<std::size_t>(depth)];
    return s;
  }

  // Depth-first over the schemes of [first, last) below the node at depth k whose prefix
  // has index `prefix` (letters of categories 0..k-1).
  void descend(int k, std::uint64_t prefix, SearchSlice slice,
               const std::function<void(const ScreenedScheme&)>& visit) {
    const std::uint64_t width = kPowers[static_cast<std::size_t>(kCategories - 1 - k)];
    for (int l = 0; l < kSearchLetters; ++l) {
      const std::uint64_t node = prefix * kSearchLetters + static_cast<std::uint64_t>(l);
      const std::uint64_t lo = node * width;
      const std::uint64_t hi = lo + width;
      if (hi <= slice.first || lo >= slice.last) continue;
      const bool ok = step(k, l);
      if (!ok) {
        // A singular leading block makes every scheme under the node singular.
        for (std::uint64_t i = std::max(lo, slice.first); i < std::min(hi, slice.last); ++i) {
          ScreenedScheme s;
          s.scheme = scheme_at(i);
          s.singular = true;
          visit(s);
        }
        continue;
      }
      if (k == kCategories - 1)
        visit(result(false, kCategories));
      else
        descend(k + 1, node, slice, visit);
    }
  }
};

ScreenedScheme AllocationScreen::screen(const SchemeCode& scheme) const {
  Walk walk(*this);
  for (int k = 0; k < kCategories; ++k) {
    const auto l = static_cast<int>(scheme.letters[static_cast<std::size_t>(k)]);
    if (scheme.letters[static_cast<std::size_t>(k)] == AllocationLetter::Off)
      throw std::invalid_argument("AllocationScreen::screen: a category is off");
    if (!walk.step(k, l)) {
      ScreenedScheme s;
      s.scheme = scheme;
      s.singular = true;
      return s;
    }
  }
  return walk.result(false, kCategories);
}

std::array<ScreenedScheme, kSearchLetters> AllocationScreen::screen_variants(const SchemeCode& base,
                                                                             int category) const {
  std::array<ScreenedScheme, kSearchLetters> out;
  Walk walk(*this);
  const auto letter_of = [&base](int k) {
    if (base.letters[static_cast<std::size_t>(k)] == AllocationLetter::Off)
      throw std::invalid_argument("AllocationScreen::screen_variants: a category is off");
    return static_cast<int>(base.letters[static_cast<std::size_t>(k)]);
  };
  bool singular = false;
  for (int k = 0; k < category && !singular; ++k) singular = !walk.step(k, letter_of(k));
  for (int l = 0; l < kSearchLetters; ++l) {
    SchemeCode code = base;
    code.letters[static_cast<std::size_t>(category)] =
        kSearchLetterValues[static_cast<std::size_t>(l)];
    bool bad = singular || !walk.step(category, l);
    for (int k = category + 1; k < kCategories && !bad; ++k) bad = !walk.step(k, letter_of(k));
    out[static_cast<std::size_t>(l)] = bad ? ScreenedScheme{} : walk.result(false, kCategories);
    out[static_cast<std::size_t>(l)].scheme = code;
    out[static_cast<std::size_t>(l)].singular = bad;
  }
  return out;
}

void AllocationScreen::screen_all(SearchSlice slice,
                                  const std::function<void(const ScreenedScheme&)>& visit) const {
  if (slice.first >= slice.last) return;
  Walk walk(*this);
  walk.descend(0, 0, slice, visit);
}

SchemeCode common_refinement(const Network& network, const SchemeCode& a, const SchemeCode& b) {
  SchemeCode out = a;
  for (int c = 0; c < kCategories; ++c) {
    const auto at = static_cast<std::size_t>(c);
    // Letters are compared as uniform schemes: a category's sets depend on its letter only.
    const Allocation aa = allocate(uniform_scheme(a.letters[at]), network);
    const Allocation ab = allocate(uniform_scheme(b.letters[at]), network);
    int fewest = -1;
    for (AllocationLetter l : kSearchLetterValues) {
      const Allocation af = allocate(uniform_scheme(l), network);
      if (!is_constraint_of(aa, af) || !is_constraint_of(ab, af)) continue;
      if (fewest < 0 || af.count(c) < fewest) {
        fewest = af.count(c);
        out.letters[at] = l;
      }
    }
  }
  return out;
}

bool f_tests_cannot_tell_apart(const AllocationScreen& screen, const Network& network,
                               const SchemeCode& a, const SchemeCode& b, double alpha) {
  const ScreenedScheme fine = screen.screen(common_refinement(network, a, b));
  for (const SchemeCode& s : {a, b}) {
    const ScreenedScheme coarse = screen.screen(s);
    if (coarse.degrees_of_freedom == fine.degrees_of_freedom) continue;
    if (f_test(fine.vtpv, fine.degrees_of_freedom, coarse.vtpv, coarse.degrees_of_freedom, alpha)
            .rejected)
      return false;
  }
  return true;
}

// ---------------------------------------------------------------------------------------------
// The search

std::string to_string(SearchMode mode) {
  return mode == SearchMode::Search ? "SEARCH" : "EXHAUSTIVE";
}

namespace {

SearchRow make_row(const ScreenedScheme& s, const std::optional<SearchRow>& finest, double alpha) {
  SearchRow row;
  row.scheme = s.scheme;
  row.code = nine_letter_code(s.scheme);
  row.parameters = s.parameters;
  row.observations = s.observations;
  row.degrees_of_freedom = s.degrees_of_freedom;
  row.vtpv = s.vtpv;
  row.variance_of_unit_weight = s.degrees_of_freedom > 0 ? s.vtpv / s.degrees_of_freedom : 0.0;
  row.bic = bic(s.vtpv, s.observations, s.degrees_of_freedom);
  row.aic = aic(s.vtpv, s.observations, s.degrees_of_freedom);
  if (finest && finest->degrees_of_freedom < s.degrees_of_freedom) {
    row.against_finest =
        f_test(finest->vtpv, finest->degrees_of_freedom, s.vtpv, s.degrees_of_freedom, alpha);
    row.rejected = row.against_finest->rejected;
  }
  return row;
}

// Ranking order: lower BIC first, then the lower index (deterministic across shards).
bool ranks_before(const SearchRow& a, const SearchRow& b) {
  if (a.bic != b.bic) return a.bic < b.bic;
  return search_index(a.scheme) < search_index(b.scheme);
}

// The rows nested with the best one (either way) whose F-test against it does not reject.
std::vector<std::string> indistinguishable_from(const Deck* deck, const SearchRow& best,
                                                const std::vector<SearchRow>& rows, double alpha) {
  std::vector<std::string> codes;
  for (const SearchRow& row : rows) {
    if (row.code == best.code) continue;
    const bool row_coarser = row.degrees_of_freedom > best.degrees_of_freedom;
    const SearchRow& fine = row_coarser ? best : row;
    const SearchRow& coarse = row_coarser ? row : best;
    if (fine.degrees_of_freedom == coarse.degrees_of_freedom) continue;
    const bool nested = deck ? is_constraint_of(allocate(coarse.scheme, deck->network),
                                                allocate(fine.scheme, deck->network))
                             : letters_nest(coarse.scheme, fine.scheme);
    if (!nested) continue;
    const FTest t =
        f_test(fine.vtpv, fine.degrees_of_freedom, coarse.vtpv, coarse.degrees_of_freedom, alpha);
    if (!t.rejected) codes.push_back(row.code);
  }
  return codes;
}

struct Candidate {
  SearchRow row;
  bool acceptable = false;
};

// One stepwise walk. `accept(candidate, current)` decides; the coarsest acceptable candidate
// (most DF, then the lower F probability, then the letter order) is taken.
SearchRow stepwise(const Deck& deck, const AllocationScreen& screen, const SearchRow& finest,
                   double alpha, std::uint64_t& screened,
                   const std::function<bool(const SearchRow&, const SearchRow&)>& accept,
                   std::vector<SearchRow>* path, std::vector<std::string>* steps, bool f_tests) {
  SearchRow current = finest;
  std::array<Allocation, kSearchLetters> per_letter;
  for (int l = 0; l < kSearchLetters; ++l) {
    SchemeCode u;
    u.letters.fill(kSearchLetterValues[static_cast<std::size_t>(l)]);
    per_letter[static_cast<std::size_t>(l)] = allocate(u, deck.network);
  }
  // nests[c][f][k]: letter k of category c is a constraint of letter f of it.
  std::array<std::array<std::array<bool, kSearchLetters>, kSearchLetters>, kCategories> nests{};
  for (int c = 0; c < kCategories; ++c)
    for (int f = 0; f < kSearchLetters; ++f)
      for (int k = 0; k < kSearchLetters; ++k) {
        bool ok = true;
        std::map<int, int> coarse_of_fine;
        for (std::size_t leg = 0; leg < deck.network.legs.size() && ok; ++leg) {
          const int pf = *per_letter[static_cast<std::size_t>(f)].parameter(leg, c);
          const int pk = *per_letter[static_cast<std::size_t>(k)].parameter(leg, c);
          const auto [it, inserted] = coarse_of_fine.try_emplace(pf, pk);
          if (!inserted && it->second != pk) ok = false;
        }
        nests[static_cast<std::size_t>(c)][static_cast<std::size_t>(f)]
             [static_cast<std::size_t>(k)] = ok;
      }
  bool changed = true;
  while (changed) {
    changed = false;
    for (int c = 0; c < kCategories; ++c) {
      const auto from =
          static_cast<std::size_t>(current.scheme.letters[static_cast<std::size_t>(c)]);
      std::optional<SearchRow> chosen;
      bool any = false;
      for (int l = 0; l < kSearchLetters; ++l)
        any = any || (static_cast<std::size_t>(l) != from &&
                      nests[static_cast<std::size_t>(c)][from][static_cast<std::size_t>(l)]);
      if (!any) continue;
      const auto variants = screen.screen_variants(current.scheme, c);
      std::vector<std::pair<int, SearchRow>> acceptable;
      for (int l = 0; l < kSearchLetters; ++l) {
        if (static_cast<std::size_t>(l) == from) continue;
        if (!nests[static_cast<std::size_t>(c)][from][static_cast<std::size_t>(l)]) continue;
        const ScreenedScheme& s = variants[static_cast<std::size_t>(l)];
        ++screened;
        if (s.singular || s.degrees_of_freedom <= current.degrees_of_freedom) continue;
        SearchRow row = make_row(s, finest, alpha);
        if (!accept(row, current)) continue;
        acceptable.push_back({l, row});
      }
      for (const auto& [l, row] : acceptable) {
        // With the F-tests: not significantly worse than a finer acceptable alternative of
        // the same category that it is a constraint of (a test of fewer constraints has
        // more power to see the one that matters).
        bool worse = false;
        for (const auto& [k, finer] : acceptable)
          if (f_tests && finer.degrees_of_freedom < row.degrees_of_freedom &&
              nests[static_cast<std::size_t>(c)][static_cast<std::size_t>(k)]
                   [static_cast<std::size_t>(l)] &&
              f_test(finer.vtpv, finer.degrees_of_freedom, row.vtpv, row.degrees_of_freedom, alpha)
                  .rejected)
            worse = true;
        if (worse) continue;
        const double p = row.against_finest ? row.against_finest->probability : 0.0;
        if (!chosen || row.degrees_of_freedom > chosen->degrees_of_freedom ||
            (row.degrees_of_freedom == chosen->degrees_of_freedom &&
             p < (chosen->against_finest ? chosen->against_finest->probability : 0.0)))
          chosen = row;
      }
      if (chosen) {
        if (steps) {
          std::ostringstream sentence;
          sentence << "S" << c + 1 << ": " << current.code << " -> " << chosen->code << " (DF "
                   << chosen->degrees_of_freedom;
          if (chosen->against_finest)
            sentence << ", F against the finest " << chosen->against_finest->statistic
                     << ", probability " << chosen->against_finest->probability;
          sentence << ")";
          steps->push_back(sentence.str());
        }
        current = *chosen;
        if (path) path->push_back(current);
        changed = true;
      }
    }
  }
  return current;
}

void readjust(const Deck& deck, SearchRow& row) {
  try {
    const Deck copy = scheme_deck(deck, row.scheme);
    const AdjustmentResult r = adjust(copy, {.ordering = ordering_for(OrderingMethod::Amd),
                                             .observation_statistics = false,
                                             .covariance_cliques = listing_cliques(false),
                                             .ordering_figures = false});
    row.exact_iterations = static_cast<int>(r.iterations.size());
    if (!r.converged)
      row.exact_failure = convergence_failure(copy, r);
    else
      row.exact_vtpv = r.vtpv;
  } catch (const std::exception& e) {
    row.exact_failure = e.what();
  }
}

// A rigorous adjustment of one scheme: its V'PV, or why it failed.
struct ExactAdjustment {
  std::optional<double> vtpv;
  std::optional<int> iterations;
  std::string failure;
};

ExactAdjustment exact_adjustment(const Deck& deck, const SchemeCode& scheme) {
  SearchRow row;
  row.scheme = scheme;
  readjust(deck, row);
  return {row.exact_vtpv, row.exact_iterations, row.exact_failure};
}

// A member's row: the screened figures; its test is the set's own, made once it is adjusted
// (member_test).
SearchRow member_of(const ScreenedScheme& s) {
  return make_row(s, std::nullopt, 0.0);
}

void member_test(SearchRow& m, const ConfidenceRule& rule) {
  m.against_finest = rule.test(m.degrees_of_freedom, m.exact_vtpv ? *m.exact_vtpv : m.vtpv);
  m.rejected = m.against_finest && m.against_finest->rejected;
}

bool parsimony_before(const SearchRow& a, const SearchRow& b) {
  return more_parsimonious(a, b, false);
}

// What one slice's screening gives: the `keep` best rows by BIC (members of the confidence set
// only, when there is a rule), the members the screen decides, the schemes it leaves undecided
// and the most parsimonious members it decided.
struct Screening {
  std::vector<SearchRow> rows;
  std::vector<std::uint32_t> members;
  std::vector<ScreenedScheme> undecided;
  std::vector<SearchRow> parsimonious;
};

// Keeps the `keep` best of a max-heap (the worst on top) under `before`.
template <typename T, typename Before>
void offer(std::vector<T>& heap, std::size_t keep, T item, Before before) {
  heap.push_back(std::move(item));
  std::push_heap(heap.begin(), heap.end(), before);
  if (heap.size() > keep) {
    std::pop_heap(heap.begin(), heap.end(), before);
    heap.pop_back();
  }
}

void offer_row(std::vector<SearchRow>& heap, std::size_t keep, const ScreenedScheme& s,
               const SearchRow& finest, double alpha) {
  if (keep == 0) return;
  const double b = bic(s.vtpv, s.observations, s.degrees_of_freedom);
  if (heap.size() == keep &&
      !(b < heap.front().bic ||
        (b == heap.front().bic && search_index(s.scheme) < search_index(heap.front().scheme))))
    return;
  offer(heap, keep, make_row(s, finest, alpha), ranks_before);
}

void offer_member(std::vector<SearchRow>& heap, const ScreenedScheme& s) {
  if (heap.size() == kParsimonious) {
    const SearchRow& worst = heap.front();
    if (s.parameters > worst.parameters ||
        (s.parameters == worst.parameters &&
         (s.vtpv > worst.vtpv ||
          (s.vtpv == worst.vtpv && search_index(s.scheme) > search_index(worst.scheme)))))
      return;
  }
  offer(heap, kParsimonious, member_of(s), parsimony_before);
}

// Every scheme of a slice, screened on `threads` threads (each its own sub-slice).
Screening exhaustive(const AllocationScreen& screen, SearchSlice slice, std::size_t keep,
                     const SearchRow& finest, double alpha, const ConfidenceRule* rule,
                     unsigned threads, std::uint64_t& screened, std::uint64_t& singular) {
  const std::uint64_t size = slice.last - slice.first;
  threads = pool_size(threads, size);
  struct Part {
    std::vector<SearchRow> heap;  // a max-heap by ranks_before: the worst kept on top
    std::vector<std::uint32_t> members;
    std::vector<ScreenedScheme> undecided;
    std::vector<SearchRow> parsimonious;  // a max-heap by parsimony_before
    std::uint64_t screened = 0, singular = 0;
  };
  std::vector<Part> parts(threads);
  parallel_for(threads, threads, [&](std::size_t t) {
    const SearchSlice sub{slice.first + size * t / threads, slice.first + size * (t + 1) / threads};
    Part& part = parts[t];
    screen.screen_all(sub, [&](const ScreenedScheme& s) {
      ++part.screened;
      if (s.singular || s.degrees_of_freedom <= 0) {
        ++part.singular;
        return;
      }
      if (rule) {
        // The confidence set: the BIC ranking is of its members only.
        switch (rule->screened(s.degrees_of_freedom, s.vtpv)) {
          case ConfidenceRule::Verdict::Outside:
            return;
          case ConfidenceRule::Verdict::Undecided:
            part.undecided.push_back(s);
            return;
          case ConfidenceRule::Verdict::Inside:
            part.members.push_back(static_cast<std::uint32_t>(search_index(s.scheme)));
            offer_member(part.parsimonious, s);
            break;
        }
      }
      offer_row(part.heap, keep, s, finest, alpha);
    });
  });
  Screening out;
  for (Part& part : parts) {  // the sub-slices in order: the members stay ascending
    screened += part.screened;
    singular += part.singular;
    out.rows.insert(out.rows.end(), part.heap.begin(), part.heap.end());
    out.members.insert(out.members.end(), part.members.begin(), part.members.end());
    out.undecided.insert(out.undecided.end(), part.undecided.begin(), part.undecided.end());
    out.parsimonious.insert(out.parsimonious.end(), part.parsimonious.begin(),
                            part.parsimonious.end());
  }
  return out;
}

}  // namespace

std::optional<ConfidenceRule> make_confidence_rule(const Deck& deck, const AllocationScreen& screen,
                                                   double alpha, unsigned threads,
                                                   std::string& failure) {
  const ScreenedScheme finest = screen.screen(uniform_scheme(AllocationLetter::A));
  if (finest.singular || finest.degrees_of_freedom <= 0) {
    failure = "the finest scheme AAAAAAAAA is not determined";
    return std::nullopt;
  }
  // The probes: the six one-letter schemes, then kRandomProbes drawn over the whole space by a
  // generator of fixed seed (the same schemes for every deck, shard and platform).
  std::vector<SchemeCode> probes;
  for (AllocationLetter l : kSearchLetterValues) probes.push_back(uniform_scheme(l));
  std::mt19937_64 draw(kSearchSpaceSize);
  for (std::size_t i = 0; i < kRandomProbes; ++i)
    probes.push_back(scheme_at(draw() % kSearchSpaceSize));
  std::vector<ScreenedScheme> screened(probes.size());
  std::vector<ExactAdjustment> exact(probes.size());
  parallel_for(probes.size(), threads, [&](std::size_t i) {
    screened[i] = screen.screen(probes[i]);
    if (!screened[i].singular) exact[i] = exact_adjustment(deck, probes[i]);
  });
  if (!exact[0].vtpv) {
    failure = "the rigorous adjustment of the finest scheme AAAAAAAAA failed: " + exact[0].failure;
    return std::nullopt;
  }
  std::vector<double> errors;
  for (std::size_t i = 0; i < probes.size(); ++i)
    if (exact[i].vtpv && *exact[i].vtpv > 0.0)
      errors.push_back(std::abs(screened[i].vtpv - *exact[i].vtpv) / *exact[i].vtpv);
  return ConfidenceRule::make(alpha, finest.degrees_of_freedom, *exact[0].vtpv,
                              allowed_screen_error(errors), finest.observations);
}

bool in_confidence_set(const Deck& deck, const AllocationScreen& screen, const ConfidenceRule& rule,
                       const SchemeCode& scheme) {
  const ScreenedScheme s = screen.screen(scheme);
  if (s.singular || s.degrees_of_freedom <= 0) return false;
  // One scheme is one rigorous adjustment: decided by its exact V'PV (the F-test of §3.3.1
  // itself), never by the screen's, whose error the probes' allowance does not bound.
  const ExactAdjustment exact = exact_adjustment(deck, scheme);
  return rule.inside(s.degrees_of_freedom, exact.vtpv ? *exact.vtpv : s.vtpv);
}

namespace {

void note_error(ConfidenceSet& set, double screened, const ExactAdjustment& exact) {
  if (exact.vtpv && *exact.vtpv > 0.0)
    set.largest_error = std::max(set.largest_error, std::abs(screened - *exact.vtpv) / *exact.vtpv);
}

// Letters that allocate a category alike on the deck's legs (on a small network several do:
// one run of one day makes B, D and F one set), so that schemes equal up to such letters are
// one adjustment (§4.3.1: a scheme is its allocation), adjusted once.
class LetterClasses {
 public:
  explicit LetterClasses(const Network& network) {
    std::array<Allocation, kSearchLetters> uniform;
    for (int l = 0; l < kSearchLetters; ++l)
      uniform[static_cast<std::size_t>(l)] =
          allocate(uniform_scheme(static_cast<AllocationLetter>(l)), network);
    for (int c = 0; c < kCategories; ++c)
      for (int l = 0; l < kSearchLetters; ++l) {
        int same = l;
        for (int k = 0; k < l && same == l; ++k) {
          bool equal = true;
          for (std::size_t leg = 0; leg < uniform[0].leg_count() && equal; ++leg)
            equal = uniform[static_cast<std::size_t>(k)].parameter(leg, c) ==
                    uniform[static_cast<std::size_t>(l)].parameter(leg, c);
          if (equal) same = k;
        }
        canonical_[static_cast<std::size_t>(c)][static_cast<std::size_t>(l)] = same;
      }
  }
  // The search index of the scheme with every letter replaced by the first of its class.
  [[nodiscard]] std::uint64_t key(const SchemeCode& scheme) const {
    std::uint64_t index = 0;
    for (int c = 0; c < kCategories; ++c)
      index = index * kSearchLetters +
              static_cast<std::uint64_t>(canonical_[static_cast<std::size_t>(
                  c)][static_cast<std::size_t>(scheme.letters[static_cast<std::size_t>(c)])]);
    return index;
  }

 private:
  std::array<std::array<int, kSearchLetters>, kCategories> canonical_{};
};

// The rigorous adjustments already made, by LetterClasses::key, kept across the widenings.
using AdjustmentCache = std::map<std::uint64_t, ExactAdjustment>;

// The confidence set of a slice from its screening: the undecided schemes decided by their
// rigorous adjustments (a failed one by its screened V'PV against the bound itself), then the
// most parsimonious members adjusted rigorously and put in order.
ConfidenceSet decide(const Deck& deck, const ConfidenceRule& rule, Screening& screening,
                     std::size_t keep, const SearchRow& finest, double alpha, unsigned threads,
                     const LetterClasses& classes, AdjustmentCache& cache) {
  ConfidenceSet set;
  set.rule = rule;
  set.undecided = screening.undecided.size();
  std::vector<std::uint64_t> keys(screening.undecided.size());
  std::vector<std::uint64_t> fresh;
  for (std::size_t i = 0; i < keys.size(); ++i) {
    keys[i] = classes.key(screening.undecided[i].scheme);
    if (cache.emplace(keys[i], ExactAdjustment{}).second) fresh.push_back(keys[i]);
  }
  std::vector<ExactAdjustment> adjusted(fresh.size());
  parallel_for(fresh.size(), threads,
               [&](std::size_t i) { adjusted[i] = exact_adjustment(deck, scheme_at(fresh[i])); });
  for (std::size_t i = 0; i < fresh.size(); ++i) cache[fresh[i]] = std::move(adjusted[i]);
  std::vector<ExactAdjustment> exact(keys.size());
  for (std::size_t i = 0; i < keys.size(); ++i) exact[i] = cache.at(keys[i]);
  std::vector<SearchRow> heap = std::move(screening.rows);
  std::make_heap(heap.begin(), heap.end(), ranks_before);
  std::vector<SearchRow>& parsimonious = screening.parsimonious;
  std::make_heap(parsimonious.begin(), parsimonious.end(), parsimony_before);
  for (std::size_t i = 0; i < exact.size(); ++i) {
    const ScreenedScheme& s = screening.undecided[i];
    note_error(set, s.vtpv, exact[i]);
    bool inside = false;
    if (exact[i].vtpv) {
      inside = rule.inside(s.degrees_of_freedom, *exact[i].vtpv);
    } else {
      ++set.failed;
      inside = rule.inside(s.degrees_of_freedom, s.vtpv);
    }
    if (!inside) continue;
    ++set.undecided_inside;
    screening.members.push_back(static_cast<std::uint32_t>(search_index(s.scheme)));
    offer_member(parsimonious, s);
    offer_row(heap, keep, s, finest, alpha);
  }
  std::sort(screening.members.begin(), screening.members.end());
  set.members = std::move(screening.members);
  set.count = set.members.size();
  set.letters = letter_counts(set.members);
  std::sort(heap.begin(), heap.end(), ranks_before);
  screening.rows = std::move(heap);
  std::sort(parsimonious.begin(), parsimonious.end(), parsimony_before);
  if (parsimonious.size() > kParsimonious) parsimonious.resize(kParsimonious);
  set.parsimonious = std::move(parsimonious);
  std::vector<ExactAdjustment> top(set.parsimonious.size());
  parallel_for(top.size(), threads, [&](std::size_t i) {
    if (search_index(set.parsimonious[i].scheme) == 0)
      top[i].vtpv = rule.finest_vtpv;
    else
      top[i] = exact_adjustment(deck, set.parsimonious[i].scheme);
  });
  for (std::size_t i = 0; i < top.size(); ++i) {
    SearchRow& m = set.parsimonious[i];
    note_error(set, m.vtpv, top[i]);
    m.exact_vtpv = top[i].vtpv;
    m.exact_failure = top[i].failure;
    member_test(m, rule);
  }
  std::sort(set.parsimonious.begin(), set.parsimonious.end(),
            [](const SearchRow& a, const SearchRow& b) { return more_parsimonious(a, b, true); });
  return set;
}

void readjust_rows(const Deck& deck, AllocationSearch& search, std::size_t exact);
void test_best(const Deck& deck, AllocationSearch& search);

}  // namespace

AllocationSearch run_allocation_search(const Deck& deck, const AllocationScreen& screen,
                                       const SearchRequest& request) {
  const double start = cpu_seconds();
  AllocationSearch search;
  search.mode = request.mode;
  search.alpha = deck.options.alpha;
  const double alpha = search.alpha;
  const ScreenedScheme finest = screen.screen(uniform_scheme(AllocationLetter::A));
  if (finest.singular || finest.degrees_of_freedom <= 0)
    throw AdjustmentError(
        "the allocation search needs the finest scheme AAAAAAAAA (a set of every parameter "
        "per leg) to be determined, with degrees of freedom, as the reference of its F-tests; "
        "the observations do not determine it");
  // Every F-test of the search divides by the finest scheme's V'PV. Below 1e-12 per
  // observation (residuals a millionth of their standard errors, far below the cards' 1e-5"
  // resolution) the observations fit exactly, as a deck whose readings are their *80*
  // positions does (an --plan deck): the statistic is 0/0 or infinite, and no test is possible.
  if (!(finest.vtpv > 1e-12 * static_cast<double>(finest.observations))) {
    std::ostringstream words;
    words << "the observations fit exactly (V'PV = " << std::setprecision(3) << finest.vtpv
          << " with the finest scheme AAAAAAAAA); no F-test is possible, and the allocation "
             "search ranks schemes by F-tests against that scheme: search with the survey's "
             "real readings";
    throw AdjustmentError(words.str());
  }
  search.finest = make_row(finest, std::nullopt, alpha);
  if (request.mode == SearchMode::Search) {
    search.slice = {0, 0};
    search.schemes_screened = 1;
    search.ranking.push_back(search.finest);
    const SearchRow best = stepwise(
        deck, screen, search.finest, alpha, search.schemes_screened,
        [alpha](const SearchRow& candidate, const SearchRow& current) {
          // Not rejected against the finest (all constraints so far together) nor against the
          // current scheme (the one constraint added: the sharper test of it).
          if (candidate.rejected) return false;
          return !f_test(current.vtpv, current.degrees_of_freedom, candidate.vtpv,
                         candidate.degrees_of_freedom, alpha)
                      .rejected;
        },
        &search.ranking, &search.steps, true);
    std::uint64_t extra = 0;
    search.bic_choice =
        stepwise(
            deck, screen, search.finest, alpha, extra,
            [](const SearchRow& c, const SearchRow& cur) { return c.bic < cur.bic; }, nullptr,
            nullptr, false)
            .code;
    search.aic_choice =
        stepwise(
            deck, screen, search.finest, alpha, extra,
            [](const SearchRow& c, const SearchRow& cur) { return c.aic < cur.aic; }, nullptr,
            nullptr, false)
            .code;
    search.schemes_screened += extra;
    search.best = search.ranking.size() - 1;
    (void)best;
  } else {
    search.slice = request.slice;
    search.keep = request.keep;
    std::optional<ConfidenceRule> rule;
    if (request.confidence_set)
      rule =
          make_confidence_rule(deck, screen, alpha, request.threads, search.confidence_set_failure);
    const LetterClasses classes(deck.network);
    AdjustmentCache cache;
    Screening screening;
    for (int widenings = 0;; ++widenings) {
      search.schemes_screened = 0;
      search.singular = 0;
      screening = exhaustive(screen, request.slice, request.keep, search.finest, alpha,
                             rule ? &*rule : nullptr, request.threads, search.schemes_screened,
                             search.singular);
      if (!rule) {
        std::sort(screening.rows.begin(), screening.rows.end(), ranks_before);
        break;
      }
      search.confidence_set = decide(deck, *rule, screening, request.keep, search.finest, alpha,
                                     request.threads, classes, cache);
      // The probes' allowance is a guess at the screen's error; the schemes it left undecided,
      // those nearest the bound, measure it where membership turns on it. While they err by
      // more than 1 / kWideningMargin of the allowance, a scheme just outside the band could
      // be on the wrong side of the bound: the allowance is widened to kWideningMargin times
      // the error seen and the slice screened again (the rule is the same for every shard up
      // to this measured allowance, which merge_sets takes the largest of).
      const double seen = search.confidence_set->largest_error;
      if (seen * kWideningMargin <= rule->screen_error || widenings == kMaxWidenings) break;
      rule = ConfidenceRule::make(rule->alpha, rule->finest_df, rule->finest_vtpv,
                                  kWideningMargin * seen, finest.observations);
    }
    if (screening.rows.size() > request.keep) screening.rows.resize(request.keep);
    search.ranking = std::move(screening.rows);
    if (!search.ranking.empty()) search.best = 0;
  }
  if (search.best)
    search.indistinguishable =
        indistinguishable_from(&deck, search.ranking[*search.best], search.ranking, alpha);
  search.processor_seconds = cpu_seconds() - start;
  // Re-adjust the best rows rigorously: the finest, the best, then the ranking's order.
  if (request.exact > 0) readjust_rows(deck, search, request.exact);
  if (request.mode == SearchMode::Search && search.best) test_best(deck, search);
  return search;
}

namespace {

void readjust_rows(const Deck& deck, AllocationSearch& search, std::size_t exact) {
  readjust(deck, search.finest);
  std::vector<std::size_t> order;
  if (search.best) order.push_back(*search.best);
  for (std::size_t i = 0; i < search.ranking.size(); ++i)
    if (!search.best || i != *search.best) order.push_back(i);
  std::size_t done = 0;
  for (std::size_t i : order) {
    if (done == exact) break;
    SearchRow& row = search.ranking[i];
    if (row.code == search.finest.code) {  // SEARCH starts its path at the finest
      row.exact_vtpv = search.finest.exact_vtpv;
      row.exact_iterations = search.finest.exact_iterations;
      row.exact_failure = search.finest.exact_failure;
      continue;
    }
    readjust(deck, row);
    ++done;
  }
}

// SEARCH: whether the walk's best is in the confidence set, by the one F-test of its rigorous
// V'PV against the finest's.
void test_best(const Deck& deck, AllocationSearch& search) {
  SearchRow finest = search.finest;
  SearchRow best = search.ranking[*search.best];
  if (best.degrees_of_freedom <= finest.degrees_of_freedom) {
    search.best_in_confidence_set = true;  // the finest scheme itself
    return;
  }
  if (!finest.exact_vtpv && finest.exact_failure.empty()) readjust(deck, finest);
  if (!best.exact_vtpv && best.exact_failure.empty()) readjust(deck, best);
  search.best_test_screened = !finest.exact_vtpv || !best.exact_vtpv;
  search.best_test = search.best_test_screened
                         ? f_test(finest.vtpv, finest.degrees_of_freedom, best.vtpv,
                                  best.degrees_of_freedom, search.alpha)
                         : f_test(*finest.exact_vtpv, finest.degrees_of_freedom, *best.exact_vtpv,
                                  best.degrees_of_freedom, search.alpha);
  search.best_in_confidence_set = !search.best_test->rejected;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Shard tables

namespace {

std::string exact_digits(double value) {
  std::ostringstream out;
  out.precision(17);
  out << value;
  return out.str();
}

void write_row(std::ostringstream& out, const SearchRow& row) {
  out << "#! row " << row.code << ' ' << row.parameters << ' ' << row.observations << '\n';
  out << row.code << ' ' << row.degrees_of_freedom << ' ' << exact_digits(row.vtpv) << ' '
      << exact_digits(row.variance_of_unit_weight) << '\n';
}

std::vector<std::string_view> words_of(std::string_view line) {
  std::vector<std::string_view> words;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
    if (i > start) words.push_back(line.substr(start, i - start));
  }
  return words;
}

int column_of(std::string_view line, std::string_view word) {
  return static_cast<int>(word.data() - line.data()) + 1;
}

// A shard table's numbers are read as strictly as a deck's: digits only for a count (no sign,
// which std::stoull would wrap round), a finite number for a V'PV or a level; the message names
// the line, the column, what was expected and what was found (the caller adds the file).
[[noreturn]] void bad_field(std::string_view line, int line_number, std::string_view word,
                            const std::string& expected) {
  throw PriorResultsError(line_number, column_of(line, word),
                          "expected " + expected + ", found " + quote_input(word));
}

std::uint64_t count_of(std::string_view line, int line_number, std::string_view word,
                       const std::string& what, std::uint64_t min, std::uint64_t max) {
  const std::string expected =
      what + ", a whole number from " + std::to_string(min) + " to " + std::to_string(max);
  if (word.empty() || word.size() > 19 ||
      !std::all_of(word.begin(), word.end(), [](char c) { return c >= '0' && c <= '9'; }))
    bad_field(line, line_number, word, expected);
  const std::uint64_t value = std::stoull(std::string(word));
  if (value < min || value > max) bad_field(line, line_number, word, expected);
  return value;
}

int int_of(std::string_view line, int line_number, std::string_view word, const std::string& what,
           int min) {
  return static_cast<int>(count_of(line, line_number, word, what, static_cast<std::uint64_t>(min),
                                   std::numeric_limits<int>::max()));
}

double real_of(std::string_view line, int line_number, std::string_view word,
               const std::string& expected, double min, double max, bool min_open) {
  const std::string text(word);
  std::size_t used = 0;
  double value = std::numeric_limits<double>::quiet_NaN();
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  // NaN fails every comparison, and so is refused with infinities and overflows.
  const bool inside = min_open ? value > min : value >= min;
  if (used != text.size() || text.empty() || !std::isfinite(value) || !inside || !(value <= max))
    bad_field(line, line_number, word, expected);
  return value;
}

std::string_view value_of(std::string_view line, int line_number, std::string_view word,
                          std::string_view key) {
  if (word.substr(0, key.size()) != key || word.size() <= key.size() || word[key.size()] != '=')
    throw PriorResultsError(line_number, column_of(line, word),
                            "expected " + std::string(key) + "=..., found " + quote_input(word));
  return word.substr(key.size() + 1);
}

struct ShardTable {
  SearchSlice slice;
  std::uint64_t screened = 0, singular = 0;
  double alpha = 0.05;
  std::size_t keep = 20;
  std::vector<ScreenedScheme> rows;  // the finest first
  // The confidence set of the slice ("#! set", "#! in", "#! member" lines), if written.
  std::optional<ConfidenceSet> set;
  std::uint64_t runs = 0, tops = 0;  // as the "#! set" line announces them
  std::uint64_t runs_read = 0;
};

constexpr const char* kSetLineFormat =
    "\"#! set alpha=A finest=V df=D error=E largest=L undecided=U inside=I failed=X members=M "
    "runs=R top=T\"";

void read_set_line(ShardTable& table, std::string_view line, int line_number,
                   const std::vector<std::string_view>& words) {
  if (words.size() != 13)
    throw PriorResultsError(line_number, 1, std::string("expected ") + kSetLineFormat);
  const auto field = [&](std::size_t i, std::string_view key) {
    return value_of(line, line_number, words[i], key);
  };
  const double largest = std::numeric_limits<double>::max();
  const double alpha =
      real_of(line, line_number, field(2, "alpha"), "ALPHA, a number from 1e-09 to 0.5",
              kSignificanceRange.min, kSignificanceRange.max, false);
  const double finest =
      real_of(line, line_number, field(3, "finest"),
              "the finest scheme's V'PV, a finite number > 0", 0.0, largest, true);
  const auto df = static_cast<int>(
      count_of(line, line_number, field(4, "df"), "the finest scheme's DF", 1, 1u << 30));
  const double error =
      real_of(line, line_number, field(5, "error"),
              "the screen's relative error, a number from 0 to 1", 0.0, 1.0, false);
  ConfidenceSet set;
  set.largest_error = real_of(line, line_number, field(6, "largest"),
                              "the largest error seen, a finite number >= 0", 0.0, largest, false);
  const std::uint64_t size = table.slice.last - table.slice.first;
  set.undecided =
      count_of(line, line_number, field(7, "undecided"), "the schemes undecided", 0, size);
  set.undecided_inside = count_of(line, line_number, field(8, "inside"),
                                  "the undecided schemes inside", 0, set.undecided);
  set.failed = count_of(line, line_number, field(9, "failed"), "the failed re-adjustments", 0,
                        set.undecided);
  set.count = count_of(line, line_number, field(10, "members"), "the members", 0, size);
  table.runs = count_of(line, line_number, field(11, "runs"), "the runs of members", 0, set.count);
  table.tops = count_of(line, line_number, field(12, "top"), "the members listed", 0,
                        std::min<std::uint64_t>(set.count, kParsimonious));
  // The rule's bounds are rebuilt from the finest scheme's row, once it is known (merge).
  set.rule.alpha = alpha;
  set.rule.finest_vtpv = finest;
  set.rule.finest_df = df;
  set.rule.screen_error = error;
  table.set = std::move(set);
}

void read_set_entry(ShardTable& table, std::string_view line, int line_number,
                    const std::vector<std::string_view>& words) {
  if (!table.set)
    throw PriorResultsError(line_number, 1,
                            std::string("expected ") + kSetLineFormat + " before \"#! " +
                                std::string(words[1]) + "\" lines");
  ConfidenceSet& set = *table.set;
  const std::uint64_t size = table.slice.last - table.slice.first;
  if (words[1] == "in") {
    if (words.size() != 4)
      throw PriorResultsError(line_number, 1, "expected \"#! in FIRST COUNT\"");
    const std::uint64_t first = count_of(line, line_number, words[2], "a member of the slice",
                                         table.slice.first, table.slice.last - 1);
    const std::uint64_t count =
        count_of(line, line_number, words[3], "a run of members", 1, table.slice.last - first);
    if (!set.members.empty() && first <= set.members.back())
      bad_field(line, line_number, words[2],
                "a member after " + std::to_string(set.members.back()) + " (runs in order)");
    if (set.members.size() + count > set.count)
      bad_field(line, line_number, words[3],
                "at most the " + std::to_string(set.count) + " members of the \"#! set\" line");
    for (std::uint64_t i = 0; i < count; ++i)
      set.members.push_back(static_cast<std::uint32_t>(first + i));
    ++table.runs_read;
    (void)size;
    return;
  }
  // "#! member CODE PARAMETERS OBSERVATIONS DF SCREENED EXACT|-"
  if (words.size() != 8)
    throw PriorResultsError(line_number, 1,
                            "expected \"#! member CODE PARAMETERS OBSERVATIONS DF SCREENED "
                            "EXACT\" (EXACT - when the re-adjustment failed)");
  const auto code = SchemeCode::parse(words[2]);
  if (!code || words[2].size() != 9 || words[2].find('-') != std::string_view::npos)
    bad_field(line, line_number, words[2], "a nine-letter code A-F");
  const std::uint64_t index = search_index(*code);
  if (index < table.slice.first || index >= table.slice.last)
    bad_field(line, line_number, words[2], "a scheme of the slice");
  ScreenedScheme screened;
  screened.scheme = *code;
  screened.parameters = int_of(line, line_number, words[3], "a parameter count", 1);
  screened.observations = int_of(line, line_number, words[4], "an observation count", 1);
  screened.degrees_of_freedom = int_of(line, line_number, words[5], "DF", 1);
  const double largest = std::numeric_limits<double>::max();
  screened.vtpv =
      real_of(line, line_number, words[6], "V'PV, a finite number > 0", 0.0, largest, true);
  SearchRow m = member_of(screened);
  if (words[7] != "-")
    m.exact_vtpv = real_of(line, line_number, words[7], "the exact V'PV or -", 0.0, largest, true);
  else
    m.exact_failure = "the re-adjustment failed (in its shard)";
  set.parsimonious.push_back(std::move(m));
}

constexpr const char* kSearchLineFormat =
    "\"#! search EXHAUSTIVE first=F last=L screened=S singular=Z alpha=A keep=K\"";

void read_search_line(ShardTable& table, std::string_view line, int line_number,
                      const std::vector<std::string_view>& words) {
  if (words.size() != 9 || words[2] != "EXHAUSTIVE")
    throw PriorResultsError(line_number, 1, std::string("expected ") + kSearchLineFormat);
  const auto field = [&](std::size_t i, std::string_view key) {
    return value_of(line, line_number, words[i], key);
  };
  table.slice.first =
      count_of(line, line_number, field(3, "first"), "the first scheme", 0, kSearchSpaceSize - 1);
  table.slice.last = count_of(line, line_number, field(4, "last"), "the end of the slice",
                              table.slice.first + 1, kSearchSpaceSize);
  table.screened = count_of(line, line_number, field(5, "screened"), "the schemes screened", 0,
                            table.slice.last - table.slice.first);
  table.singular =
      count_of(line, line_number, field(6, "singular"), "the singular schemes", 0, table.screened);
  table.alpha = real_of(line, line_number, field(7, "alpha"), "ALPHA, a number from 1e-09 to 0.5",
                        kSignificanceRange.min, kSignificanceRange.max, false);
  table.keep = count_of(line, line_number, field(8, "keep"), "the rows kept", 1, kSearchSpaceSize);
}

ShardTable read_shard_table(std::string_view text) {
  ShardTable table;
  bool header = false;
  std::optional<std::uint64_t> end_rows;  // from "#! end rows=R"
  std::optional<ScreenedScheme> pending;
  int pending_line = 0;
  std::map<std::string, int> seen;  // code -> the line that gave it
  int line_number = 0;
  while (!text.empty()) {
    const std::size_t end = text.find('\n');
    const std::string_view line = text.substr(0, end);
    text = end == std::string_view::npos ? std::string_view{} : text.substr(end + 1);
    ++line_number;
    const std::vector<std::string_view> words = words_of(line);
    if (words.empty()) continue;
    if (end_rows && words[0][0] != '#')
      throw PriorResultsError(
          line_number, column_of(line, words[0]),
          "expected nothing after the \"#! end\" line, found " + quote_input(words[0]));
    if (words[0] == "#!") {
      if (pending)
        throw PriorResultsError(line_number, 1,
                                "expected the row of " + nine_letter_code(pending->scheme) +
                                    " announced on line " + std::to_string(pending_line));
      if (words.size() >= 2 && words[1] == "search") {
        if (header)
          throw PriorResultsError(line_number, 1,
                                  "a second \"#! search\" line: one table per shard (tables "
                                  "joined together?)");
        read_search_line(table, line, line_number, words);
        header = true;
      } else if (words.size() >= 2 && words[1] == "set") {
        if (!header || table.set)
          throw PriorResultsError(line_number, 1,
                                  "a \"#! set\" line out of place: one, after \"#! search\"");
        read_set_line(table, line, line_number, words);
      } else if (words.size() >= 2 && (words[1] == "in" || words[1] == "member")) {
        read_set_entry(table, line, line_number, words);
      } else if (words.size() >= 2 && words[1] == "end") {
        if (words.size() != 3)
          throw PriorResultsError(line_number, 1, "expected \"#! end rows=R\"");
        end_rows = count_of(line, line_number, value_of(line, line_number, words[2], "rows"),
                            "the rows of the table", 1, kSearchSpaceSize);
        if (*end_rows != table.rows.size())
          throw PriorResultsError(line_number, column_of(line, words[2]),
                                  "expected rows=" + std::to_string(table.rows.size()) +
                                      " (the rows above), found " + quote_input(words[2]));
      } else if (words.size() == 5 && words[1] == "row") {
        if (!header)
          throw PriorResultsError(
              line_number, 1,
              std::string("expected ") + kSearchLineFormat + " before the first \"#! row\" line");
        const auto code = SchemeCode::parse(words[2]);
        if (!code || words[2].size() != 9 || words[2].find('-') != std::string_view::npos)
          bad_field(line, line_number, words[2], "a nine-letter code A-F");
        const std::uint64_t index = search_index(*code);
        // The finest scheme heads every table; every other row lies in the table's slice.
        if (table.rows.empty() ? index != 0
                               : index < table.slice.first || index >= table.slice.last)
          bad_field(line, line_number, words[2],
                    table.rows.empty()
                        ? std::string("the finest scheme AAAAAAAAA first")
                        : "a scheme of the slice " + std::to_string(table.slice.first) + " to " +
                              std::to_string(table.slice.last) + " (exclusive)");
        if (const auto [it, fresh] = seen.emplace(std::string(words[2]), line_number); !fresh)
          throw PriorResultsError(line_number, column_of(line, words[2]),
                                  "scheme " + std::string(words[2]) + " already given on line " +
                                      std::to_string(it->second));
        pending = ScreenedScheme{};
        pending->scheme = *code;
        pending->parameters = int_of(line, line_number, words[3], "a parameter count", 1);
        pending->observations = int_of(line, line_number, words[4], "an observation count", 1);
        pending_line = line_number;
      } else {
        throw PriorResultsError(line_number, 1,
                                "expected \"#! search ...\", \"#! row CODE PARAMETERS "
                                "OBSERVATIONS\", \"#! set ...\", \"#! in FIRST COUNT\", "
                                "\"#! member ...\" or \"#! end rows=R\"");
      }
      continue;
    }
    if (words[0][0] == '#') continue;
    if (!pending) throw PriorResultsError(line_number, 1, "a row without its \"#! row\" line");
    if (words.size() != 4 || words[0] != nine_letter_code(pending->scheme))
      throw PriorResultsError(line_number, 1,
                              "expected \"" + nine_letter_code(pending->scheme) +
                                  " DF VTPV VARIANCE\", as the \"#! row\" line before it says");
    pending->degrees_of_freedom =
        int_of(line, line_number, words[1],
               "DF, from 1 to the " + std::to_string(pending->observations) + " observations", 1);
    if (pending->degrees_of_freedom > pending->observations)
      bad_field(line, line_number, words[1],
                "DF, from 1 to the " + std::to_string(pending->observations) + " observations");
    const double largest = std::numeric_limits<double>::max();
    pending->vtpv =
        real_of(line, line_number, words[2], "V'PV, a finite number > 0", 0.0, largest, true);
    (void)real_of(line, line_number, words[3], "the variance of unit weight, a finite number > 0",
                  0.0, largest, true);
    table.rows.push_back(*pending);
    pending.reset();
  }
  if (!header) throw PriorResultsError(1, 1, "not a shard table: no \"#! search\" line");
  if (pending)
    throw PriorResultsError(line_number, 1,
                            "the table is truncated: the row of " +
                                nine_letter_code(pending->scheme) + " announced on line " +
                                std::to_string(pending_line) + " is missing");
  if (table.rows.empty())
    throw PriorResultsError(line_number, 1, "the finest scheme AAAAAAAAA is not the first row");
  if (!end_rows)
    throw PriorResultsError(line_number, 1,
                            "the table is truncated: no \"#! end rows=R\" line after its last "
                            "row (a shard that did not finish, or a copy cut short?)");
  if (table.set && (table.set->members.size() != table.set->count ||
                    table.runs_read != table.runs || table.set->parsimonious.size() != table.tops))
    throw PriorResultsError(
        line_number, 1,
        "the table is truncated: its \"#! set\" line announces " +
            std::to_string(table.set->count) + " members in " + std::to_string(table.runs) +
            " runs and " + std::to_string(table.tops) + " listed, found " +
            std::to_string(table.set->members.size()) + " in " + std::to_string(table.runs_read) +
            " and " + std::to_string(table.set->parsimonious.size()));
  if (table.rows.size() - 1 > table.keep)
    throw PriorResultsError(line_number, 1,
                            "the table ranks " + std::to_string(table.rows.size() - 1) +
                                " schemes, more than its keep=" + std::to_string(table.keep));
  return table;
}

// The shards' confidence sets as one: the members together, the letter counts of them all, the
// most parsimonious of every shard's most parsimonious (each shard lists its kParsimonious best
// by screened V'PV, so the best of the whole are among them), ordered by their exact V'PV.
std::optional<ConfidenceSet> merge_sets(const std::vector<ShardTable>& shards) {
  std::size_t with = 0;
  for (const ShardTable& shard : shards) with += shard.set ? 1 : 0;
  if (with == 0) return std::nullopt;
  if (with != shards.size())
    throw std::invalid_argument(
        "some shard tables have a confidence set (\"#! set\" lines) and some do not: not from "
        "the same version of inertc");
  const ConfidenceRule& first = shards.front().set->rule;
  ConfidenceSet set;
  const ScreenedScheme& finest = shards.front().rows.front();
  set.rule = ConfidenceRule::make(first.alpha, first.finest_df, first.finest_vtpv,
                                  first.screen_error, finest.observations);
  for (const ShardTable& shard : shards) {
    const ConfidenceSet& s = *shard.set;
    // The screen's allowance may differ: each shard widens it by the errors it measured.
    if (s.rule.alpha != first.alpha || s.rule.finest_vtpv != first.finest_vtpv ||
        s.rule.finest_df != first.finest_df)
      throw std::invalid_argument(
          "the shard tables disagree on the confidence set's rule (ALPHA or the finest scheme's "
          "exact V'PV): not from the same deck");
    set.rule.screen_error = std::max(set.rule.screen_error, s.rule.screen_error);
    set.count += s.count;
    set.undecided += s.undecided;
    set.undecided_inside += s.undecided_inside;
    set.failed += s.failed;
    set.largest_error = std::max(set.largest_error, s.largest_error);
    set.members.insert(set.members.end(), s.members.begin(), s.members.end());
    set.parsimonious.insert(set.parsimonious.end(), s.parsimonious.begin(), s.parsimonious.end());
  }
  set.letters = letter_counts(set.members);
  std::sort(set.parsimonious.begin(), set.parsimonious.end(), parsimony_before);
  if (set.parsimonious.size() > kParsimonious) set.parsimonious.resize(kParsimonious);
  for (SearchRow& m : set.parsimonious) member_test(m, set.rule);
  std::sort(set.parsimonious.begin(), set.parsimonious.end(),
            [](const SearchRow& a, const SearchRow& b) { return more_parsimonious(a, b, true); });
  return set;
}

}  // namespace

std::string shard_table(const AllocationSearch& search) {
  std::ostringstream out;
  out << "# inertc allocation search: schemes " << search.slice.first << " to " << search.slice.last
      << " (exclusive) of the 6^9, ranked by BIC; merge with inertc --compare\n";
  out << "#! search " << to_string(search.mode) << " first=" << search.slice.first
      << " last=" << search.slice.last << " screened=" << search.schemes_screened
      << " singular=" << search.singular << " alpha=" << exact_digits(search.alpha)
      << " keep=" << search.keep << '\n';
  write_row(out, search.finest);
  for (const SearchRow& row : search.ranking) write_row(out, row);
  if (search.confidence_set) {
    // The slice's confidence set: its members as runs of consecutive indices, then its most
    // parsimonious members with their exact V'PV (the merge keeps the best of all shards').
    const ConfidenceSet& set = *search.confidence_set;
    const auto runs = index_runs(set.members);
    out << "#! set alpha=" << exact_digits(set.rule.alpha)
        << " finest=" << exact_digits(set.rule.finest_vtpv) << " df=" << set.rule.finest_df
        << " error=" << exact_digits(set.rule.screen_error)
        << " largest=" << exact_digits(set.largest_error) << " undecided=" << set.undecided
        << " inside=" << set.undecided_inside << " failed=" << set.failed
        << " members=" << set.count << " runs=" << runs.size() << " top=" << set.parsimonious.size()
        << '\n';
    for (const auto& [first, count] : runs) out << "#! in " << first << ' ' << count << '\n';
    for (const SearchRow& m : set.parsimonious)
      out << "#! member " << m.code << ' ' << m.parameters << ' ' << m.observations << ' '
          << m.degrees_of_freedom << ' ' << exact_digits(m.vtpv) << ' '
          << (m.exact_vtpv ? exact_digits(*m.exact_vtpv) : std::string("-")) << '\n';
  }
  // The last line: a table cut short (a shard killed, a copy interrupted) lacks it.
  out << "#! end rows=" << search.ranking.size() + 1 << '\n';
  return out.str();
}

bool is_shard_table(std::string_view text) {
  for (std::size_t start = 0; start < text.size();) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    const std::vector<std::string_view> words = words_of(text.substr(start, end - start));
    if (words.size() >= 2 && words[0] == "#!" && words[1] == "search") return true;
    start = end + 1;
  }
  return false;
}

std::string shard_coverage_problem(const std::vector<SearchSlice>& slices,
                                   const std::vector<std::string>& names, bool whole_space) {
  const auto name = [&](std::size_t i) {
    return i < names.size() ? names[i] : "table " + std::to_string(i + 1);
  };
  const auto range = [](std::uint64_t first, std::uint64_t last) {
    return "schemes " + std::to_string(first) + " to " + std::to_string(last) + " (exclusive)";
  };
  std::vector<std::size_t> order(slices.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return slices[a].first < slices[b].first; });
  std::vector<std::string> problems;
  std::uint64_t covered = whole_space ? 0 : (order.empty() ? 0 : slices[order.front()].first);
  std::size_t previous = order.size();  // the table that ends the coverage so far
  for (const std::size_t i : order) {
    const SearchSlice& s = slices[i];
    if (s.first > covered)
      problems.push_back(range(covered, s.first) + " are in no table (a shard missing?)");
    else if (previous < order.size() && s.first < covered) {
      const SearchSlice& p = slices[previous];
      problems.push_back(s.first == p.first && s.last == p.last
                             ? name(i) + " and " + name(previous) + " are the same shard (" +
                                   range(s.first, s.last) + "): a table given twice?"
                             : name(i) + " and " + name(previous) + " overlap: " +
                                   range(s.first, std::min(covered, s.last)) + " are in both");
    }
    if (s.last > covered || previous == order.size()) {
      covered = std::max(covered, s.last);
      previous = i;
    }
  }
  if (whole_space && covered < kSearchSpaceSize)
    problems.push_back(range(covered, kSearchSpaceSize) + " are in no table (a shard missing?)");
  std::string text;
  for (const std::string& p : problems) text += (text.empty() ? "" : "; ") + p;
  return text;
}

AllocationSearch merge_shard_tables(const std::vector<std::string>& tables, std::size_t keep,
                                    const std::vector<std::string>& names, bool whole_space) {
  AllocationSearch search;
  search.mode = SearchMode::Exhaustive;
  search.keep = keep;
  std::vector<ShardTable> shards;
  for (const std::string& text : tables) shards.push_back(read_shard_table(text));
  if (shards.empty()) throw std::invalid_argument("no shard table to merge");
  std::vector<SearchSlice> slices;
  for (const ShardTable& shard : shards) slices.push_back(shard.slice);
  if (const std::string problem = shard_coverage_problem(slices, names, whole_space);
      !problem.empty())
    throw std::invalid_argument("the shard tables do not cover the " +
                                std::string(whole_space ? "6^9 schemes" : "slice") +
                                " once: " + problem);
  std::sort(shards.begin(), shards.end(),
            [](const ShardTable& a, const ShardTable& b) { return a.slice.first < b.slice.first; });
  const ScreenedScheme finest = shards.front().rows.front();
  search.alpha = shards.front().alpha;
  search.finest = make_row(finest, std::nullopt, search.alpha);
  search.slice = {shards.front().slice.first, shards.back().slice.last};
  std::vector<SearchRow> rows;
  for (std::size_t i = 0; i < shards.size(); ++i) {
    const ShardTable& shard = shards[i];
    const ScreenedScheme& f = shard.rows.front();
    if (f.degrees_of_freedom != finest.degrees_of_freedom || f.vtpv != finest.vtpv ||
        shard.alpha != search.alpha)
      throw std::invalid_argument(
          "the shard tables disagree on the finest scheme or ALPHA: not from the same deck");
    if (shard.keep < keep)
      throw std::invalid_argument("a shard kept " + std::to_string(shard.keep) +
                                  " rows, fewer than the " + std::to_string(keep) +
                                  " of the merged ranking");
    search.schemes_screened += shard.screened;
    search.singular += shard.singular;
    for (std::size_t r = 1; r < shard.rows.size(); ++r)
      rows.push_back(make_row(shard.rows[r], search.finest, search.alpha));
  }
  std::sort(rows.begin(), rows.end(), ranks_before);
  if (rows.size() > keep) rows.resize(keep);
  search.ranking = std::move(rows);
  search.confidence_set = merge_sets(shards);
  if (!search.ranking.empty()) {
    search.best = 0;
    search.indistinguishable =
        indistinguishable_from(nullptr, search.ranking.front(), search.ranking, search.alpha);
  }
  return search;
}

}  // namespace inertc
