#pragma once
/// \file cofactors.hpp
/// The cofactor matrix Q = (A'PA)^-1 of an adjustment (thesis §3.2, eq. 3.10: covariance
/// sigma0^2 Q) as a value of its own, without a dense inverse: the one interface every section
/// reads Q through, as every solver of GNU Gama answers q_xx(i, j). The adjustment factors the
/// scaled normal matrix D N D (D = diag(N)^-1/2, normal_equations.hpp), so Q = D (D N D)^-1 D:
/// an entry on the pattern of the Cholesky factor comes from the selected inverse of D N D (the
/// solve stage's, not seen outside it); a block with entries off the pattern takes the columns
/// it lacks from forward and back substitutions with the factor, one per column, so that the
/// cost stays proportional to the factor's non-zeros times the columns needed. covariance_factor()
/// makes them with the pairs the sections will ask for held: on the pattern, or computed off it
/// once, all together, and kept beside it (with_pairs()).
///
/// A copy shares the factor and the selected inverse. Cofactors are read by one thread at a
/// time (a study's schemes each have their own).
///
/// Units: those of the unknowns (radians, metres, parameter units of eq. 3.2), squared or mixed.

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <span>
#include <unordered_map>
#include <vector>

namespace inertc {

class SelectedInverse;  // the solve stage's (src/solve/selected_inverse.hpp)

/// What is asked of cofactors and what making them cost, for whoever wants to know (the tests
/// show with them that a run computes each analysis once, and that the reading tests factor
/// nothing when the adjustment's pattern holds their pairs). An optional observer: given to
/// covariance_factor(), it is kept by the cofactors made and by every copy of them, and must
/// outlive them. Not synchronised.
struct CofactorCounters {
  long factorisations = 0;  ///< factors made for cofactors (covariance_factor())
  long analyses = 0;  ///< their symbolic analyses (none on the iterations', IterationsAnalysis)
  long blocks = 0;    ///< calls of Cofactors::block()
  long columns_solved = 0;  ///< columns solved by substitution (column(), block())
};

/// How covariance_factor() holds the cliques' pairs.
enum class PairMethod {
  Automatic,   ///< by the order of N: kRecurrenceFromUnknowns (covariance_factor.cpp)
  OnPattern,   ///< added to the factor's pattern as explicit zeros
  Recurrence,  ///< N's own pattern, the pairs off it by Cofactors::with_pairs()
};

class Cofactors {
 public:
  Cofactors() = default;
  /// \param scaled the selected inverse of D N D, \param scale the diagonal of D,
  /// \param counters where what is asked is counted (none: nowhere).
  Cofactors(SelectedInverse scaled, Eigen::VectorXd scale, CofactorCounters* counters = nullptr);

  /// The order of Q (0 for cofactors made of nothing).
  [[nodiscard]] int size() const;
  /// Q_ij if it lies on the pattern of the factor (every pair of unknowns that share an
  /// observation, and every pair that N does not connect, exactly 0) or is held beside it
  /// (every pair of a clique given to covariance_factor() or to with_pairs()); none otherwise.
  [[nodiscard]] std::optional<double> entry(int i, int j) const;
  /// Q_ij on the pattern; throws std::out_of_range off it.
  [[nodiscard]] double at(int i, int j) const;
  /// Q_ab of the unknowns listed (a, b index `unknowns`), each as entry(unknowns[a],
  /// unknowns[b]) gives it for a <= b and mirrored; none when a pair has no entry(). Each
  /// column's pattern is walked once for the whole block, not searched once per pair.
  [[nodiscard]] std::optional<Eigen::MatrixXd> entries(std::span<const int> unknowns) const;
  /// Whether every pair of `unknowns` has its entry().
  [[nodiscard]] bool holds(std::span<const int> unknowns) const;
  /// diag(Q), in the order of the unknowns.
  [[nodiscard]] Eigen::VectorXd diagonal() const;
  /// Column j of Q, by one forward and one back substitution: D (D N D)^-1 e_j D_j.
  [[nodiscard]] Eigen::VectorXd column(int j) const;
  /// Q b, by one forward and one back substitution. Not counted: the counters count what the
  /// sections ask of the cofactors' entries.
  [[nodiscard]] Eigen::VectorXd solve(const Eigen::VectorXd& b) const;
  /// Q B for a block of right-hand sides, in one solve: D (D N D)^-1 D B. Not counted.
  [[nodiscard]] Eigen::MatrixXd solve_columns(const Eigen::MatrixXd& b) const;
  /// The cofactors Q_ab of the unknowns listed (a, b index `unknowns`), symmetric. Entries on
  /// the factor's pattern come from the selected inverse; for every column with an entry off
  /// the pattern the whole column is solved for, and `columns_solved`, when given, counts them.
  [[nodiscard]] Eigen::MatrixXd block(std::span<const int> unknowns,
                                      int* columns_solved = nullptr) const;

  /// The same cofactors (shared) holding, besides, every pair of each of `groups` (indices of
  /// unknowns) off the factor's pattern, computed at once from the selected inverse by the
  /// Takahashi recurrence along the elimination tree (src/solve/selected_inverse.hpp), each
  /// shared step once: a fixed amount of work per pair, not a column's solve. `segments`, when
  /// given, counts the recurrence's row segments (its work and memory).
  [[nodiscard]] Cofactors with_pairs(const std::vector<std::vector<int>>& groups,
                                     long* segments = nullptr) const;
  /// How many pairs are held beside the pattern.
  [[nodiscard]] long pairs_beside() const;

  /// The same cofactors (shared), counted into `counters` instead.
  [[nodiscard]] Cofactors counted_by(CofactorCounters* counters) const;

 private:
  std::shared_ptr<const SelectedInverse> scaled_;
  Eigen::VectorXd scale_;
  /// (N^-1)_ij of the scaled matrix, i < j, off the pattern, keyed i * size() + j.
  std::shared_ptr<const std::unordered_map<long, double>> beside_;
  CofactorCounters* counters_ = nullptr;

  [[nodiscard]] const SelectedInverse& scaled() const;
};

}  // namespace inertc
