#pragma once
// The graph of the unknowns of an adjustment shaped like the thesis' Arizona test (Table 1,
// Table 2): 24 stations along an L, 36 legs of 18 double runs, system parameters allocated by a
// scheme code (§4.3.1). Test support only: the observation equations themselves belong to the
// adjustment; this knows only which unknowns an observation involves.

#include <vector>

#include "inertc/deck/allocation.hpp"
#include "inertc/solve/unknown_graph.hpp"
#include "support/thesis_network.hpp"

namespace inertc::test {

/// Which unknowns one observation between consecutive stations i, j of a leg involves.
enum class RowShape {
  /// One observation with the 6 coordinates of i and j and every parameter the leg uses.
  AllCoordinatesAllParameters,
  /// Three observations as in eq. 3.2: latitude {phi, lambda of i, j; S1 S2 S3}, longitude
  /// {phi, lambda of i, j; S4 S5 S6}, elevation {phi, lambda, h of i, j; S7 S8 S9}.
  Equation32,
};

/// Station indices 0..23 in Table 1 order: 0..12 are 1001..1013 (the east-west arm, 1001 at
/// the corner), 13..23 are 2002..2012 (the north-south arm, which starts at 1001).
inline std::vector<int> arizona_arm(Direction direction) {
  std::vector<int> stations;
  if (north_south(direction)) {
    stations.push_back(0);
    for (int s = 13; s <= 23; ++s) stations.push_back(s);
  } else {
    for (int s = 0; s <= 12; ++s) stations.push_back(s);
  }
  if (direction == Direction::South || direction == Direction::West)
    stations = std::vector<int>(stations.rbegin(), stations.rend());
  return stations;
}

inline constexpr int kArizonaStations = 24;

/// The unknowns: station s's latitude, longitude, elevation are 3s, 3s+1, 3s+2; then the
/// parameters category by category (S1 1..n1, S2 1..n2, ...), as the adjustment numbers them.
struct ArizonaUnknowns {
  int size = 0;
  std::vector<std::vector<int>> observations;
  [[nodiscard]] UnknownGraph graph() const { return UnknownGraph(size, observations); }
};

inline ArizonaUnknowns arizona_unknowns(const SchemeCode& scheme, RowShape shape) {
  const Network network = table2_network();
  const Allocation allocation = allocate(scheme, network);
  std::array<int, kCategories> offset{};
  int size = 3 * kArizonaStations;
  for (int k = 0; k < kCategories; ++k) {
    offset[k] = size;
    size += allocation.count(k);
  }
  ArizonaUnknowns result;
  result.size = size;
  for (std::size_t leg = 0; leg < network.legs.size(); ++leg) {
    std::array<int, kCategories> parameter{};
    for (int k = 0; k < kCategories; ++k)
      parameter[k] =
          allocation.parameter(leg, k) ? offset[k] + *allocation.parameter(leg, k) - 1 : -1;
    const std::vector<int> stations = arizona_arm(network.legs[leg].direction);
    for (std::size_t r = 0; r + 1 < stations.size(); ++r) {
      const int i = stations[r];
      const int j = stations[r + 1];
      auto row = [&](std::vector<int> coordinates, std::initializer_list<int> categories) {
        for (const int k : categories)
          if (parameter[k] >= 0) coordinates.push_back(parameter[k]);
        result.observations.push_back(std::move(coordinates));
      };
      if (shape == RowShape::AllCoordinatesAllParameters) {
        row({3 * i, 3 * i + 1, 3 * i + 2, 3 * j, 3 * j + 1, 3 * j + 2},
            {0, 1, 2, 3, 4, 5, 6, 7, 8});
      } else {
        row({3 * i, 3 * i + 1, 3 * j, 3 * j + 1}, {0, 1, 2});
        row({3 * i, 3 * i + 1, 3 * j, 3 * j + 1}, {3, 4, 5});
        row({3 * i, 3 * i + 1, 3 * i + 2, 3 * j, 3 * j + 1, 3 * j + 2}, {6, 7, 8});
      }
    }
  }
  return result;
}

}  // namespace inertc::test
