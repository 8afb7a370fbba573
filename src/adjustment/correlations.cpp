#include "inertc/adjustment/correlations.hpp"

#include <cmath>
#include <map>
#include <numeric>

namespace inertc {

namespace {

// The unknowns of the parameters leg `leg` uses, in category order.
std::vector<int> leg_parameters(const Deck& deck, const AdjustmentResult& result, std::size_t leg) {
  std::vector<int> unknowns;
  for (int c = 0; c < kCategories; ++c)
    if (const auto k = deck.allocation.parameter(leg, c))
      unknowns.push_back(result.unknowns.parameter(c, *k));
  return unknowns;
}

}  // namespace

CorrelationBlock correlation_block(const AdjustmentResult& result, std::vector<int> unknowns,
                                   int* columns_solved) {
  CorrelationBlock block;
  const Eigen::MatrixXd q = result.cofactors.block(unknowns, columns_solved);
  const Eigen::VectorXd inverse_sd = q.diagonal().cwiseSqrt().cwiseInverse();
  block.matrix = inverse_sd.asDiagonal() * q * inverse_sd.asDiagonal();
  // Exactly 1 on the diagonal, and symmetric to the last bit whatever the rounding above.
  for (Eigen::Index a = 0; a < block.matrix.rows(); ++a) {
    block.matrix(a, a) = 1.0;
    for (Eigen::Index b = 0; b < a; ++b) block.matrix(b, a) = block.matrix(a, b);
  }
  block.unknowns = std::move(unknowns);
  return block;
}

ParameterCorrelations parameter_correlations(const Deck& deck, const AdjustmentResult& result,
                                             int full_limit) {
  ParameterCorrelations out;
  const int first = result.unknowns.station_unknowns();
  const int count = result.unknowns.parameter_unknowns();
  if (count == 0) return out;
  int solved = 0;
  if (count <= full_limit) {
    std::vector<int> all(static_cast<std::size_t>(count));
    std::iota(all.begin(), all.end(), first);
    out.blocks.push_back(correlation_block(result, std::move(all), &solved));
    out.columns_solved = solved;
    return out;
  }
  out.full = false;
  std::map<std::vector<int>, std::size_t> seen;  // parameter set -> block
  for (std::size_t leg = 0; leg < deck.network.legs.size(); ++leg) {
    std::vector<int> set = leg_parameters(deck, result, leg);
    if (set.empty()) continue;
    const auto [it, fresh] = seen.emplace(set, out.blocks.size());
    if (fresh) {
      out.blocks.push_back(correlation_block(result, std::move(set), &solved));
      out.columns_solved += solved;
    }
    out.blocks[it->second].legs.push_back(leg);
  }
  return out;
}

}  // namespace inertc
