#include "inertc/study_context.hpp"

#include <algorithm>
#include <map>
#include <stdexcept>
#include <utility>

#include "inertc/profile_ordering.hpp"
#include "inertc/unknown_graph.hpp"

namespace inertc {

Permutation station_ordering(const Network& network, OrderingMethod method) {
  std::map<int, int> index;
  for (std::size_t s = 0; s < network.stations.size(); ++s)
    index.emplace(network.stations[s].ssn, static_cast<int>(s));
  const auto coordinates = [](int s, std::vector<int>& out) {
    for (int c = 0; c < 3; ++c) out.push_back(3 * s + c);
  };
  std::vector<std::vector<int>> cliques;
  for (std::size_t s = 0; s < network.stations.size(); ++s) {
    cliques.emplace_back();
    coordinates(static_cast<int>(s), cliques.back());
  }
  for (const Leg& leg : network.legs)
    for (std::size_t r = 0; r + 1 < leg.readings.size(); ++r) {
      const auto a = index.find(leg.readings[r].ssn);
      const auto b = index.find(leg.readings[r + 1].ssn);
      if (a == index.end() || b == index.end()) continue;  // check_datum's and the reader's case
      std::vector<int> pair;
      coordinates(a->second, pair);
      coordinates(b->second, pair);
      cliques.push_back(std::move(pair));
    }
  const UnknownGraph graph(static_cast<int>(3 * network.stations.size()), cliques);
  if (method == OrderingMethod::ReverseCuthillMcKee) return reverse_cuthill_mckee_ordering(graph);
  if (method == OrderingMethod::Banker) return banker_ordering(graph);
  throw std::invalid_argument("station_ordering: BANKER or RCM expected");
}

Permutation with_parameters(const Permutation& stations, const SparsityPattern& pattern) {
  const int station_count = static_cast<int>(stations.size());
  if (pattern.size < station_count)
    throw std::invalid_argument("with_parameters: fewer unknowns than station unknowns");
  std::vector<int> position(stations.size());
  for (int k = 0; k < station_count; ++k) position[stations[k]] = k;
  // after[k]: the parameters numbered right after the k-th station unknown (k = station_count:
  // at the end). A parameter's column of the upper triangle holds all its station rows.
  std::vector<std::vector<int>> after(stations.size() + 1);
  for (int p = station_count; p < pattern.size; ++p) {
    int last = -1;
    for (int v = pattern.column_starts[p]; v < pattern.column_starts[p + 1]; ++v)
      if (const int r = pattern.row_indices[v]; r < station_count)
        last = std::max(last, position[r]);
    after[last < 0 ? station_count : last].push_back(p);
  }
  Permutation perm;
  perm.reserve(static_cast<std::size_t>(pattern.size));
  for (int k = 0; k <= station_count; ++k) {
    if (k < station_count) perm.push_back(stations[k]);
    perm.insert(perm.end(), after[k].begin(), after[k].end());
  }
  return perm;
}

StudyContext study_context(const Deck& deck) {
  StudyContext context;
  context.ordering = ordering_for(OrderingMethod::Amd);
  context.lines = directly_connected_lines(deck.network);
  return context;
}

}  // namespace inertc
