// Cost of the accuracy analysis against the size of the network: the covariance work
// of section 9 (every line's 4x4 block from the selected inverse) should grow about linearly.
// Networks built in code: K east-west traverse lines of M stations about 5.6 km apart, tied by
// two north-south lines through their ends (a ladder), all zig-zagging, each line flown as a double
// run, every leg with its own nine parameters (scheme AAA), each east-west line's ends and midpoint
// held. Readings follow eq. 3.2 from the representative parameters (thesis §6.1.1) with 0.1 m
// noise.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "inertc/adjustment/accuracy.hpp"
#include "inertc/adjustment/adjustment.hpp"
#include "inertc/adjustment/correlations.hpp"
#include "inertc/deck/observation_model.hpp"
#include "inertc/program/program.hpp"
#include "inertc/simulator/simulator.hpp"
#include "inertc/solve/cofactors.hpp"

using namespace inertc;

namespace {

constexpr double kDegree = std::numbers::pi / 180.0;
constexpr int kStationsPerLine = 13;
constexpr double kHopSeconds = 300.0;

Station station_at(int ssn, int row, int column) {
  Station s;
  s.ssn = ssn;
  s.name = "GRID " + std::to_string(ssn);
  // Zig-zags, so that every leg changes both latitude and longitude: a line straight along a
  // parallel or a meridian leaves the parameters of the other coordinate undetermined.
  // Irregular, too: a regular zig-zag lets an alternating pattern of station shifts mimic a
  // change of S1 (or S4) in both legs of a run.
  s.latitude = (32.0 + 0.05 * row + 0.012 * std::sin(2.3 * column + 0.7 * row)) * kDegree;
  s.longitude = (-114.0 + 0.06 * column + 0.015 * std::sin(1.9 * row + 0.5 * column)) * kDegree;
  s.elevation = 300.0 + 10.0 * std::sin(row + column);
  s.elevation_decimals = 2;
  return s;
}

// One leg over the stations (indices into `stations`), readings by eq. 3.2 plus noise.
Leg fly(int number, int run, Direction direction, const std::vector<Station>& stations,
        const std::vector<std::size_t>& path, NormalSource& normal) {
  const SystemParameters& s = representative_parameters();
  Leg leg;
  leg.number = number;
  leg.run = run;
  leg.date = {1981, 3, 10};
  leg.direction = direction;
  const Station& first = stations[path.front()];
  Reading shown{ReadingKind::Update, first.ssn,       28800.0, 0.0, first.latitude,
                first.longitude,     first.elevation, "",      0,   {}};
  leg.readings.push_back(shown);
  double t = 0.0;
  for (std::size_t k = 1; k < path.size(); ++k) {
    const Station& a = stations[path[k - 1]];
    const Station& b = stations[path[k]];
    // Unequal hops, so that the time terms S3, S6, S9 are not collinear with the others.
    const double hop = kHopSeconds + 150.0 * static_cast<double>(k % 3);
    const CoordinateDifference d =
        challstrom_model().differences(s, {a.latitude, a.longitude, a.elevation, t},
                                       {b.latitude, b.longitude, b.elevation, t + hop});
    t += hop;
    shown.kind = k + 1 == path.size() ? ReadingKind::Update : ReadingKind::Mark;
    shown.ssn = b.ssn;
    shown.clock = 28800.0 + t;
    shown.time = t;
    shown.latitude += d.latitude + normal.next(0.1) / 6.37e6;
    shown.longitude += d.longitude + normal.next(0.1) / 5.4e6;
    shown.elevation += d.elevation + normal.next(0.1);
    leg.readings.push_back(shown);
  }
  return leg;
}

void double_run(Deck& deck, int run, bool north_south, const std::vector<std::size_t>& path,
                NormalSource& normal) {
  std::vector<std::size_t> back(path.rbegin(), path.rend());
  const int number = static_cast<int>(deck.network.legs.size()) + 1;
  deck.network.legs.push_back(fly(number, run, north_south ? Direction::North : Direction::East,
                                  deck.network.stations, path, normal));
  deck.network.legs.push_back(fly(number + 1, run, north_south ? Direction::South : Direction::West,
                                  deck.network.stations, back, normal));
  Run r;
  r.number = run;
  r.day = {1981, 3, 10};
  r.north_south = north_south;
  r.legs = {deck.network.legs.size() - 2, deck.network.legs.size() - 1};
  deck.network.runs.push_back(r);
}

Deck ladder(int lines) {
  Deck deck;
  deck.title = "LADDER " + std::to_string(lines);
  const int m = kStationsPerLine;
  for (int k = 0; k < lines; ++k)
    for (int j = 0; j < m; ++j) deck.network.stations.push_back(station_at(1 + k * m + j, k, j));
  NormalSource normal(1981);
  int run = 0;
  for (int k = 0; k < lines; ++k) {
    std::vector<std::size_t> path;
    for (int j = 0; j < m; ++j) path.push_back(static_cast<std::size_t>(k * m + j));
    double_run(deck, ++run, false, path, normal);
    for (int j : {0, m / 2, m - 1}) deck.network.held.push_back({1 + k * m + j, {}, {}, 0.01, 0});
  }
  for (int end : {0, m - 1}) {
    std::vector<std::size_t> path;
    for (int k = 0; k < lines; ++k) path.push_back(static_cast<std::size_t>(k * m + end));
    if (path.size() > 1) double_run(deck, ++run, true, path, normal);
  }
  deck.scheme = *SchemeCode::parse("AAA");
  deck.allocation = allocate(deck.scheme, deck.network);
  return deck;
}

template <typename F>
double best_seconds(int repeats, F&& work) {
  double best = 1e300;
  for (int r = 0; r < repeats; ++r) {
    const auto start = std::chrono::steady_clock::now();
    work();
    const std::chrono::duration<double> took = std::chrono::steady_clock::now() - start;
    best = std::min(best, took.count());
  }
  return best;
}

}  // namespace

int main() {
  inertc::configure_process();  // as inertc itself runs (program.hpp)
  std::printf("# accuracy analysis cost on ladder networks (%d stations per east-west line)\n",
              kStationsPerLine);
  std::printf("%6s %8s %8s %9s %6s %7s %10s %10s %12s %10s %12s %7s %10s\n", "lines", "stations",
              "unknowns", "nnz(L)", "lines", "solved", "adjust s", "sec9 ms", "us per line",
              "corr ms", "us per leg", "solved", "us/column");
  int failures = 0;
  for (const int lines : {4, 8, 16, 32, 64, 128}) {
    const Deck deck = ladder(lines);
    AdjustmentResult result;
    const double adjust_s = best_seconds(1, [&] { result = adjust(deck); });
    if (!result.converged) ++failures;
    AccuracyAnalysis analysis;
    const double sec9 = best_seconds(5, [&] { analysis = analyse_accuracy(deck, result); });
    ParameterCorrelations correlations;
    const double corr = best_seconds(
        3, [&] { correlations = parameter_correlations(deck, result, 0); });  // per leg
    // The fallback for entries off the pattern: one column of Q, O(nnz(L)) each.
    const double column = best_seconds(5, [&] {
      volatile double sink = result.cofactors.column(result.unknown_count() - 1)[0];
      (void)sink;
    });
    const auto n_lines = static_cast<double>(analysis.lines.size());
    const auto n_legs = static_cast<double>(deck.network.legs.size());
    std::printf("%6d %8zu %8d %9ld %6zu %7d %10.3f %10.3f %12.2f %10.3f %12.2f %7d %10.1f\n", lines,
                deck.network.stations.size(), result.unknown_count(),
                result.ordering_report.factor_nonzeros, analysis.lines.size(),
                analysis.columns_solved, adjust_s, 1e3 * sec9, 1e6 * sec9 / n_lines, 1e3 * corr,
                1e6 * corr / n_legs, correlations.columns_solved, 1e6 * column);
  }
  return failures == 0 ? 0 : 1;
}
