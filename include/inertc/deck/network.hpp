#pragma once
/// \file network.hpp
/// The survey as the deck describes it, in the thesis' terms (Challstrom 1982, §2.3, §4.2):
/// stations with preliminary coordinates, held stations, and legs of UPDATE/MARK readings
/// grouped into double-run traverses (runs).
///
/// Units at this interface: latitude and longitude in radians (longitude positive east),
/// elevations and standard errors in metres, times in seconds.

#include <map>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

namespace inertc {

/// A calendar date as written in `*LG*` columns 19-26 (YYYYMMDD).
struct CivilDate {
  int year = 0;
  int month = 0;
  int day = 0;

  /// Days since 1970-01-01 (proleptic Gregorian), so that dates can be subtracted.
  [[nodiscard]] long days_since_epoch() const;
  [[nodiscard]] int yyyymmdd() const { return year * 10000 + month * 100 + day; }
  /// True for a real calendar date (month 1-12, day within the month).
  [[nodiscard]] bool valid() const;
  friend auto operator<=>(const CivilDate&, const CivilDate&) = default;
};

/// A station: an `*80*` record (a point of known, preliminary coordinates), or a new point that
/// appears only in `*MK*` records and is positioned from its first inertial reading.
struct Station {
  int ssn = 0;             ///< station serial number, 1-9999
  std::string name;        ///< `*80*` columns 15-44, trailing blanks removed; empty for new points
  double latitude = 0.0;   ///< preliminary latitude, radians
  double longitude = 0.0;  ///< preliminary longitude, radians, positive east
  double elevation = 0.0;  ///< preliminary elevation, metres
  int elevation_decimals = 0;  ///< digits after the elevation's decimal point on the card
  std::string state_code;      ///< `*80*` columns 77-78 (kept for the writer, not used)
  std::string order_type;      ///< `*80*` columns 79-80, NGS's order and type (kept, not used)
  /// Which layout the card's elevation was in (card_layout.hpp); NgsCurrent until its `*86*`.
  enum class ElevationSource { Inertc, Ngs1987, NgsCurrent, Ngs86 };
  ElevationSource elevation_source = ElevationSource::Inertc;
  bool known = true;     ///< false for a new point (no `*80*` record)
  int line = 0;          ///< deck line of the `*80*` record (or of the first `*MK*`)
  std::string sequence;  ///< that card's sequence number (columns 1-6, blanks removed)

  /// Default standard error of a held elevation from the number of decimals on the card,
  /// as Table 1 of the thesis does: none 1.0 m, one 0.1 m, two or more 0.01 m.
  [[nodiscard]] double elevation_precision() const;
};

/// A held (constrained) station, `*FX*`: direct observations of its coordinates (§4.3.3).
/// A blank field on the card is kept as "not given" so that the writer can reproduce it; the
/// effective standard errors come from the accessors.
struct HeldStation {
  int ssn = 0;
  std::optional<double> sd_latitude;   ///< metres; blank on the card: 0.001 m
  std::optional<double> sd_longitude;  ///< metres; blank on the card: 0.001 m
  std::optional<double> sd_elevation;  ///< metres; blank: by the station's elevation precision
  int line = 0;

  [[nodiscard]] double latitude_sd() const { return sd_latitude.value_or(0.001); }
  [[nodiscard]] double longitude_sd() const { return sd_longitude.value_or(0.001); }
  [[nodiscard]] double elevation_sd(const Station& station) const {
    return sd_elevation.value_or(station.elevation_precision());
  }
};

/// UPDATE (`*UP*`: the system set to, or read at, a point of known coordinates) or MARK (`*MK*`).
enum class ReadingKind { Update, Mark };

/// One inertial reading: the position the system showed at a station, and when.
struct Reading {
  ReadingKind kind = ReadingKind::Mark;
  int ssn = 0;
  double clock = 0.0;      ///< time of day on the card, seconds after midnight (0 <= clock < 86400)
  double time = 0.0;       ///< seconds since the leg's first reading, midnight rule applied
  double latitude = 0.0;   ///< shown latitude, radians
  double longitude = 0.0;  ///< shown longitude, radians, positive east
  double elevation = 0.0;  ///< shown elevation, metres
  std::string remark;      ///< columns 58-80, trailing blanks removed
  int line = 0;
  std::string sequence;  ///< columns 1-6, blanks removed (quoted in messages)
  /// false for a planned reading, whose coordinate fields are blank (inertc --plan only):
  /// latitude, longitude and elevation are then 0 and mean nothing.
  bool has_coordinates = true;
};

/// Direction of travel of a leg (`*LG*` column 27).
enum class Direction { North, South, East, West };

/// 'N', 'S', 'E' or 'W'.
[[nodiscard]] char direction_letter(Direction d);
/// True for North and South.
[[nodiscard]] inline bool north_south(Direction d) {
  return d == Direction::North || d == Direction::South;
}

/// A leg: one single-run traverse, forward or reverse, from an UPDATE through MARKs
/// (and possibly a closing UPDATE). Its observations are the coordinate differences between
/// consecutive readings.
struct Leg {
  int number = 0;  ///< unique in the deck
  int run = 0;     ///< the double-run traverse it belongs to
  CivilDate date;  ///< date of the leg's first point
  Direction direction = Direction::North;
  std::string remark;  ///< columns 28-80, trailing blanks removed
  std::vector<Reading> readings;
  int line = 0;

  /// Seconds since 1970-01-01 00:00 of the leg's first reading (for T0=RUN).
  [[nodiscard]] double start_epoch() const;
};

/// A run: a double-run traverse, the legs that share one run number (forward then reverse).
struct Run {
  int number = 0;
  std::vector<std::size_t> legs;  ///< indices into Network::legs, in deck order
  CivilDate day;                  ///< date of the run's first leg: "the day" of schemes C and D
  bool north_south = false;       ///< travel axis shared by all its legs
};

/// The whole survey: stations (known first, in deck order, then new points in order of first
/// appearance), held stations, legs in deck order, and runs in order of first appearance.
struct Network {
  std::vector<Station> stations;
  std::vector<HeldStation> held;
  std::vector<Leg> legs;
  std::vector<Run> runs;

  /// Index into `stations` of the first station with this SSN, if any. A linear search: a pass
  /// over the readings takes a StationIndex instead.
  [[nodiscard]] std::optional<std::size_t> find_station(int ssn) const;
  /// Index into `runs` of the run with this number, if any.
  [[nodiscard]] std::optional<std::size_t> find_run(int number) const;

  [[nodiscard]] std::size_t known_station_count() const;
  [[nodiscard]] std::size_t new_station_count() const;
  /// Distinct run days (schemes D).
  [[nodiscard]] std::size_t day_count() const;
  /// Distinct (run day, direction) pairs (scheme C).
  [[nodiscard]] std::size_t direction_day_count() const;
  /// Distinct directions of travel (scheme E).
  [[nodiscard]] std::size_t direction_count() const;
  /// The run a leg belongs to.
  [[nodiscard]] const Run& run_of(const Leg& leg) const;
};

/// SSN -> index into Network::stations (the first station of an SSN, as find_station()), made
/// once for the lookups of a pass over the readings: find_station() per reading would make the
/// pass quadratic in the network (a 316 x 316 grid's deck checks took 12.6 s of it). It holds
/// indices only, so it stays right while the stations it was made from are not changed.
class StationIndex {
 public:
  explicit StationIndex(const Network& network);
  [[nodiscard]] std::optional<std::size_t> find(int ssn) const;

 private:
  std::unordered_map<int, std::size_t> by_ssn_;
};

/// Where leg `leg` (index into Network::legs) stands in its run (Run::legs: the legs of a double
/// run, forward then reverse): its position, 0 for the forward leg, and the run's legs.
struct PlaceInRun {
  std::size_t position = 0;
  std::size_t legs = 0;
};
[[nodiscard]] PlaceInRun place_in_run(const Network& network, std::size_t leg);

/// Whether leg `leg` is the forward (first) or a reverse (later) leg of its run.
[[nodiscard]] bool is_forward_leg(const Network& network, std::size_t leg);

/// The parts of the network that the legs connect: for every station (Network::stations
/// order) the index of one station of its part, the same for all stations of a part.
[[nodiscard]] std::vector<std::size_t> connected_parts(const Network& network);

}  // namespace inertc
