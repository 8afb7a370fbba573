#pragma once
// Networks of the thesis built by hand for tests (Challstrom 1982, Table 2). Only what the
// allocation needs: legs with run, date and direction; no readings. Test support only.

#include "inertc/deck/network.hpp"

namespace inertc::test {

/// Adds a leg to `network` and to its run (created on first use, with the leg's date as day).
inline void add_leg(Network& network, int run, CivilDate date, Direction direction) {
  Leg leg;
  leg.number = static_cast<int>(network.legs.size()) + 1;
  leg.run = run;
  leg.date = date;
  leg.direction = direction;
  network.legs.push_back(leg);
  auto index = network.find_run(run);
  if (!index) {
    network.runs.push_back(Run{run, {}, date, north_south(direction)});
    index = network.runs.size() - 1;
  }
  network.runs[*index].legs.push_back(network.legs.size() - 1);
}

/// The network of the thesis' Table 2: run r is forward leg 2r-1 and reverse leg 2r; the E-W
/// runs (West - East - West) travel east then west, the N-S runs north then south.
inline Network table2_network() {
  const int days[18] = {19, 21, 21, 22, 22, 22, 24, 26, 27, 27, 27, 28, 28, 28, 29, 29, 29, 31};
  Network n;
  for (int r = 1; r <= 18; ++r) {
    const bool ns = (r >= 2 && r <= 8) || r == 18;
    const CivilDate date{1981, 3, days[r - 1]};
    add_leg(n, r, date, ns ? Direction::North : Direction::East);
    add_leg(n, r, date, ns ? Direction::South : Direction::West);
  }
  return n;
}

}  // namespace inertc::test
