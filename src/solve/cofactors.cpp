#include "inertc/solve/cofactors.hpp"

#include <utility>
#include <vector>

namespace inertc {

Cofactors::Cofactors(SelectedInverse scaled, Eigen::VectorXd scale)
    : scaled_(std::move(scaled)), scale_(std::move(scale)) {}

std::optional<double> Cofactors::entry(int i, int j) const {
  const auto z = scaled_.entry(i, j);
  if (!z) return std::nullopt;
  return *z * scale_[i] * scale_[j];
}

Eigen::VectorXd Cofactors::diagonal() const {
  return scaled_.diagonal().cwiseProduct(scale_.cwiseAbs2());
}

Eigen::VectorXd Cofactors::column(int j) const {
  ++counters_.columns_solved;
  return scale_.cwiseProduct(scaled_.column(j)) * scale_[j];
}

Eigen::MatrixXd Cofactors::solve(const Eigen::MatrixXd& b) const {
  return scale_.asDiagonal() * scaled_.solve(scale_.asDiagonal() * b);
}

Eigen::MatrixXd Cofactors::block(std::span<const int> unknowns, int* columns_solved) const {
  ++counters_.blocks;
  const auto n = static_cast<Eigen::Index>(unknowns.size());
  Eigen::MatrixXd q(n, n);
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
    const Eigen::MatrixXd columns = scaled_.columns(js);
    counters_.columns_solved += static_cast<long>(incomplete.size());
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

}  // namespace inertc
