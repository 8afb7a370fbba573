// The Allocation container only. Written on branch `adjustment` so that its tests can build
// Decks; the "allocation" helper's version of this file (with allocate() and the schemes)
// supersedes it on merge.
#include "inertc/allocation.hpp"

#include <numeric>
#include <utility>

namespace inertc {

Allocation::Allocation(std::vector<std::array<std::optional<int>, kCategories>> leg_parameters,
                       std::array<int, kCategories> counts)
    : legs_(std::move(leg_parameters)), counts_(counts) {}

int Allocation::total() const {
  return std::accumulate(counts_.begin(), counts_.end(), 0);
}

std::vector<std::size_t> Allocation::legs_using(int category, int number) const {
  std::vector<std::size_t> legs;
  for (std::size_t i = 0; i < legs_.size(); ++i)
    if (legs_[i][category] == number) legs.push_back(i);
  return legs;
}

}  // namespace inertc
