#include "inertc/solve/normal_equations.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace inertc {

NormalEquations::NormalEquations(const std::vector<Observation>& observations, int unknowns) {
  // The rows' patterns, and each row's slots, in flat arrays (one row after the other).
  const std::size_t m = observations.size();
  row_start_.reserve(m + 1);
  row_start_.push_back(0);
  slot_start_.reserve(m + 1);
  slot_start_.push_back(0);
  for (const Observation& o : observations) {
    const std::vector<int> pattern = row_pattern(o);
    row_unknowns_.insert(row_unknowns_.end(), pattern.begin(), pattern.end());
    row_start_.push_back(static_cast<int>(row_unknowns_.size()));
    slot_start_.push_back(slot_start_.back() +
                          static_cast<int>(pattern.size() * (pattern.size() + 1) / 2));
  }
  // The observations that involve each unknown (by a counting sort), then each column's rows
  // (the unknowns that share an observation with it, up to the diagonal) gathered once each
  // with a marker: the pattern is built in time proportional to its size, without sorting
  // duplicates.
  const auto n = static_cast<std::size_t>(unknowns);
  std::vector<int> touching_start(n + 1, 0), touching(row_unknowns_.size());
  for (int k : row_unknowns_) ++touching_start[static_cast<std::size_t>(k) + 1];
  for (std::size_t k = 0; k < n; ++k) touching_start[k + 1] += touching_start[k];
  {
    std::vector<int> next(touching_start.begin(), touching_start.end() - 1);
    for (std::size_t i = 0; i < m; ++i)
      for (int e = row_start_[i]; e < row_start_[i + 1]; ++e)
        touching[static_cast<std::size_t>(next[static_cast<std::size_t>(row_unknowns_[e])]++)] =
            static_cast<int>(i);
  }
  std::vector<int> starts{0}, inner, marker(n, -1);
  for (int k = 0; k < unknowns; ++k) {
    const std::size_t first = inner.size();
    marker[k] = k;
    inner.push_back(k);  // a zero diagonal is still there
    for (int t = touching_start[k]; t < touching_start[k + 1]; ++t) {
      const int i = touching[t];
      for (int e = row_start_[i]; e < row_start_[i + 1]; ++e) {
        const int r = row_unknowns_[e];
        if (r >= k) break;  // patterns are sorted
        if (marker[r] != k) {
          marker[r] = k;
          inner.push_back(r);
        }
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
  row_slots_.resize(static_cast<std::size_t>(slot_start_.back()));
  std::vector<int>& position = marker;
  for (int k = 0; k < unknowns; ++k) {
    for (int v = starts[k]; v < starts[k + 1]; ++v) position[inner[v]] = v;
    for (int t = touching_start[k]; t < touching_start[k + 1]; ++t) {
      const int i = touching[t];
      const int* u = row_unknowns_.data() + row_start_[i];
      const int* u_end = row_unknowns_.data() + row_start_[i + 1];
      const auto b = static_cast<std::size_t>(std::lower_bound(u, u_end, k) - u);
      int* slot = row_slots_.data() + slot_start_[i] + b * (b + 1) / 2;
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
  if (rows.size() + 1 != row_start_.size())
    throw std::logic_error("one row per observation expected");
  double* values = matrix_.valuePtr();
  std::fill(values, values + matrix_.nonZeros(), 0.0);
  rhs_.setZero();
  decltype(LinearisedRow::partials) a{};  // as many as a row can have
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const int* u = row_unknowns_.data() + row_start_[i];
    const auto size = static_cast<std::size_t>(row_start_[i + 1] - row_start_[i]);
    // The row's partials in the order of its pattern.
    std::fill(a.begin(), a.begin() + static_cast<std::ptrdiff_t>(size), 0.0);
    for (int k = 0; k < rows[i].size; ++k)
      a[static_cast<std::size_t>(std::lower_bound(u, u + size, rows[i].unknowns[k]) - u)] +=
          rows[i].partials[k];
    const double p = weights[i];
    const int* slot = row_slots_.data() + slot_start_[i];
    for (std::size_t b = 0; b < size; ++b) {
      for (std::size_t c = 0; c <= b; ++c) values[*slot++] += p * a[c] * a[b];
      rhs_[u[b]] -= p * a[b] * misclosure[static_cast<Eigen::Index>(i)];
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
