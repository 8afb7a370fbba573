#include "inertc/solve/covariance_factor.hpp"

#include <chrono>
#include <utility>

#include "inertc/solve/solver.hpp"
#include "selected_inverse.hpp"

namespace inertc {

CovarianceFactor covariance_factor(const NormalEquations& normal,
                                   std::vector<std::vector<int>> cliques,
                                   CofactorCounters* counters) {
  CovarianceFactor out;
  CholeskySolver solver;
  const auto start = std::chrono::steady_clock::now();
  solver.analyse(with_cliques(normal.scaled_matrix(), cliques), std::nullopt, CholmodOrdering::Amd);
  std::vector<std::vector<int>>().swap(cliques);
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
  return out;
}

}  // namespace inertc
