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
  for (int j = n - 1; j >= 0; --j) {
    const int diag = starts[j];
    if (rows[diag] != j) throw std::logic_error("factor column without its diagonal first");
    const double ljj = l[diag];
    // Off-diagonal entries of column j, from the bottom so that each Z_ij uses only columns
    // > j (all known) and the Z_kj of this column are not needed yet.
    for (int a = starts[j + 1] - 1; a > diag; --a) {
      const int i = rows[a];
      double sum = 0.0;
      for (int b = diag + 1; b < starts[j + 1]; ++b) {
        const int k = rows[b];
        const int at = k >= i ? find_entry(z_, k, i) : find_entry(z_, i, k);
        if (at < 0) throw std::logic_error("factor pattern is not chordal");
        sum += z[at] * l[b];
      }
      z[a] = -sum / ljj;
    }
    double sum = 0.0;
    for (int b = diag + 1; b < starts[j + 1]; ++b) sum += z[b] * l[b];
    z[diag] = 1.0 / (ljj * ljj) - sum / ljj;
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
