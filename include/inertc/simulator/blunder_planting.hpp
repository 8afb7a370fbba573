#pragma once
/// \file blunder_planting.hpp
/// What `inertc-sim` plants for the quality-control tests to find: blunders in chosen or
/// random readings, in metres or in multiples of the reading's minimal detectable blunder
/// (reading_tests.hpp; the MDB of the deck's own allocation, from an adjustment of the clean
/// deck), and readings written with a wrong station number. Everything planted is recorded in
/// the simulation's truth.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "inertc/simulator/simulator.hpp"

namespace inertc {

/// A blunder to plant.
struct BlunderRequest {
  std::optional<int> leg;      ///< Leg::number; none: a reading drawn at random
  std::optional<int> reading;  ///< 1-based in the leg; with `leg`
  /// Metres north, east, up; or, with `mdb_multiple` > 0, that many MDBs of the reading along
  /// its least detectable direction (the MDB's own direction), or along `direction` if given.
  std::array<double, 3> metres{};
  double mdb_multiple = 0.0;
  std::optional<std::array<double, 3>> direction;
};

/// A wrong station number to write on one reading.
struct WrongStationRequest {
  int leg = 0;      ///< Leg::number
  int reading = 0;  ///< 1-based
  int ssn = 0;      ///< the number written instead
};

/// The largest blunder component a request takes, metres (10 km: a reading still fits its
/// deck columns), and the largest multiple of the MDB.
inline constexpr double kLargestBlunderMetres = 1e4;
inline constexpr double kLargestBlunderMdbMultiple = 1e3;

/// Parses "LEG:READING:N,E,U" (metres, each within +-kLargestBlunderMetres),
/// "LEG:READING:KMDB" (K multiples of the MDB, 0 < K <= kLargestBlunderMdbMultiple),
/// "random:N,E,U" or "random:KMDB"; throws std::invalid_argument with what was expected (NaN
/// and infinities are not numbers here).
[[nodiscard]] BlunderRequest parse_blunder_request(const std::string& text);
/// Parses "LEG:READING:SSN".
[[nodiscard]] WrongStationRequest parse_wrong_station_request(const std::string& text);

/// Plants the blunders (random readings drawn, with `seed`, among the testable readings of
/// the clean deck, each at most once) and then the wrong station numbers into
/// `simulation.deck`, recording each in `simulation.truth`. Throws std::invalid_argument for a
/// leg or reading the deck lacks, or an MDB multiple for an untestable reading.
void plant(Simulation& simulation, const std::vector<BlunderRequest>& blunders,
           const std::vector<WrongStationRequest>& wrong_stations, std::uint64_t seed);

/// Fills the deck lines of the planted items from the deck as read back from its text.
void record_deck_lines(Truth& truth, const Deck& read_back);

}  // namespace inertc
