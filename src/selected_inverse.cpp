#include "inertc/selected_inverse.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

namespace inertc {

namespace {

// Index into the value array of the lower-triangle entry (row, col), row >= col, or -1.
int find_entry(const Eigen::SparseMatrix<double>& m, int row, int col) {
  const int* inner = m.innerIndexPtr();
  const int* begin = inner + m.outerIndexPtr()[col];
  const int* end = inner + m.outerIndexPtr()[col + 1];
  const int* it = std::lower_bound(begin, end, row);
  return (it != end && *it == row) ? static_cast<int>(it - inner) : -1;
}

}  // namespace

SelectedInverse::SelectedInverse(const Eigen::SparseMatrix<double>& factor, Permutation permutation)
    : factor_(factor), z_(factor), perm_(std::move(permutation)), position_(perm_.size()) {
  for (std::size_t k = 0; k < perm_.size(); ++k) position_[perm_[k]] = static_cast<int>(k);
  const int n = static_cast<int>(factor.cols());
  const int* starts = factor.outerIndexPtr();
  const int* rows = factor.innerIndexPtr();
  const double* l = factor.valuePtr();
  double* z = z_.valuePtr();
  // where[r]: position of row r among the off-diagonal rows S of the current column j, or -1.
  std::vector<int> where(static_cast<std::size_t>(n), -1);
  std::vector<double> sums;
  for (int j = n - 1; j >= 0; --j) {
    const int diag = starts[j];
    const int end = starts[j + 1];
    if (rows[diag] != j) throw std::logic_error("factor column without its diagonal first");
    const double ljj = l[diag];
    const int count = end - diag - 1;
    sums.assign(static_cast<std::size_t>(count), 0.0);
    for (int b = diag + 1; b < end; ++b) where[rows[b]] = b - diag - 1;
    // sums[i] = sum over k in S of Z_ik L_kj. Every pair (i, k) of S lies in column min(i, k)
    // of Z (the pattern is chordal), and every column k > j is final: one pass down each
    // column k of S adds Z_rk L_kj to row r and Z_rk L_rj to row k, so the cost is that of
    // the pattern, with no search.
    for (int b = diag + 1; b < end; ++b) {
      const int k = rows[b];
      const int at_k = b - diag - 1;
      int found = 0;
      for (int a = starts[k]; a < starts[k + 1]; ++a) {
        const int w = where[rows[a]];
        if (w < 0) continue;
        ++found;
        sums[w] += z[a] * l[b];
        if (rows[a] != k) sums[at_k] += z[a] * l[diag + 1 + w];
      }
      if (found != end - b) throw std::logic_error("factor pattern is not chordal");
    }
    double diagonal_sum = 0.0;
    for (int b = diag + 1; b < end; ++b) {
      z[b] = -sums[b - diag - 1] / ljj;
      diagonal_sum += z[b] * l[b];
      where[rows[b]] = -1;
    }
    z[diag] = 1.0 / (ljj * ljj) - diagonal_sum / ljj;
  }
}

std::optional<double> SelectedInverse::entry(int i, int j) const {
  int a = position_[i];
  int b = position_[j];
  if (a < b) std::swap(a, b);
  const int at = find_entry(z_, a, b);
  if (at < 0) return std::nullopt;
  return z_.valuePtr()[at];
}

double SelectedInverse::at(int i, int j) const {
  const auto value = entry(i, j);
  if (!value) throw std::out_of_range("inverse entry outside the pattern of the factor");
  return *value;
}

Eigen::VectorXd SelectedInverse::diagonal() const {
  Eigen::VectorXd d(size());
  for (int i = 0; i < size(); ++i) d[i] = at(i, i);
  return d;
}

Eigen::VectorXd SelectedInverse::column(int j) const {
  const int n = size();
  if (j < 0 || j >= n) throw std::out_of_range("inverse column outside the matrix");
  // (P N P')^-1 e_{position(j)} = L'^-1 L^-1 e: only rows from position(j) on are non-zero
  // after the forward substitution, but the back substitution fills the whole column.
  Eigen::VectorXd y = Eigen::VectorXd::Zero(n);
  y[position_[j]] = 1.0;
  const auto lower = factor_.triangularView<Eigen::Lower>();
  lower.solveInPlace(y);
  lower.transpose().solveInPlace(y);
  Eigen::VectorXd out(n);
  for (int k = 0; k < n; ++k) out[perm_[k]] = y[k];
  return out;
}

}  // namespace inertc
