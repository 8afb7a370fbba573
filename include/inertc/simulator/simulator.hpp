#pragma once
/// \file simulator.hpp
/// Simulated inertial surveys (`inertc-sim`): a course (stations, traverse lines, runs and their
/// dates), a truth (station coordinates and system parameters S1..S9 drawn from a seed), and the
/// readings an inertial system would show, by eq. 3.2 of Challstrom (1982) plus Gaussian noise.
///
/// Units: radians (longitude positive east), metres, seconds, as everywhere in inertc.

#include <array>
#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "inertc/deck/allocation.hpp"
#include "inertc/deck/deck.hpp"
#include "inertc/deck/ellipsoid.hpp"
#include "inertc/deck/network.hpp"
#include "inertc/deck/observation_model.hpp"
#include "inertc/simulator/error_model.hpp"

namespace inertc {

/// A straight traverse line of the course, its stations in order away from the junction.
struct TraverseLine {
  std::vector<int> stations;             ///< SSNs, the junction first, the far end last
  Direction outbound = Direction::East;  ///< direction of travel away from the junction
  int midpoint = 0;  ///< the station held as the line's midpoint in a free adjustment (§4.3.2)
};

/// One planned double-run traverse: forward out along a line, reverse back (§4.2, Table 2).
struct PlannedRun {
  CivilDate date;
  std::size_t line = 0;  ///< index into Course::lines
};

/// A test course: published control, its traverse lines and the runs flown over it.
struct Course {
  std::string name;   ///< "arizona"
  std::string title;  ///< `*AA*` title, without the held/seed suffix
  Ellipsoid ellipsoid = Ellipsoid::grs80();
  bool ellipsoid_on_deck = false;  ///< write a `*13*` record
  std::vector<Station> stations;   ///< published (`*80*`) coordinates
  std::vector<TraverseLine> lines;
  std::vector<PlannedRun> runs;
  /// Legs (1-based numbers) that get a repeat mark, and which intermediate mark of the leg
  /// (1-based, in travel order) is marked a second time.
  std::vector<std::pair<int, int>> repeat_marks;
};

/// The thesis' test course in south-western Arizona (§4.2, Tables 1 and 2), NAD 27.
[[nodiscard]] Course arizona_course();
/// A large synthetic course for measuring the orderings (data/README.md): a square grid of
/// `lines` x `lines` stations 4 km apart, south-west corner at 33 N 112 W (GRS 80), station
/// (row r, column c), both 0-based from the south-west, numbered SSN 100 (r + 1) + c + 1.
/// Every grid row is an east-west traverse line flown from its west end, every grid column a
/// north-south line flown from its south end, so crossing lines share their crossing station;
/// each line is one double run on a day of its own (rows first, then columns), from
/// 1982-04-01 on; no repeat marks. The midpoint of a line is its station (lines / 2).
/// Throws std::invalid_argument unless 2 <= lines <= 99 (SSNs have four digits).
/// The most traverse lines each way of grid_course(): 10^6 stations, in the wide numbering.
inline constexpr int kMostGridLines = 1000;
[[nodiscard]] Course grid_course(int lines);
/// The course of that name ("arizona", or "grid" with `grid_lines` lines each way); throws
/// std::invalid_argument for an unknown name.
[[nodiscard]] Course course_by_name(const std::string& name, int grid_lines = 40);
/// The names `course_by_name` knows.
[[nodiscard]] std::vector<std::string> course_names();

/// Timing of the field work (the helicopter-borne system of §4.2).
struct FieldTiming {
  double speed = 100.0 / 3.6;       ///< helicopter ground speed, m/s (100 km/h)
  double zupt_interval = 240.0;     ///< flying time between zero-velocity stops, s
  double zupt_duration = 30.0;      ///< one zero-velocity stop, s
  double mark_reading = 90.0;       ///< from landing on a mark to its reading, s
  double mark_stop = 180.0;         ///< from landing on a mark to take-off, s
  double repeat_gap = 120.0;        ///< from a mark reading to its repeat (after a further ZUPT), s
  double update_departure = 60.0;   ///< from the starting UPDATE reading to take-off, s
  double arrival_reading = 30.0;    ///< from landing at the far end to the closing UPDATE, s
  double turnaround = 300.0;        ///< closing UPDATE to the reverse leg's starting UPDATE, s
  double run_gap = 1200.0;          ///< end of a run to the start of the next on the same day, s
  double day_start = 8.0 * 3600.0;  ///< first UPDATE of the day, seconds after midnight
};

enum class HeldMode {
  Free,  ///< the junction, each line's far end and midpoint (§4.3.2)
  All,   ///< every published station (calibration, §5.2)
};

struct SimulationOptions {
  std::string course = "arizona";
  int grid_lines = 40;  ///< lines each way of the "grid" course
  SchemeCode truth_scheme = *SchemeCode::parse("DCA");
  std::string truth_scheme_text = "DCA";
  double noise = 0.1;  ///< standard deviation of each coordinate-difference component, metres
  /// Standard deviations of the latitude, longitude and elevation differences, metres, when
  /// they differ; none: `noise` for all three. The random stream is the same either way.
  std::optional<std::array<double, 3>> component_noise;
  std::uint64_t seed = 1;
  HeldMode held = HeldMode::Free;
  /// Draw the true coordinates off the published ones by their standard errors (the default).
  /// false: the truth is the published coordinates, for checks that need an adjustment to
  /// reproduce them exactly. The deviates are drawn either way, so the rest of the random
  /// stream (parameters, noise) is the same.
  bool disturb_control = true;
  std::optional<std::string> deck_scheme;  ///< written as `*AS*`
  std::vector<std::string> study;          ///< written as `*ST*` tokens
  FieldTiming timing;
  /// Where the course is flown: none, where it is; else the latitude and longitude (radians)
  /// its first station is moved to, every other station at the same metres north and east of
  /// it as at home (M and N cos(phi) at the first station, there and here), so that a course
  /// keeps its size and shape at any latitude (tests near the poles and across 180 degrees).
  std::optional<std::array<double, 2>> origin;
  /// The errors beyond eq. 3.2 and `noise` (error_model.hpp); `ideal`: none.
  ErrorModel errors;
  /// The model the readings follow: the same object the adjustment linearises (the deck's
  /// MODEL=, here always the default).
  const ObservationModel* model = &challstrom_model();
};

/// A blunder planted in a reading (blunder_planting.hpp).
struct PlantedBlunder {
  int leg = 0;      ///< Leg::number
  int reading = 0;  ///< 1-based position in the leg (1: the starting `*UP*`)
  int ssn = 0;
  std::array<double, 3> metres{};  ///< added to the shown latitude, longitude, elevation: N, E, U
  double mdb_multiple = 0.0;       ///< the size in MDBs of the reading when so planted, else 0
  int line = 0;                    ///< deck line of the card as written (0 until known)
};

/// A reading written with another station's number than the one it was made at.
struct PlantedWrongStation {
  int leg = 0;
  int reading = 0;  ///< 1-based
  int true_ssn = 0;
  int written_ssn = 0;
  int line = 0;
};

/// One true system parameter.
struct TrueParameter {
  int category = 0;       ///< 0..8 for S1..S9
  int number = 0;         ///< 1-based within the category
  double value = 0;       ///< units of eq. 3.2
  std::vector<int> legs;  ///< numbers of the legs that use it
};

/// What the simulation drew: the truth an adjustment of the deck should recover.
struct Truth {
  std::string course;
  std::uint64_t seed = 0;
  std::string scheme;  ///< the truth scheme's code
  double noise = 0;
  std::optional<std::array<double, 3>> component_noise;  ///< when given
  std::vector<TrueParameter> parameters;
  std::vector<PlantedBlunder> blunders;
  std::vector<PlantedWrongStation> wrong_stations;
  std::vector<Station> stations;  ///< true coordinates
  ErrorModel error_model;         ///< the model the errors were drawn from
  ErrorRealisation errors;        ///< what it drew (empty for `ideal`)
};

struct Simulation {
  Deck deck;
  Truth truth;
};

/// The thesis' representative values of S1..S9 (§6.1.1), centres of the drawn parameters.
[[nodiscard]] const SystemParameters& representative_parameters();
/// Standard deviations of the drawn parameters: the sigma-hat printed beside them in §6.1.1.
[[nodiscard]] const SystemParameters& parameter_spreads();

/// Normal deviates by Box–Muller from std::mt19937_64, so that a seed gives the same numbers
/// with every standard library (std::normal_distribution's algorithm is unspecified).
class NormalSource {
 public:
  explicit NormalSource(std::uint64_t seed) : engine_(seed) {}
  /// A standard normal deviate.
  double next();
  double next(double sd) { return sd * next(); }

 private:
  double uniform_open();
  std::mt19937_64 engine_;
  std::optional<double> spare_;
};

/// Simulates a survey. The random stream is used in a fixed order: true station coordinates
/// (stations in order; latitude, longitude, elevation), then parameters (category, number),
/// then the noise of each coordinate difference (legs, readings; latitude, longitude,
/// elevation). Throws std::invalid_argument for an unknown course.
[[nodiscard]] Simulation simulate(const SimulationOptions& options);

/// The truth as JSON text (two-space indentation, keys in a fixed order, newline at the end).
[[nodiscard]] std::string truth_json(const Truth& truth);

}  // namespace inertc
