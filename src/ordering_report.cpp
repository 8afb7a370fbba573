#include "inertc/ordering_report.hpp"

#include <utility>

#include "inertc/profile_ordering.hpp"
#include "inertc/unknown_graph.hpp"

namespace inertc {

OrderingReport ordering_report(const SparsityPattern& pattern, std::span<const int> permutation,
                               std::string method) {
  const UnknownGraph graph = UnknownGraph::from_compressed_columns(
      pattern.size, pattern.column_starts, pattern.row_indices);
  const Permutation natural = natural_ordering(pattern.size);
  OrderingReport report;
  report.method = std::move(method);
  report.unknowns = pattern.size;
  report.nonzeros = lower_nonzeros(graph);
  report.profile_before = profile(graph, natural);
  report.bandwidth_before = half_bandwidth(graph, natural);
  report.profile_after = profile(graph, permutation);
  report.bandwidth_after = half_bandwidth(graph, permutation);
  return report;
}

}  // namespace inertc
