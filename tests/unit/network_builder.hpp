#pragma once
// Builds Decks in code for the adjustment tests: stations, legs of readings generated from a
// known truth with eq. 3.2, held stations and a hand-made allocation.

#include <array>
#include <optional>
#include <random>
#include <vector>

#include "inertc/deck/deck.hpp"
#include "inertc/deck/observation_model.hpp"

namespace inertc::test {

inline Station make_station(int ssn, double lat, double lon, double h, bool known = true) {
  Station s;
  s.ssn = ssn;
  s.name = known ? "STATION " + std::to_string(ssn) : "";
  s.latitude = lat;
  s.longitude = lon;
  s.elevation = h;
  s.elevation_decimals = 2;
  s.known = known;
  return s;
}

inline HeldStation make_held(int ssn, double sd_elevation = 0.01) {
  HeldStation h;
  h.ssn = ssn;
  h.sd_elevation = sd_elevation;
  return h;
}

inline Reading make_reading(ReadingKind kind, int ssn, double time, double lat, double lon,
                            double h) {
  Reading r;
  r.kind = kind;
  r.ssn = ssn;
  r.clock = 36000.0 + time;
  r.time = time;
  r.latitude = lat;
  r.longitude = lon;
  r.elevation = h;
  return r;
}

/// Gathers the runs of the legs (in order of first appearance), as the reader does.
inline void build_runs(Network& network) {
  network.runs.clear();
  for (std::size_t i = 0; i < network.legs.size(); ++i) {
    const Leg& leg = network.legs[i];
    auto run = network.find_run(leg.run);
    if (!run) {
      Run r;
      r.number = leg.run;
      r.day = leg.date;
      r.north_south = north_south(leg.direction);
      network.runs.push_back(r);
      run = network.runs.size() - 1;
    }
    network.runs[*run].legs.push_back(i);
  }
}

/// Every leg its own set of the categories marked true (scheme A for those, '-' for the rest).
inline Allocation per_leg_allocation(std::size_t legs, const std::array<bool, 9>& on) {
  std::vector<std::array<std::optional<int>, kCategories>> table(legs);
  std::array<int, kCategories> counts{};
  for (std::size_t l = 0; l < legs; ++l)
    for (int c = 0; c < kCategories; ++c)
      if (on[c]) table[l][c] = ++counts[c];
  return Allocation(table, counts);
}

inline constexpr std::array<bool, 9> kAllOn{true, true, true, true, true, true, true, true, true};
inline constexpr std::array<bool, 9> kAllOff{};

/// A station of the simulated course: its truth.
struct TruePoint {
  int ssn;
  double lat, lon, h;
};

/// A leg through `points` (station indices into `truth`) at the given times (seconds from the
/// leg's first reading), read by a system with parameters `s`: the first reading is the
/// update (the truth), every next reading adds the eq. 3.2 difference plus noise (metres,
/// converted with a fixed radius so that the noise is exact in the model's terms).
inline Leg simulate_leg(int number, int run, Direction direction,
                        const std::vector<TruePoint>& truth, const std::vector<int>& points,
                        const std::vector<double>& times, const SystemParameters& s,
                        double noise_sd, std::mt19937& rng) {
  std::normal_distribution<double> noise(0.0, noise_sd);
  Leg leg;
  leg.number = number;
  leg.run = run;
  leg.date = {1981, 3, 10};
  leg.direction = direction;
  const TruePoint& first = truth[points.front()];
  double lat = first.lat, lon = first.lon, h = first.h;
  leg.readings.push_back(make_reading(ReadingKind::Update, first.ssn, times[0], lat, lon, h));
  for (std::size_t k = 1; k < points.size(); ++k) {
    const TruePoint& a = truth[points[k - 1]];
    const TruePoint& b = truth[points[k]];
    const CoordinateDifference d = challstrom_model().differences(
        s, {a.lat, a.lon, a.h, times[k - 1]}, {b.lat, b.lon, b.h, times[k]});
    lat += d.latitude + noise(rng) / 6.37e6;
    lon += d.longitude + noise(rng) / 6.37e6;
    h += d.elevation + noise(rng);
    leg.readings.push_back(
        make_reading(k + 1 == points.size() ? ReadingKind::Update : ReadingKind::Mark, b.ssn,
                     times[k], lat, lon, h));
  }
  return leg;
}

}  // namespace inertc::test
