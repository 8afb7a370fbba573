#pragma once
/// \file cofactors.hpp
/// The cofactor matrix Q = (A'PA)^-1 of an adjustment (thesis §3.2, eq. 3.10: covariance
/// sigma0^2 Q) as a value of its own, without a dense inverse. The adjustment factors the
/// scaled normal matrix D N D (D = diag(N)^-1/2, normal_equations.hpp), so Q = D (D N D)^-1 D:
/// an entry on the pattern of the Cholesky factor comes from the selected inverse of D N D; a
/// block with entries off the pattern takes the columns it lacks from forward and back
/// substitutions with the factor, one per column, so that the cost stays proportional to the
/// factor's non-zeros times the columns needed.
///
/// The accuracy analysis (accuracy.hpp) and the correlations (correlations.hpp) take their
/// blocks from here. A Cofactors value counts the blocks it was asked for and the columns it
/// solved (counters()): the tests use the counts to show that a run computes each analysis
/// once. It is read by one thread at a time (a study's schemes each have their own).
///
/// Units: those of the unknowns (radians, metres, parameter units of eq. 3.2), squared or mixed.

#include <Eigen/Core>
#include <optional>
#include <span>

#include "inertc/solve/selected_inverse.hpp"

namespace inertc {

class Cofactors {
 public:
  /// What a Cofactors value has been asked for since it was made.
  struct Counters {
    long blocks = 0;          ///< calls of block()
    long columns_solved = 0;  ///< columns solved by substitution (column(), block())
  };

  Cofactors() = default;
  /// \param scaled the selected inverse of D N D, \param scale the diagonal of D.
  Cofactors(SelectedInverse scaled, Eigen::VectorXd scale);

  [[nodiscard]] int size() const { return scaled_.size(); }
  /// Q_ij if it lies on the pattern of the factor (every pair of unknowns that share an
  /// observation, among others); none otherwise.
  [[nodiscard]] std::optional<double> entry(int i, int j) const;
  /// diag(Q), in the order of the unknowns.
  [[nodiscard]] Eigen::VectorXd diagonal() const;
  /// Column j of Q, by one forward and one back substitution: D (D N D)^-1 e_j D_j.
  [[nodiscard]] Eigen::VectorXd column(int j) const;
  /// Q B for a block of right-hand sides, in one solve: D (D N D)^-1 D B. Not counted in
  /// counters(), which count what the sections ask of the cofactors.
  [[nodiscard]] Eigen::MatrixXd solve(const Eigen::MatrixXd& b) const;
  /// The cofactors Q_ab of the unknowns listed (a, b index `unknowns`), symmetric. Entries on
  /// the factor's pattern come from the selected inverse; for every column with an entry off
  /// the pattern the whole column is solved for, and `columns_solved`, when given, counts them.
  [[nodiscard]] Eigen::MatrixXd block(std::span<const int> unknowns,
                                      int* columns_solved = nullptr) const;

  [[nodiscard]] const Counters& counters() const { return counters_; }

 private:
  SelectedInverse scaled_;
  Eigen::VectorXd scale_;
  mutable Counters counters_;
};

}  // namespace inertc
