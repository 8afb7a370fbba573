#include "inertc/cofactors.hpp"

namespace inertc {

Eigen::VectorXd cofactor_column(const AdjustmentResult& result, int j) {
  return result.scale.cwiseProduct(result.scaled_cofactors.column(j)) * result.scale[j];
}

Eigen::MatrixXd cofactor_block(const AdjustmentResult& result, std::span<const int> unknowns,
                               int* columns_solved) {
  const auto n = static_cast<Eigen::Index>(unknowns.size());
  Eigen::MatrixXd q(n, n);
  if (columns_solved) *columns_solved = 0;
  for (Eigen::Index b = 0; b < n; ++b) {
    bool complete = true;
    for (Eigen::Index a = b; a < n && complete; ++a)
      complete = result.cofactor(unknowns[a], unknowns[b]).has_value();
    if (complete) {
      for (Eigen::Index a = b; a < n; ++a) q(a, b) = *result.cofactor(unknowns[a], unknowns[b]);
    } else {
      const Eigen::VectorXd column = cofactor_column(result, unknowns[b]);
      for (Eigen::Index a = b; a < n; ++a) q(a, b) = column[unknowns[a]];
      if (columns_solved) ++*columns_solved;
    }
    for (Eigen::Index a = b + 1; a < n; ++a) q(b, a) = q(a, b);
  }
  return q;
}

}  // namespace inertc
