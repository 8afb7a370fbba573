#pragma once
/// \file solver.hpp
/// A CHOLMOD supernodal Cholesky solver for the (scaled) normal equations: the symbolic
/// analysis (ordering, elimination tree, supernodes) is done once for the fixed pattern and
/// kept across the Gauss-Newton iterations; each iteration factors numerically and solves.
/// It also gives the pivot ratios ("Googe numbers") and the selected inverse.

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <cstddef>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "inertc/solve/ordering.hpp"

namespace inertc {

class SelectedInverse;  // the solve stage's own (src/solve/selected_inverse.hpp)

/// Makes CHOLMOD and the BLAS run on the calling thread alone, in it and in the OpenMP
/// regions it opens: an OpenMP thread count of 1 and no active parallel levels. The count
/// alone is not enough, because CHOLMOD 3.0's supernodal loops ask for teams of
/// CHOLMOD_OMP_NUM_THREADS (4) by name; on a one-thread run those idle threads cost 13 % of the
/// Arizona deck's adjustment. Both settings belong to the calling thread (threads it starts
/// later begin with OpenMP's defaults), so each worker thread calls it for itself.
void use_one_solver_thread();

/// use_one_solver_thread() for as long as it lives, then the calling thread's settings as they
/// were: for a run whose results must not depend on its caller's OpenMP settings (run_deck),
/// which leaves the caller's thread as it found it.
class OneSolverThread {
 public:
  OneSolverThread();
  ~OneSolverThread();
  OneSolverThread(const OneSolverThread&) = delete;
  OneSolverThread& operator=(const OneSolverThread&) = delete;

 private:
  int threads_ = 1;        // omp_get_max_threads() before
  int active_levels_ = 0;  // omp_get_max_active_levels() before
};

/// Asks the kernel for transparent huge pages (2 MiB) for every block of 4 MiB or more that
/// CHOLMOD allocates (its factor, its solves' results): they are touched page by page in
/// dense BLAS kernels, and with 4 KiB pages the TLB misses and page faults took a fifth of a
/// 70 x 70 grid's run. Advice only (madvise): no value changes, and nothing happens where the
/// system's transparent huge pages are off. Process-wide (CHOLMOD's allocator is a global of
/// SuiteSparse); repeating it changes nothing.
void use_huge_pages();

/// The same advice for one block of `bytes` at `p`, not yet touched, that the caller allocated.
void advise_huge_pages(void* p, std::size_t bytes);

/// What CHOLMOD's symbolic analysis of one ordering predicts for the factor.
struct FactorCost {
  double nonzeros = 0.0;  ///< non-zeros of L (without the explicit zeros of supernodes)
  double flops = 0.0;     ///< floating-point operations of the numeric factorisation
};

class CholeskySolver {
 public:
  CholeskySolver();
  ~CholeskySolver();
  CholeskySolver(const CholeskySolver&) = delete;
  CholeskySolver& operator=(const CholeskySolver&) = delete;
  CholeskySolver(CholeskySolver&&) noexcept;
  CholeskySolver& operator=(CholeskySolver&&) noexcept;

  /// Symbolic analysis of a symmetric matrix given by its upper triangle (compressed). With a
  /// permutation it is used as given (no postordering); without, CHOLMOD orders by
  /// `fallback` (AMD or METIS, postordered).
  void analyse(const Eigen::SparseMatrix<double>& upper,
               const std::optional<Permutation>& permutation,
               CholmodOrdering fallback = CholmodOrdering::Amd);
  /// One ordering to analyse: a permutation, or CHOLMOD's own by `fallback`.
  struct Candidate {
    std::optional<Permutation> permutation;
    CholmodOrdering fallback = CholmodOrdering::Amd;
  };
  /// Analyses every candidate and keeps the one whose factor takes the fewest operations (the
  /// first of equals); returns its index. costs() then gives every candidate's figures. Counts
  /// as one analysis.
  std::size_t analyse_cheapest(const Eigen::SparseMatrix<double>& upper,
                               const std::vector<Candidate>& candidates);
  /// The predicted cost of the factor of each ordering of the last analysis.
  [[nodiscard]] const std::vector<FactorCost>& costs() const;
  /// Numeric factorisation of a matrix with the analysed pattern. Returns false when the
  /// matrix is not positive definite; failed_unknown() then names the column.
  bool factorise(const Eigen::SparseMatrix<double>& upper);
  /// The original unknown at which the last factorisation found a non-positive pivot.
  [[nodiscard]] std::optional<int> failed_unknown() const;
  /// Solves N x = b with the last successful factorisation.
  [[nodiscard]] Eigen::VectorXd solve(const Eigen::VectorXd& b) const;
  /// N^-1 B for a block of right-hand sides in one supernodal solve (BLAS-3 over the block:
  /// several times faster per column than one solve per column).
  [[nodiscard]] Eigen::MatrixXd solve_columns(const Eigen::MatrixXd& b) const;
  /// For every original unknown k: its reduced pivot L_kk^2 over its original diagonal N_kk,
  /// 1 minus the squared multiple correlation with the unknowns eliminated before it.
  [[nodiscard]] Eigen::VectorXd pivot_ratios() const;
  /// Entries of N^-1 on the pattern of the factor (supernodal Takahashi, the solve stage's own
  /// src/solve/selected_inverse.hpp: the other stages read them as Cofactors, covariance_factor()),
  /// which keeps the factor for its column solves: the next factorise() then works on a copy.
  [[nodiscard]] SelectedInverse selected_inverse() const;
  /// The same entries made in the factor's own storage (SelectedInverse::in_place()), so that a
  /// run holds one array of the factor's size, not two: the solver solves nothing more until it
  /// factorises again (on a copy, as after selected_inverse()). The inverse's solves (its column(),
  /// columns(), solve()) factor `upper`, the matrix factorised last, again into a copy of the
  /// pattern, once, when the first is asked for: the solves most runs make are none, and those that
  /// make some pay one factorisation more. The factor made again is the first's, value for value
  /// (the same pattern, matrix and CHOLMOD).
  [[nodiscard]] SelectedInverse take_selected_inverse(const Eigen::SparseMatrix<double>& upper);
  /// The permutation used: row k of P N P' is row perm[k] of N.
  [[nodiscard]] Permutation permutation() const;
  /// Non-zeros of the factor L (supernodal storage, explicit zeros included).
  [[nodiscard]] long factor_nonzeros() const;
  /// How many symbolic analyses and numeric factorisations were made.
  [[nodiscard]] int analyses() const;
  [[nodiscard]] int factorisations() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The upper triangle `upper` with every pair of unknowns within each clique given added to its
/// pattern as an explicit zero, where the two are connected in the graph of `upper` (between
/// components N^-1 is exactly zero and needs no entry; a pair there would join them). Analysed
/// in place of N (CholeskySolver::analyse_cheapest), it makes the ordering see the pairs, so
/// that the factor's pattern holds them at the least fill the ordering finds, and factorise()
/// then takes N itself.
[[nodiscard]] Eigen::SparseMatrix<double> with_cliques(
    const Eigen::SparseMatrix<double>& upper, const std::vector<std::vector<int>>& cliques);

}  // namespace inertc
