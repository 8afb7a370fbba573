#include "inertc/solve/covariance_factor.hpp"

#include <chrono>
#include <limits>
#include <utility>

#include "inertc/solve/solver.hpp"
#include "selected_inverse.hpp"

namespace inertc {

namespace {

// From this order of N up the pairs would be taken by the recurrence (PairMethod::Automatic):
// never, as measured. bench_blocks (OMP_NUM_THREADS=1, grid course, scheme AAA, the cliques of
// listing_cliques(true); a machine at load 9-11 on 2 cores, so the seconds are inflated alike):
//   24 x 24 ( 2,592 unknowns): cliques 1.24 s, 56 MiB;  recurrence 4.87 s (4.07 of them the
//                               4,377 pairs off the pattern, 52,548 row segments), 48 MiB
//   40 x 40 ( 6,240 unknowns): cliques 3.61 s, 140 MiB; recurrence 18.93 s (16.06; 12,045 pairs,
//                               189,972 segments), 129 MiB
// The recurrence saves a third of the factor's non-zeros and flops, but its segments grow as the
// pairs times the depth of the tree, each gathered over its supernode's rows.
constexpr long kRecurrenceFromUnknowns = std::numeric_limits<long>::max();

}  // namespace

CovarianceFactor covariance_factor(const NormalEquations& normal,
                                   std::vector<std::vector<int>> cliques,
                                   CofactorCounters* counters, PairMethod method) {
  CovarianceFactor out;
  CholeskySolver solver;
  if (method == PairMethod::Automatic)
    method =
        normal.size() >= kRecurrenceFromUnknowns ? PairMethod::Recurrence : PairMethod::OnPattern;
  out.method = method;
  const auto start = std::chrono::steady_clock::now();
  if (method == PairMethod::OnPattern) {
    solver.analyse(with_cliques(normal.scaled_matrix(), cliques), std::nullopt,
                   CholmodOrdering::Amd);
    std::vector<std::vector<int>>().swap(cliques);
  } else {
    solver.analyse(normal.scaled_matrix(), std::nullopt, CholmodOrdering::Amd);
  }
  out.factor_nonzeros = solver.factor_nonzeros();
  const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
  out.analysis_seconds = elapsed.count();
  if (counters) ++counters->factorisations;
  // The pattern holds the pairs as explicit zeros: the matrix factored is N itself.
  if (!solver.factorise(normal.scaled_matrix())) {
    out.failed_unknown = solver.failed_unknown();
    return out;
  }
  out.pivot_ratios = solver.pivot_ratios();
  SelectedInverse scaled = solver.selected_inverse();
  out.scaled_diagonal = scaled.diagonal();
  out.cofactors = Cofactors(std::move(scaled), normal.scale(), counters);
  if (method == PairMethod::Recurrence && !cliques.empty())
    out.cofactors = out.cofactors.with_pairs(cliques, &out.recurrence_segments);
  return out;
}

}  // namespace inertc
