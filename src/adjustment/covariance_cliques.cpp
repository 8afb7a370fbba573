#include "inertc/adjustment/covariance_cliques.hpp"

#include <numeric>
#include <set>
#include <utility>

#include "inertc/adjustment/correlations.hpp"
#include "inertc/adjustment/length_relative_accuracy.hpp"

namespace inertc {

std::vector<std::vector<int>> line_cliques(const Deck& deck, const UnknownIndex& index) {
  std::vector<std::vector<int>> cliques;
  for (const Line& line : directly_connected_lines(deck.network))
    cliques.push_back({index.station(line.from, Component::Latitude),
                       index.station(line.from, Component::Longitude),
                       index.station(line.to, Component::Latitude),
                       index.station(line.to, Component::Longitude)});
  return cliques;
}

std::vector<std::vector<int>> correlation_cliques(const Deck& deck, const UnknownIndex& index) {
  std::vector<std::vector<int>> cliques;
  if (!deck.options.prints(PrintSection::Correlations)) return cliques;
  const int first = index.station_unknowns();
  const int count = index.parameter_unknowns();
  if (count <= kFullCorrelationLimit) {
    std::vector<int> all(static_cast<std::size_t>(count));
    std::iota(all.begin(), all.end(), first);
    cliques.push_back(std::move(all));
    return cliques;
  }
  std::set<std::vector<int>> seen;
  for (std::size_t leg = 0; leg < deck.network.legs.size(); ++leg) {
    std::vector<int> set;
    for (int c = 0; c < kCategories; ++c)
      if (const auto k = deck.allocation.parameter(leg, c)) set.push_back(index.parameter(c, *k));
    if (set.size() > 1 && seen.insert(set).second) cliques.push_back(std::move(set));
  }
  return cliques;
}

CovarianceCliques listing_cliques(bool reading_tests) {
  return [reading_tests](const Deck& deck, const UnknownIndex& index,
                         const std::vector<Observation>& observations) {
    std::vector<std::vector<int>> cliques = line_cliques(deck, index);
    if (reading_tests)
      for (std::vector<int>& coupling : reading_couplings(observations))
        cliques.push_back(std::move(coupling));
    for (std::vector<int>& set : correlation_cliques(deck, index))
      cliques.push_back(std::move(set));
    return cliques;
  };
}

}  // namespace inertc
