#pragma once
/// \file error_model.hpp
/// The errors of a simulated inertial survey that eq. 3.2 does not model: what a real
/// inertial system of the 1981 kind (a Litton auto-surveyor carried by helicopter, §2 and §4.2
/// of Challstrom 1982) adds to the differences it shows between readings. The simulator adds
/// them to eq. 3.2 and white noise; `ideal` adds none, so that an adjustment recovers the truth
/// exactly in distribution.
///
/// Each process has a physical reason (said beside it) and SI units: metres, seconds, and the
/// units of S1..S9 (observation_model.hpp). Every random number they use comes from a stream of its
/// own (seeded from the deck's seed), so the deck's other numbers are the same whatever the model.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "inertc/deck/observation_model.hpp"

namespace inertc {

/// The magnitudes of the processes; zero switches a process off.
struct ErrorModel {
  std::string name = "ideal";  ///< the preset it started from: "ideal", "thesis"

  /// Position random walk between readings, horizontal and vertical, m/√s: the integrated
  /// velocity and attitude random walk that each zero-velocity update stops growing but does
  /// not undo, so the error of a difference grows with the time between its readings
  /// (sd = q √Δt), not only as t² over the leg.
  double random_walk_horizontal = 0.0;
  double random_walk_vertical = 0.0;

  /// Reading error correlated between consecutive readings of a leg (first-order
  /// Gauss–Markov, correlation `reading_correlation` between neighbours), north, east, up, m:
  /// the slowly varying part of the platform's error that a reading shows and the next one
  /// still partly shows. A difference carries the change of this error between its readings.
  std::array<double, 3> reading_noise{};
  double reading_correlation = 0.0;

  /// How much the system parameters vary around the value the truth scheme allocates, in
  /// multiples of the §6.1.1 spreads (simulator.hpp, parameter_spreads), for groups 1-3
  /// (S1 S4 | S2 S5 S7 S8 | S3 S6 S9). `heading_variation`: one deviate per day and cardinal
  /// direction (an accelerometer scale or platform misalignment error that depends on the
  /// heading flown: the forward and the reverse leg of a run see different values);
  /// `run_variation`: one per run (the system is re-levelled between runs); `leg_variation`:
  /// one per leg (the residual change of the platform between two legs).
  std::array<double, 3> heading_variation{};
  /// The spread of the truth scheme's own values (simulator.hpp, true parameters), as a
  /// multiple of the §6.1.1 spreads: those are the scatter of the thesis' estimates, which
  /// holds the heading variation and estimation noise as well as the change from day to day.
  double truth_spread = 1.0;
  std::array<double, 3> run_variation{};
  std::array<double, 3> leg_variation{};

  /// A smooth error that depends on position alone, the same for every leg that passes a
  /// place: deflections of the vertical and gravity anomalies that the system's gravity model
  /// does not know (§2). Horizontal (north, east) and vertical amplitude, m, and the
  /// wavelength of the field, m. A reading at a place shows field(place) − field(start).
  double field_horizontal = 0.0;
  double field_vertical = 0.0;
  double field_wavelength = 30000.0;

  /// Variation of the field work's timing: each interval between two readings of a leg is
  /// multiplied by exp(σ z), z standard normal (winds aloft, waiting for the mark's crew, a
  /// longer zero-velocity stop). Not an error of the system, but what makes the t² of eq. 3.2
  /// differ from a multiple of the distance flown, as it did in 1981; unitless.
  double timing_variation = 0.0;
};

/// No error beyond eq. 3.2 and the white noise of `--noise`.
[[nodiscard]] ErrorModel ideal_errors();
/// The model calibrated so that the Arizona course (with `--truth-scheme DDD`) reproduces the
/// pattern of the thesis' Appendices 1-2 and Table 3; tests/bench/thesis_calibration.py checks
/// it for any seed.
[[nodiscard]] ErrorModel thesis_errors();
/// The preset of that name ("ideal", "thesis"); throws std::invalid_argument otherwise.
[[nodiscard]] ErrorModel error_model_by_name(const std::string& name);
/// The names `error_model_by_name` knows.
[[nodiscard]] std::vector<std::string> error_model_names();
/// Sets one magnitude of `model` by its name in the truth file's `errors` (for example
/// `random_walk_horizontal`, `reading_noise_north`, `heading_variation_2`, `field_wavelength`);
/// the model keeps its preset's name (a command line names the preset and what it changed). Throws
/// std::invalid_argument for an unknown key or a negative value (a correlation outside [0, 1)).
void set_error_magnitude(ErrorModel& model, const std::string& key, double value);
/// The magnitude of that key; throws std::invalid_argument for an unknown key.
[[nodiscard]] double error_magnitude(const ErrorModel& model, const std::string& key);
/// The keys `set_error_magnitude` knows, in a fixed order.
[[nodiscard]] std::vector<std::string> error_magnitude_keys();

/// One plane wave of the position-dependent field: amplitude × cos(k·x + phase).
struct FieldWave {
  double k_north = 0.0;    ///< rad/m
  double k_east = 0.0;     ///< rad/m
  double phase = 0.0;      ///< rad
  double amplitude = 0.0;  ///< m
};

/// The smooth position-dependent error of one survey: a sum of plane waves per component
/// (north, east, up), in local metres from a reference point of the course.
struct PositionField {
  double origin_latitude = 0.0;   ///< rad
  double origin_longitude = 0.0;  ///< rad
  double metres_per_radian_north = 0.0;
  double metres_per_radian_east = 0.0;
  std::array<std::vector<FieldWave>, 3> waves;

  /// The field at a position, north, east, up, m.
  [[nodiscard]] std::array<double, 3> at(double latitude, double longitude) const;
};

}  // namespace inertc

namespace inertc {

class NormalSource;
struct Network;
class Ellipsoid;

/// What the error model drew for one simulated survey, recorded in the truth file.
struct ErrorRealisation {
  PositionField field;
  /// Per leg (in deck order): the deviation of its S1..S9 from the truth scheme's values.
  std::vector<SystemParameters> leg_offsets;
  /// Per leg, per coordinate difference: the error added to it, north, east, up, m.
  std::vector<std::vector<std::array<double, 3>>> difference_errors;
};

/// Draws the errors of `model` for a survey whose legs are `network.legs` (dates, directions,
/// runs) and whose readings were taken at `positions[leg][reading]` (true positions, time
/// since the leg's first reading). `spreads` scales the parameter variations (S1..S9 units).
[[nodiscard]] ErrorRealisation realise_errors(
    const ErrorModel& model, const Network& network,
    const std::vector<std::vector<TimedPosition>>& positions, const Ellipsoid& ellipsoid,
    const SystemParameters& spreads, NormalSource& normal);

}  // namespace inertc
