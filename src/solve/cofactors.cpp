#include "inertc/solve/cofactors.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>
#include <vector>

#include "selected_inverse.hpp"

namespace inertc {

Cofactors::Cofactors(SelectedInverse scaled, Eigen::VectorXd scale, CofactorCounters* counters)
    : scaled_(std::make_shared<const SelectedInverse>(std::move(scaled))),
      scale_(std::move(scale)),
      counters_(counters) {}

const SelectedInverse& Cofactors::scaled() const {
  if (!scaled_) throw std::logic_error("cofactors without a factor");
  return *scaled_;
}

int Cofactors::size() const {
  return scaled_ ? scaled_->size() : 0;
}

std::optional<double> Cofactors::entry(int i, int j) const {
  auto z = scaled().entry(i, j);
  if (!z && beside_) {
    const auto found = beside_->find(static_cast<long>(std::min(i, j)) * size() + std::max(i, j));
    if (found != beside_->end()) z = found->second;
  }
  if (!z) return std::nullopt;
  return *z * scale_[i] * scale_[j];
}

double Cofactors::at(int i, int j) const {
  const std::optional<double> value = entry(i, j);
  if (!value) throw std::out_of_range("a cofactor off the pattern of the factor");
  return *value;
}

std::optional<Eigen::MatrixXd> Cofactors::entries(std::span<const int> unknowns) const {
  const auto n = static_cast<Eigen::Index>(unknowns.size());
  Eigen::MatrixXd q;
  if (scaled().gather(unknowns, q)) {
    for (Eigen::Index b = 0; b < n; ++b)
      for (Eigen::Index a = 0; a <= b; ++a)  // entry()'s product, in its order
        q(a, b) = q(b, a) = q(a, b) * scale_[unknowns[a]] * scale_[unknowns[b]];
    return q;
  }
  if (!beside_) return std::nullopt;
  q.resize(n, n);
  for (Eigen::Index b = 0; b < n; ++b)
    for (Eigen::Index a = 0; a <= b; ++a) {
      const std::optional<double> value = entry(unknowns[a], unknowns[b]);
      if (!value) return std::nullopt;
      q(a, b) = q(b, a) = *value;
    }
  return q;
}

bool Cofactors::holds(std::span<const int> unknowns) const {
  if (!beside_) {
    Eigen::MatrixXd z;
    return scaled().gather(unknowns, z);
  }
  for (std::size_t a = 0; a < unknowns.size(); ++a)
    for (std::size_t b = a + 1; b < unknowns.size(); ++b)
      if (!entry(unknowns[a], unknowns[b])) return false;
  return true;
}

Eigen::VectorXd Cofactors::diagonal() const {
  return scaled().diagonal().cwiseProduct(scale_.cwiseAbs2());
}

Eigen::VectorXd Cofactors::column(int j) const {
  if (counters_) ++counters_->columns_solved;
  return scale_.cwiseProduct(scaled().column(j)) * scale_[j];
}

Eigen::VectorXd Cofactors::solve(const Eigen::VectorXd& b) const {
  return solve_columns(b);
}

Eigen::MatrixXd Cofactors::solve_columns(const Eigen::MatrixXd& b) const {
  return scale_.asDiagonal() * scaled().solve(scale_.asDiagonal() * b);
}

Eigen::MatrixXd Cofactors::block(std::span<const int> unknowns, int* columns_solved) const {
  if (counters_) ++counters_->blocks;
  const auto n = static_cast<Eigen::Index>(unknowns.size());
  Eigen::MatrixXd q(n, n);
  if (Eigen::MatrixXd z; scaled().gather(unknowns, z)) {
    for (Eigen::Index b = 0; b < n; ++b)
      for (Eigen::Index a = b; a < n; ++a)  // entry()'s product, in the order used below
        q(a, b) = q(b, a) = z(a, b) * scale_[unknowns[a]] * scale_[unknowns[b]];
    if (columns_solved) *columns_solved = 0;
    return q;
  }
  std::vector<Eigen::Index> incomplete;  // columns of the block with an entry off the pattern
  for (Eigen::Index b = 0; b < n; ++b) {
    bool complete = true;
    for (Eigen::Index a = b; a < n && complete; ++a)
      complete = entry(unknowns[a], unknowns[b]).has_value();
    if (complete)
      for (Eigen::Index a = b; a < n; ++a) q(a, b) = *entry(unknowns[a], unknowns[b]);
    else
      incomplete.push_back(b);
  }
  if (!incomplete.empty()) {  // one multi-right-hand-side solve for all of them
    std::vector<int> js;
    for (Eigen::Index b : incomplete) js.push_back(unknowns[b]);
    const Eigen::MatrixXd columns = scaled().columns(js);
    if (counters_) counters_->columns_solved += static_cast<long>(incomplete.size());
    for (std::size_t c = 0; c < incomplete.size(); ++c) {
      const Eigen::Index b = incomplete[c];
      for (Eigen::Index a = b; a < n; ++a)
        q(a, b) = columns(unknowns[a], static_cast<Eigen::Index>(c)) * scale_[unknowns[a]] *
                  scale_[unknowns[b]];
    }
  }
  for (Eigen::Index b = 0; b < n; ++b)
    for (Eigen::Index a = b + 1; a < n; ++a) q(b, a) = q(a, b);
  if (columns_solved) *columns_solved = static_cast<int>(incomplete.size());
  return q;
}

Cofactors Cofactors::with_pairs(const std::vector<std::vector<int>>& groups, long* segments) const {
  const SelectedInverse& z = scaled();
  const long n = size();
  std::unordered_map<long, double> beside = beside_ ? *beside_ : std::unordered_map<long, double>();
  std::vector<std::pair<int, int>> pairs;
  std::vector<long> keys;
  for (const std::vector<int>& group : groups)
    for (std::size_t a = 0; a < group.size(); ++a)
      for (std::size_t b = a + 1; b < group.size(); ++b) {
        const int i = std::min(group[a], group[b]), j = std::max(group[a], group[b]);
        if (z.entry(i, j)) continue;
        const long key = i * n + j;
        if (!beside.emplace(key, 0.0).second) continue;
        pairs.emplace_back(i, j);
        keys.push_back(key);
      }
  SelectedInverse::EntriesWork work;
  const std::vector<double> values = z.entries(pairs, &work);
  for (std::size_t p = 0; p < pairs.size(); ++p) beside[keys[p]] = values[p];
  if (segments) *segments = work.segments;
  Cofactors out = *this;
  out.beside_ = std::make_shared<const std::unordered_map<long, double>>(std::move(beside));
  return out;
}

long Cofactors::pairs_beside() const {
  return beside_ ? static_cast<long>(beside_->size()) : 0;
}

Cofactors Cofactors::counted_by(CofactorCounters* counters) const {
  Cofactors out = *this;
  out.counters_ = counters;
  return out;
}

}  // namespace inertc
