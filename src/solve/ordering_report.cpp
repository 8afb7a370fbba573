#include "inertc/solve/ordering_report.hpp"

#include <utility>

#include "inertc/solve/profile_ordering.hpp"

namespace inertc {

OrderingReport ordering_report(const UnknownGraph& graph, std::span<const int> permutation,
                               std::string method) {
  const Permutation natural = natural_ordering(graph.size());
  OrderingReport report;
  report.method = std::move(method);
  report.unknowns = graph.size();
  report.nonzeros = lower_nonzeros(graph);
  report.profile_before = profile(graph, natural);
  report.bandwidth_before = half_bandwidth(graph, natural);
  report.profile_after = profile(graph, permutation);
  report.bandwidth_after = half_bandwidth(graph, permutation);
  return report;
}

}  // namespace inertc
