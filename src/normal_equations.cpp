#include "inertc/normal_equations.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace inertc {

NormalEquations::NormalEquations(const std::vector<Observation>& observations, int unknowns) {
  rows_.reserve(observations.size());
  for (const Observation& o : observations) rows_.push_back({row_pattern(o), {}});
  // The observations that involve each unknown, then each column's rows (the unknowns that
  // share an observation with it, up to the diagonal) gathered once each with a marker: the
  // pattern is built in time proportional to its size, without sorting duplicates.
  std::vector<std::vector<int>> touching(static_cast<std::size_t>(unknowns));
  for (std::size_t i = 0; i < rows_.size(); ++i)
    for (int k : rows_[i].unknowns) touching[k].push_back(static_cast<int>(i));
  std::vector<int> starts{0}, inner, marker(static_cast<std::size_t>(unknowns), -1);
  for (int k = 0; k < unknowns; ++k) {
    const std::size_t first = inner.size();
    marker[k] = k;
    inner.push_back(k);  // a zero diagonal is still there
    for (int i : touching[k])
      for (int r : rows_[i].unknowns) {
        if (r >= k) break;  // patterns are sorted
        if (marker[r] != k) {
          marker[r] = k;
          inner.push_back(r);
        }
      }
    std::sort(inner.begin() + static_cast<std::ptrdiff_t>(first), inner.end());
    starts.push_back(static_cast<int>(inner.size()));
  }
  matrix_.resize(unknowns, unknowns);
  matrix_.resizeNonZeros(static_cast<Eigen::Index>(inner.size()));
  std::copy(starts.begin(), starts.end(), matrix_.outerIndexPtr());
  std::copy(inner.begin(), inner.end(), matrix_.innerIndexPtr());
  std::fill(matrix_.valuePtr(), matrix_.valuePtr() + inner.size(), 0.0);
  // Each row's slots, column by column: with the column's entries scattered into `position`,
  // every row that touches the column finds its entries in it without a search.
  for (RowSlots& row : rows_) row.slots.resize(row.unknowns.size() * (row.unknowns.size() + 1) / 2);
  std::vector<int>& position = marker;
  for (int k = 0; k < unknowns; ++k) {
    for (int v = starts[k]; v < starts[k + 1]; ++v) position[inner[v]] = v;
    for (int i : touching[k]) {
      RowSlots& row = rows_[i];
      const std::vector<int>& u = row.unknowns;
      const std::size_t b =
          static_cast<std::size_t>(std::lower_bound(u.begin(), u.end(), k) - u.begin());
      int* slot = row.slots.data() + b * (b + 1) / 2;
      for (std::size_t a = 0; a <= b; ++a) slot[a] = position[u[a]];
    }
  }
  scaled_ = matrix_;
  rhs_ = Eigen::VectorXd::Zero(unknowns);
  scale_ = Eigen::VectorXd::Ones(unknowns);
}

void NormalEquations::assemble(const std::vector<LinearisedRow>& rows,
                               const std::vector<double>& weights,
                               const Eigen::VectorXd& misclosure) {
  if (rows.size() != rows_.size()) throw std::logic_error("one row per observation expected");
  double* values = matrix_.valuePtr();
  std::fill(values, values + matrix_.nonZeros(), 0.0);
  rhs_.setZero();
  std::vector<double> a;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const RowSlots& slots = rows_[i];
    // The row's partials in the order of its pattern.
    a.assign(slots.unknowns.size(), 0.0);
    for (int k = 0; k < rows[i].size; ++k) {
      const auto it =
          std::lower_bound(slots.unknowns.begin(), slots.unknowns.end(), rows[i].unknowns[k]);
      a[it - slots.unknowns.begin()] += rows[i].partials[k];
    }
    const double p = weights[i];
    std::size_t slot = 0;
    for (std::size_t b = 0; b < a.size(); ++b) {
      for (std::size_t c = 0; c <= b; ++c) values[slots.slots[slot++]] += p * a[c] * a[b];
      rhs_[slots.unknowns[b]] -= p * a[b] * misclosure[static_cast<Eigen::Index>(i)];
    }
  }
  const Eigen::VectorXd diagonal = matrix_.diagonal();
  for (int k = 0; k < size(); ++k)
    scale_[k] = diagonal[k] > 0.0 ? 1.0 / std::sqrt(diagonal[k]) : 1.0;
  for (int col = 0; col < size(); ++col)
    for (int v = matrix_.outerIndexPtr()[col]; v < matrix_.outerIndexPtr()[col + 1]; ++v)
      scaled_.valuePtr()[v] = values[v] * scale_[matrix_.innerIndexPtr()[v]] * scale_[col];
}

std::vector<int> NormalEquations::zero_diagonal() const {
  std::vector<int> zeros;
  const Eigen::VectorXd diagonal = matrix_.diagonal();
  for (int k = 0; k < size(); ++k)
    if (!(diagonal[k] > 0.0)) zeros.push_back(k);
  return zeros;
}

SparsityPattern NormalEquations::pattern() const {
  SparsityPattern p;
  p.size = size();
  p.column_starts.assign(matrix_.outerIndexPtr(), matrix_.outerIndexPtr() + size() + 1);
  p.row_indices.assign(matrix_.innerIndexPtr(), matrix_.innerIndexPtr() + matrix_.nonZeros());
  return p;
}

}  // namespace inertc
