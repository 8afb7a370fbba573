// covariance_factor() against a second method: Q = (A'PA)^-1 of a small network inverted densely
// here, from the rows of the normal system at the solution; and the cofactor counters, the
// observer the caller passes.

#include <Eigen/Dense>
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <utility>
#include <vector>

#include "inertc/adjustment/adjustment.hpp"
#include "inertc/adjustment/covariance_cliques.hpp"
#include "inertc/simulator/simulator.hpp"
#include "inertc/solve/covariance_factor.hpp"
#include "inertc/solve/observation_equations.hpp"
#include "inertc/solve/solver.hpp"
#include "support/dense_cofactors.hpp"

using namespace inertc;

namespace {

struct FactorCase {
  AdjustmentResult result;
  NormalEquations normal;
  Eigen::MatrixXd q;  // dense
};

FactorCase factor_case() {
  SimulationOptions options;
  options.seed = 23;
  options.deck_scheme = "DCA";
  AdjustmentResult result = adjust(simulate(options).deck);
  test::DenseCofactors dense = test::dense_cofactors(result);
  return {std::move(result), std::move(dense.normal), std::move(dense.q)};
}

double pair_tolerance(const Eigen::MatrixXd& q, int i, int j) {
  return 1e-8 * std::sqrt(q(i, i) * q(j, j));
}

}  // namespace

TEST_CASE("covariance_factor gives a dense inverse's Q, its cliques' pairs on the pattern",
          "[cofactors]") {
  const FactorCase c = factor_case();
  const int n = c.result.unknown_count();
  const int last = c.result.unknowns.station_unknowns() - 3;
  // Pairs N does not couple: the first station with the last, and all parameters together.
  std::vector<std::vector<int>> cliques = {{0, 1, last, last + 1}};
  std::vector<int> parameters;
  for (int k = c.result.unknowns.station_unknowns(); k < n; ++k) parameters.push_back(k);
  cliques.push_back(parameters);
  CofactorCounters counted;
  const CovarianceFactor factor = covariance_factor(c.normal, cliques, &counted);
  REQUIRE_FALSE(factor.failed_unknown);
  CHECK(counted.factorisations == 1);
  const Cofactors& q = factor.cofactors;
  REQUIRE(q.size() == n);
  for (const std::vector<int>& clique : cliques) {
    CHECK(q.holds(clique));
    for (int i : clique)
      for (int j : clique) CHECK(std::abs(q.at(i, j) - c.q(i, j)) < pair_tolerance(c.q, i, j));
  }
  long on_pattern = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      if (const auto e = q.entry(i, j)) {
        CHECK(std::abs(*e - c.q(i, j)) < pair_tolerance(c.q, i, j));
        ++on_pattern;
      } else {
        CHECK_THROWS_AS(q.at(i, j), std::out_of_range);
      }
    }
  CHECK(on_pattern < static_cast<long>(n) * n);  // a sparse factor: some entries need solves
  for (int k = 0; k < n; ++k) {
    CHECK(q.diagonal()[k] == Approx(c.q(k, k)).epsilon(1e-8));
    CHECK(factor.scaled_diagonal[k] * c.normal.scale()[k] * c.normal.scale()[k] ==
          Approx(c.q(k, k)).epsilon(1e-8));
  }
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, -1.0, 2.0);
  CHECK((q.solve(b) - c.q * b).norm() < 1e-8 * (c.q * b).norm());
  const int j = n / 2;
  CHECK((q.column(j) - c.q.col(j)).norm() < 1e-8 * c.q.col(j).norm());
  CHECK(counted.columns_solved == 1);
  // A block with entries off the pattern solves for the columns it lacks, and counts them.
  const std::vector<int> unknowns = {0, last + 2, j, n - 1};
  int solved = 0;
  const Eigen::MatrixXd block = q.block(unknowns, &solved);
  for (std::size_t a = 0; a < unknowns.size(); ++a)
    for (std::size_t e = 0; e < unknowns.size(); ++e)
      CHECK(std::abs(block(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(e)) -
                     c.q(unknowns[a], unknowns[e])) <
            pair_tolerance(c.q, unknowns[a], unknowns[e]));
  CHECK(counted.blocks == 1);
  CHECK(counted.columns_solved == 1 + solved);
  CHECK(counted.factorisations == 1);  // asking made no factor
}

TEST_CASE("The cofactor counters are the caller's: copies count into them, or elsewhere",
          "[cofactors]") {
  const FactorCase c = factor_case();
  const CovarianceFactor uncounted = covariance_factor(c.normal, {});
  const std::vector<int> station = {0, 1, 2};
  (void)uncounted.cofactors.block(station);  // counted nowhere, and no failure
  CofactorCounters mine;
  const Cofactors copy = uncounted.cofactors.counted_by(&mine);
  (void)copy.block(station);
  (void)copy.column(0);
  const Cofactors copy_of_copy = copy;
  (void)copy_of_copy.block(station);
  CHECK(mine.blocks == 2);
  CHECK(mine.columns_solved == 1);
  CHECK(mine.factorisations == 0);  // the factor was made before they were given
  // The same factor: the copies agree with the original entry for entry.
  CHECK(*copy.entry(0, 1) == *uncounted.cofactors.entry(0, 1));
  // An adjustment given counters counts its one factor at the solution, and its cofactors
  // what the sections ask.
  CofactorCounters adjusted;
  SimulationOptions options;
  options.seed = 23;
  options.deck_scheme = "DCA";
  const AdjustmentResult result = adjust(simulate(options).deck, {.cofactor_counters = &adjusted});
  CHECK(adjusted.factorisations == 1);
  (void)result.cofactors.block(station);
  CHECK(adjusted.blocks == 1);
  CofactorCounters none;
  (void)adjust(simulate(options).deck, {.covariances = false, .cofactor_counters = &none});
  CHECK(none.factorisations == 0);
}

TEST_CASE("The factor at the solution takes the cheaper of AMD and METIS", "[cofactors]") {
  // Each ordering analysed alone, by the solver, on the pattern with the same cliques: the
  // factor covariance_factor() makes is the one of fewer operations, AMD on a tie.
  const FactorCase c = factor_case();
  const int last = c.result.unknowns.station_unknowns() - 3;
  const std::vector<std::vector<int>> cliques = {{0, 1, 2, last, last + 1, last + 2}};
  const Eigen::SparseMatrix<double> pattern = with_cliques(c.normal.scaled_matrix(), cliques);
  double flops[2] = {0.0, 0.0};
  long nonzeros[2] = {0, 0};
  for (const CholmodOrdering ordering : {CholmodOrdering::Amd, CholmodOrdering::Metis}) {
    CholeskySolver alone;
    alone.analyse(pattern, std::nullopt, ordering);
    const int k = ordering == CholmodOrdering::Metis ? 1 : 0;
    flops[k] = alone.costs().front().flops;
    nonzeros[k] = alone.factor_nonzeros();
  }
  const CovarianceFactor factor = covariance_factor(c.normal, cliques);
  const int cheaper = flops[1] < flops[0] ? 1 : 0;
  CHECK(factor.ordering == (cheaper == 1 ? CholmodOrdering::Metis : CholmodOrdering::Amd));
  CHECK(factor.factor_nonzeros == nonzeros[cheaper]);
}

TEST_CASE("A block of entries is entry() pair by pair, in any order, and none off the pattern",
          "[cofactors]") {
  const FactorCase c = factor_case();
  const int n = c.result.unknown_count();
  const CovarianceFactor factor = covariance_factor(c.normal, {});
  REQUIRE_FALSE(factor.failed_unknown);
  const Cofactors& q = factor.cofactors;
  // The unknowns of each observation row, unsorted as the model lists them, with the first
  // repeated at the end: all coupled in N, so on the pattern.
  long blocks = 0;
  for (const Observation& o : c.result.observations) {
    std::vector<int> unknowns = row_pattern(o);
    std::reverse(unknowns.begin(), unknowns.end());
    unknowns.push_back(unknowns.front());
    const std::optional<Eigen::MatrixXd> block = q.entries(unknowns);
    REQUIRE(block);
    CHECK(q.holds(unknowns));
    for (std::size_t a = 0; a < unknowns.size(); ++a)
      for (std::size_t b = a; b < unknowns.size(); ++b) {
        const double expected = *q.entry(unknowns[a], unknowns[b]);  // the same product
        CHECK((*block)(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(b)) == expected);
        CHECK((*block)(static_cast<Eigen::Index>(b), static_cast<Eigen::Index>(a)) == expected);
      }
    ++blocks;
  }
  CHECK(blocks > 100);
  // A pair off the pattern, among unknowns on it: no block, and holds() says so.
  std::optional<std::pair<int, int>> off;
  for (int i = 0; i < n && !off; ++i)
    for (int j = i + 1; j < n && !off; ++j)
      if (!q.entry(i, j)) off = std::pair{i, j};
  REQUIRE(off);
  const std::vector<int> with_off = {off->second, off->second - 1, off->first};
  CHECK_FALSE(q.entries(with_off));
  CHECK_FALSE(q.holds(with_off));
  // block() takes the missing columns by solves and so still matches the dense inverse.
  const Eigen::MatrixXd solved = q.block(with_off);
  for (std::size_t a = 0; a < with_off.size(); ++a)
    for (std::size_t b = 0; b < with_off.size(); ++b)
      CHECK(std::abs(solved(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(b)) -
                     c.q(with_off[a], with_off[b])) <
            pair_tolerance(c.q, with_off[a], with_off[b]));
}

TEST_CASE("The factor at the solution takes the iterations' analysis when the pairs add nothing",
          "[cofactors]") {
  const FactorCase c = factor_case();
  const int n = c.result.unknown_count();
  // The iterations' analysis as ORDER=AUTO makes it (AMD and METIS compared), and a factor in it.
  const auto iterations_solver = [&](CholmodOrdering& taken) {
    CholeskySolver solver;
    const std::size_t k = solver.analyse_cheapest(
        c.normal.scaled_matrix(),
        {{std::nullopt, CholmodOrdering::Amd}, {std::nullopt, CholmodOrdering::Metis}});
    REQUIRE(k < 2);
    taken = k == 0 ? CholmodOrdering::Amd : CholmodOrdering::Metis;
    REQUIRE(solver.factorise(c.normal.scaled_matrix()));
    return solver;
  };
  // Every pair of an observation row is coupled in N: these cliques add nothing to its pattern.
  std::vector<std::vector<int>> on_n;
  for (std::size_t i = 0; i < c.result.observations.size(); i += 7)
    on_n.push_back(row_pattern(c.result.observations[i]));
  CholmodOrdering taken = CholmodOrdering::Amd;
  CholeskySolver solver = iterations_solver(taken);
  CofactorCounters fresh_counted, reused_counted;
  const CovarianceFactor fresh = covariance_factor(c.normal, on_n, &fresh_counted);
  const CovarianceFactor reused =
      covariance_factor(c.normal, on_n, &reused_counted, PairMethod::OnPattern, {{&solver, taken}});
  CHECK_FALSE(fresh.iterations_analysis);
  CHECK(reused.iterations_analysis);
  CHECK(fresh_counted.analyses == 1);
  CHECK(reused_counted.analyses == 0);
  CHECK(reused_counted.factorisations == 1);
  CHECK(solver.analyses() == 0);  // taken: what is left is empty
  // The same analysis, so the same factor and inverse: equal, not merely close.
  CHECK(reused.ordering == fresh.ordering);
  CHECK(reused.factor_nonzeros == fresh.factor_nonzeros);
  CHECK(reused.pivot_ratios == fresh.pivot_ratios);
  CHECK(reused.scaled_diagonal == fresh.scaled_diagonal);
  long compared = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j <= i; ++j) {
      const auto a = fresh.cofactors.entry(i, j), b = reused.cofactors.entry(i, j);
      REQUIRE(a.has_value() == b.has_value());
      if (!a) continue;
      CHECK(*a == *b);
      CHECK(std::abs(*b - c.q(i, j)) < pair_tolerance(c.q, i, j));  // and the dense inverse's
      ++compared;
    }
  CHECK(compared > n);
  // A pair off N's pattern (the first station with the last): analysed afresh, the iterations'
  // factor freed first, and its pair on the new pattern.
  const int last = c.result.unknowns.station_unknowns() - 3;
  CholeskySolver other = iterations_solver(taken);
  CofactorCounters counted;
  const CovarianceFactor own =
      covariance_factor(c.normal, {{0, last}}, &counted, PairMethod::OnPattern, {{&other, taken}});
  CHECK_FALSE(own.iterations_analysis);
  CHECK(counted.analyses == 1);
  CHECK(other.analyses() == 0);
  REQUIRE(own.cofactors.entry(0, last).has_value());
  CHECK(std::abs(*own.cofactors.entry(0, last) - c.q(0, last)) < pair_tolerance(c.q, 0, last));
}

TEST_CASE("An adjustment without the reading tests' pairs factors at the solution unanalysed",
          "[cofactors]") {
  // ORDER=AUTO's analysis is taken for the factor at the solution: the same numbers as the
  // ordering it took asked for by name, whose factor at the solution is analysed afresh.
  SimulationOptions options;
  options.seed = 23;
  options.deck_scheme = "DCA";
  const Deck deck = simulate(options).deck;
  CofactorCounters automatic, named;
  const AdjustmentResult a =
      adjust(deck, {.covariance_cliques = listing_cliques(false), .cofactor_counters = &automatic});
  const Ordering taken =
      a.ordering_report.method == "METIS" ? cholmod_metis_ordering() : cholmod_amd_ordering();
  REQUIRE((a.ordering_report.method == "AMD" || a.ordering_report.method == "METIS"));
  const AdjustmentResult b = adjust(deck, {.ordering = taken,
                                           .covariance_cliques = listing_cliques(false),
                                           .cofactor_counters = &named});
  CHECK(automatic.analyses == 0);
  CHECK(named.analyses == 1);
  CHECK(automatic.factorisations == 1);
  REQUIRE(a.standard_deviations.size() == b.standard_deviations.size());
  CHECK(a.standard_deviations == b.standard_deviations);
  CHECK(a.values == b.values);
  CHECK(a.vtpv == b.vtpv);
  REQUIRE(a.residuals.size() == b.residuals.size());
  for (std::size_t i = 0; i < a.residuals.size(); ++i) {
    CHECK(a.residuals[i].residual_sd == b.residuals[i].residual_sd);
    CHECK(a.residuals[i].redundancy == b.residuals[i].redundancy);
  }
}
