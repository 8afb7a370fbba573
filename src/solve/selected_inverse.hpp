#pragma once
/// \file selected_inverse.hpp
/// Private to the solve stage: every other stage reads N^-1 through Cofactors (cofactors.hpp),
/// which holds one of these, and covariance_factor() makes them.
///
/// Entries of the inverse of a sparse symmetric positive definite matrix on the pattern of its
/// Cholesky factor (Takahashi, Fagan and Chen 1973), without forming the dense inverse, computed
/// supernode by supernode with dense blocks (the supernodal form of the recursion, as in Lin et
/// al.'s SelInv, 2011) straight from CHOLMOD's supernodal factor.
///
/// With P N P' = L L' and Z = (P N P')^-1 = L'^-1 L^-1, take a supernode J (columns J, the rows
/// R below them in its pattern): L = [L_JJ 0; L_RJ L_RR]. Then with Y = L_RJ L_JJ^-1,
///   Z_RJ = -Z_RR Y,    Z_JJ = L_JJ^-T L_JJ^-1 - Y' Z_RJ,
/// and Z_RR lies on the pattern of the later supernodes (the pattern is chordal: the rows R of
/// a supernode are a clique of its ancestors), so from the last supernode to the first every
/// block needed is final. The work is two BLAS-3 products per supernode (TRMM, SYMM, GEMM), of
/// the order of the factorisation's own. That gives every entry of N^-1 on the pattern of
/// L + L': the variances (eq. 3.10), a Q a' for every observation row (whose unknowns are coupled
/// in N, hence in L), and 2x2 station blocks.

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "inertc/solve/ordering.hpp"
#include "inertc/solve/supernodal_layout.hpp"

namespace inertc {

/// Solves N X = B for a block of right-hand sides in the original order of the unknowns.
using BlockSolve = std::function<Eigen::MatrixXd(const Eigen::MatrixXd&)>;

class SelectedInverse {
 public:
  SelectedInverse() = default;
  /// \param layout the factor's pattern, shared with the solver that analysed it;
  /// \param values L of P N P' in that layout (layout->value_count() of them), kept for
  /// entries() (an aliasing pointer that keeps the factor alive);
  /// \param solve solves with the same factor, for column() and columns().
  SelectedInverse(std::shared_ptr<const SupernodalLayout> layout,
                  std::shared_ptr<const double[]> values, BlockSolve solve);
  /// Z made in L's own storage, which it overwrites: supernode J's columns of L are last read
  /// when J is reached, from the last supernode to the first, and Z_J is written there, so the
  /// arithmetic is the constructor's, value for value. A run then holds one array of the
  /// factor's size instead of two (316 x 316 grid: about 5 GB). entries() off the pattern reads
  /// L and is not available; `solve` (column(), columns(), solve()) must not need L's values.
  [[nodiscard]] static SelectedInverse in_place(std::shared_ptr<const SupernodalLayout> layout,
                                                std::shared_ptr<double[]> values, BlockSolve solve);

  [[nodiscard]] int size() const { return layout_ ? layout_->size() : 0; }
  /// (N^-1)_ij for original unknowns i, j, if it lies on the pattern of L + L' or if i and j
  /// are not connected in the graph of N (then exactly 0: on a deck without cross-component
  /// parameters the latitudes, longitudes and elevations are three independent systems).
  [[nodiscard]] std::optional<double> entry(int i, int j) const;
  /// (N^-1)_ab for every pair of the original unknowns listed (a, b index `unknowns`): the
  /// values entry() gives, symmetric, into `out`; false (and `out` unspecified) when a pair
  /// has none. The unknowns are taken in the factor's order and each one's column of the
  /// pattern is walked once for all the later ones, instead of a search from the start for
  /// each pair: the blocks of the reading tests and of every residual's cofactor.
  [[nodiscard]] bool gather(std::span<const int> unknowns, Eigen::MatrixXd& out) const;
  /// (N^-1)_ij; throws std::out_of_range outside the pattern.
  [[nodiscard]] double at(int i, int j) const;
  /// diag(N^-1), in the original order.
  [[nodiscard]] Eigen::VectorXd diagonal() const;
  /// Column j of N^-1 in the original order, by a forward and a back substitution with the
  /// factor (N^-1 e_j): for the entries off the pattern, at O(nonzeros of L) per column and
  /// without a dense inverse.
  [[nodiscard]] Eigen::VectorXd column(int j) const;
  /// Columns js of N^-1 (one per column of the result), in one multi-right-hand-side solve:
  /// CHOLMOD's supernodal solve then runs at BLAS-3 speed over the block.
  [[nodiscard]] Eigen::MatrixXd columns(std::span<const int> js) const;
  /// What entries() computed: the pairs off the pattern and the row segments Z_iJ they took.
  struct EntriesWork {
    long off_pattern = 0;     ///< pairs asked for that lie off the pattern (and are connected)
    long segments = 0;        ///< row segments Z_iJ computed (the recursion's memo)
    long segment_values = 0;  ///< their values: the memory the recursion held at its peak
  };
  /// (N^-1)_ij for every pair asked (original unknowns), on the pattern or off it, by the
  /// restricted recurrence of the file's comment; `work`, when given, says what it took.
  [[nodiscard]] std::vector<double> entries(std::span<const std::pair<int, int>> pairs,
                                            EntriesWork* work = nullptr) const;
  /// N^-1 B for a block of right-hand sides in the original order, in one solve.
  [[nodiscard]] Eigen::MatrixXd solve(const Eigen::MatrixXd& b) const;

 private:
  std::shared_ptr<const SupernodalLayout> layout_;
  /// Z in the layout of L, each diagonal block full; shared by copies, written only while
  /// constructing.
  std::shared_ptr<double[]> z_;
  std::shared_ptr<const double[]> l_;  ///< the factor's values (none when Z overwrote them)
  BlockSolve solve_;
};

}  // namespace inertc
