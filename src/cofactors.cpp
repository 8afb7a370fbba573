#include "inertc/cofactors.hpp"

#include <vector>

namespace inertc {

Eigen::VectorXd cofactor_column(const AdjustmentResult& result, int j) {
  return result.scale.cwiseProduct(result.scaled_cofactors.column(j)) * result.scale[j];
}

Eigen::MatrixXd cofactor_block(const AdjustmentResult& result, std::span<const int> unknowns,
                               int* columns_solved) {
  const auto n = static_cast<Eigen::Index>(unknowns.size());
  Eigen::MatrixXd q(n, n);
  std::vector<Eigen::Index> incomplete;  // columns of the block with an entry off the pattern
  for (Eigen::Index b = 0; b < n; ++b) {
    bool complete = true;
    for (Eigen::Index a = b; a < n && complete; ++a)
      complete = result.cofactor(unknowns[a], unknowns[b]).has_value();
    if (complete)
      for (Eigen::Index a = b; a < n; ++a) q(a, b) = *result.cofactor(unknowns[a], unknowns[b]);
    else
      incomplete.push_back(b);
  }
  if (!incomplete.empty()) {  // one multi-right-hand-side solve for all of them
    std::vector<int> js;
    for (Eigen::Index b : incomplete) js.push_back(unknowns[b]);
    const Eigen::MatrixXd columns = result.scaled_cofactors.columns(js);
    for (std::size_t c = 0; c < incomplete.size(); ++c) {
      const Eigen::Index b = incomplete[c];
      for (Eigen::Index a = b; a < n; ++a)
        q(a, b) = columns(unknowns[a], static_cast<Eigen::Index>(c)) * result.scale[unknowns[a]] *
                  result.scale[unknowns[b]];
    }
  }
  for (Eigen::Index b = 0; b < n; ++b)
    for (Eigen::Index a = b + 1; a < n; ++a) q(b, a) = q(a, b);
  if (columns_solved) *columns_solved = static_cast<int>(incomplete.size());
  return q;
}

}  // namespace inertc
