#include "inertc/simulator/simulator.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>
#include <stdexcept>

#include "inertc/deck/angle.hpp"
#include "inertc/deck/deck_writer.hpp"

namespace inertc {
namespace {

constexpr double kRadiansPerUnit = std::numbers::pi / 180.0 / 3600.0 / 1e5;  // 1e-5 arc-second

/// A Table 1 entry as printed: degrees, minutes, seconds in units of 1e-5", elevation digits.
struct PublishedStation {
  const char* name;
  int ssn;
  int lat_deg, lat_min;
  long long lat_sec5;
  int lon_deg, lon_min;
  long long lon_sec5;
  double elevation;
  int elevation_decimals;
};

// Table 1 of the thesis (Adjusted Coordinates - Conventional Observations), North latitude and
// West longitude, elevations with the precision printed there.
constexpr PublishedStation kArizonaStations[] = {
    {"LANG 1960 RM 4", 1001, 32, 40, 739636, 114, 24, 2994778, 104., 0},
    {"BEACON 2 1971 AZ MK 2", 1002, 32, 40, 4273378, 114, 18, 3019185, 95.1, 1},
    {"OVERPASS 1934", 1003, 32, 40, 924811, 114, 15, 5209266, 88.43, 2},
    {"ADONDE 1934", 1004, 32, 39, 2893223, 114, 11, 2928629, 84.3, 1},
    {"PASSO 1960 RM 2", 1005, 32, 40, 1977996, 114, 6, 5891308, 87.9, 1},
    {"NAVI 1960", 1006, 32, 40, 4851619, 114, 3, 321521, 102.62, 2},
    {"GAEL 1934 RM 5", 1007, 32, 41, 4657782, 113, 57, 1862695, 106., 0},
    {"COLFRED USGS 2 1971", 1008, 32, 42, 2271959, 113, 53, 3341455, 99.9, 1},
    {"PEMB 1960", 1009, 32, 42, 4046306, 113, 51, 2524326, 103.49, 2},
    {"OWL 1934 RM 4", 1010, 32, 43, 670717, 113, 48, 1069975, 130., 0},
    {"AWK 1960 RM 4", 1011, 32, 43, 4128930, 113, 45, 2624630, 166., 0},
    {"KIM 1960 RM 3", 1012, 32, 44, 1800110, 113, 41, 4609492, 117., 0},
    {"STOVAL RM 5 RM A 1971", 1013, 32, 45, 2759854, 113, 38, 1983475, 117.48, 2},
    {"QUARRY", 2002, 32, 44, 3891312, 114, 25, 1365760, 76.7, 1},
    {"BENCH MARK USBR 1934 RM 4", 2003, 32, 48, 3930649, 114, 22, 3354397, 86., 0},
    {"COUNTRY WELL RM 2 RESET", 2004, 32, 51, 3124118, 114, 21, 3234947, 116., 0},
    {"TT 6 USE 1956", 2005, 32, 55, 2080390, 114, 18, 4969741, 208.0, 1},
    {"PELIGRO 1949", 2006, 33, 1, 1993113, 114, 16, 5367928, 273.2, 1},
    {"HILL TOP 1949 RM 3", 2007, 33, 6, 1520785, 114, 17, 5548380, 342., 0},
    {"INDIAN 1949 RM 2", 2008, 33, 10, 2550005, 114, 16, 3420444, 364., 0},
    {"PGT NO 3 AMS 1971 RM 3", 2009, 33, 14, 2215943, 114, 15, 2851893, 542., 0},
    {"CHOCO 1949 RM 2", 2010, 33, 18, 4214580, 114, 12, 5657168, 448., 0},
    {"KOFA SOUTH BASE 1949 RM 2", 2011, 33, 22, 3706334, 114, 12, 5996262, 417.3, 1},
    {"KOFA NORTH BASE 1947", 2012, 33, 27, 4948687, 114, 12, 5986782, 374.6, 1},
};

double angle(int deg, int min, long long sec5) {
  return static_cast<double>((deg * 60LL + min) * 60LL * 100000LL + sec5) * kRadiansPerUnit;
}

Station published(const PublishedStation& p, int line) {
  Station s;
  s.ssn = p.ssn;
  s.name = p.name;
  s.latitude = angle(p.lat_deg, p.lat_min, p.lat_sec5);
  s.longitude = -angle(p.lon_deg, p.lon_min, p.lon_sec5);  // West longitude
  s.elevation = p.elevation;
  s.elevation_decimals = p.elevation_decimals;
  s.state_code = "AZ";
  s.line = line;
  return s;
}

/// Table 2 (Traverse Summary): run dates in March 1981 and the line flown, 0 E-W, 1 N-S.
struct Table2Run {
  int month, day, line;
};
constexpr Table2Run kArizonaRuns[] = {
    {3, 19, 0}, {3, 21, 1}, {3, 21, 1}, {3, 22, 1}, {3, 22, 1}, {3, 22, 1},
    {3, 24, 1}, {3, 26, 1}, {3, 27, 0}, {3, 27, 0}, {3, 27, 0}, {3, 28, 0},
    {3, 28, 0}, {3, 28, 0}, {3, 29, 0}, {3, 29, 0}, {3, 29, 0}, {3, 31, 1},
};

/// The 29 repeat marks that bring the full legs' 416 coordinate differences to the 445 that
/// Appendix 1's degrees of freedom imply (data/README.md): every leg except legs 5, 10, ..., 35
/// marks one intermediate station twice, the j-th such leg (j = 0, 1, ...) its (1 + j mod 10)-th
/// intermediate mark, so the repeats move along the line from leg to leg.
std::vector<std::pair<int, int>> arizona_repeat_marks(int leg_count) {
  std::vector<std::pair<int, int>> repeats;
  int j = 0;
  for (int leg = 1; leg <= leg_count; ++leg) {
    if (leg % 5 == 0) continue;
    repeats.emplace_back(leg, 1 + j % 10);
    ++j;
  }
  return repeats;
}

}  // namespace

Course arizona_course() {
  Course c;
  c.name = "arizona";
  c.title = "SW ARIZONA ISS TEST COURSE MARCH 1981 (SIMULATED)";
  c.ellipsoid = Ellipsoid("NORTH AMERICAN DATUM-27 CLARKE 1866", 6378206.4, 294.978698214);
  c.ellipsoid_on_deck = true;
  int line = 0;
  for (const auto& p : kArizonaStations) c.stations.push_back(published(p, ++line));
  TraverseLine east_west{{}, Direction::East, 1007};
  for (int ssn = 1001; ssn <= 1013; ++ssn) east_west.stations.push_back(ssn);
  TraverseLine north_south{{1001}, Direction::North, 2007};
  for (int ssn = 2002; ssn <= 2012; ++ssn) north_south.stations.push_back(ssn);
  c.lines = {east_west, north_south};
  for (const auto& r : kArizonaRuns)
    c.runs.push_back({CivilDate{1981, r.month, r.day}, static_cast<std::size_t>(r.line)});
  c.repeat_marks = arizona_repeat_marks(2 * static_cast<int>(c.runs.size()));
  return c;
}

// The deck guide's tutorial (data/tutorial.dat): the first five stations of each line of the
// Arizona course (1001-1005 east-west, 1001 and 2002-2005 north-south), two double runs per
// line, the east-west ones on 1981-03-19, the north-south ones on 1981-03-21; no repeat marks.
Course tutorial_course() {
  // The first five stations of each line of the Arizona L: small enough to read, with marks
  // that are off a straight line (S7 and S8 need latitude and longitude changes, eq. 3.2).
  Course c;
  c.name = "tutorial";
  c.title = "TUTORIAL: A SMALL L OF TWO LINES (SIMULATED)";
  c.ellipsoid = Ellipsoid("NORTH AMERICAN DATUM-27 CLARKE 1866", 6378206.4, 294.978698214);
  c.ellipsoid_on_deck = true;
  int line = 0;
  for (const auto& p : kArizonaStations)
    if ((p.ssn >= 1001 && p.ssn <= 1005) || (p.ssn >= 2002 && p.ssn <= 2005))
      c.stations.push_back(published(p, ++line));
  c.lines = {TraverseLine{{1001, 1002, 1003, 1004, 1005}, Direction::East, 1003},
             TraverseLine{{1001, 2002, 2003, 2004, 2005}, Direction::North, 2003}};
  c.runs = {{CivilDate{1981, 3, 19}, 0},
            {CivilDate{1981, 3, 19}, 0},
            {CivilDate{1981, 3, 21}, 1},
            {CivilDate{1981, 3, 21}, 1}};
  return c;
}

namespace {

CivilDate next_day(CivilDate d) {
  ++d.day;
  if (!d.valid()) {
    d.day = 1;
    if (++d.month > 12) {
      d.month = 1;
      ++d.year;
    }
  }
  return d;
}

/// An angle rounded to the card's 1e-5 arc-second.
double on_card(double radians) {
  return std::round(radians / kRadiansPerUnit) * kRadiansPerUnit;
}

}  // namespace

Course grid_course(int lines) {
  if (lines < 2 || lines > kMostGridLines)
    throw std::invalid_argument("grid course: lines must be 2 to " +
                                std::to_string(kMostGridLines) + ", not " + std::to_string(lines));
  Course c;
  c.name = "grid";
  c.title = "GRID OF " + std::to_string(lines) + " X " + std::to_string(lines) +
            " TRAVERSE LINES (SIMULATED)";
  const double spacing = 4000.0;  // metres between neighbouring stations
  const double lat0 = radians(33.0);
  const double lon0 = radians(-112.0);
  const MetresPerRadian radii = c.ellipsoid.metres_per_radian(lat0);
  const double dlat = spacing / radii.latitude;
  const double dlon = spacing / radii.longitude;
  // Row and column in the number: 101 ... 9999 up to 99 lines, 1001 ... 1001000 beyond (a deck
  // with the wide numbering, NUMBERS=WIDE).
  const int row_step = lines <= 99 ? 100 : 1000;
  const auto ssn = [row_step](int r, int col) { return row_step * (r + 1) + col + 1; };
  for (int r = 0; r < lines; ++r)
    for (int col = 0; col < lines; ++col) {
      Station s;
      s.ssn = ssn(r, col);
      s.name = "GRID R" + std::to_string(r + 1) + " C" + std::to_string(col + 1);
      // The marks wander up to 300 m off the ideal grid, as real marks do: a perfectly
      // straight line would leave S7 (east-west, no latitude change) or S8 (north-south)
      // undetermined, since eq. 3.2 multiplies them by the leg's latitude or longitude change.
      const double north = 300.0 * std::sin(1.7 * col + 0.9 * r);
      const double east = 300.0 * std::cos(1.3 * r + 0.5 * col);
      s.latitude = on_card(lat0 + (r * spacing + north) / spacing * dlat);
      s.longitude = on_card(lon0 + (col * spacing + east) / spacing * dlon);
      // A gentle, deterministic terrain to the decimetre (held elevations get 0.1 m).
      s.elevation =
          std::round(10.0 * (400.0 + 3.0 * r + 2.0 * col + 15.0 * std::sin(0.8 * col + 1.1 * r))) /
          10.0;
      s.elevation_decimals = 1;
      s.state_code = "AZ";
      s.line = static_cast<int>(c.stations.size()) + 1;
      c.stations.push_back(std::move(s));
    }
  for (int r = 0; r < lines; ++r) {
    TraverseLine line{{}, Direction::East, ssn(r, lines / 2)};
    for (int col = 0; col < lines; ++col) line.stations.push_back(ssn(r, col));
    c.lines.push_back(std::move(line));
  }
  for (int col = 0; col < lines; ++col) {
    TraverseLine line{{}, Direction::North, ssn(lines / 2, col)};
    for (int r = 0; r < lines; ++r) line.stations.push_back(ssn(r, col));
    c.lines.push_back(std::move(line));
  }
  CivilDate day{1982, 4, 1};
  for (std::size_t l = 0; l < c.lines.size(); ++l, day = next_day(day)) c.runs.push_back({day, l});
  return c;
}

std::vector<std::string> course_names() {
  return {"arizona", "grid", "tutorial"};
}

Course course_by_name(const std::string& name, int grid_lines) {
  if (name == "arizona") return arizona_course();
  if (name == "grid") return grid_course(grid_lines);
  if (name == "tutorial") return tutorial_course();
  throw std::invalid_argument("unknown course '" + name + "'");
}

const SystemParameters& representative_parameters() {
  static const SystemParameters values{-4.72e-5, 4.31e-5, 9.96e-14, -1.04e-5, -1.81e-4,
                                       6.93e-15, 3.94e+2, 3.20e+2,  -2.27e-3};
  return values;
}

const SystemParameters& parameter_spreads() {
  static const SystemParameters spreads{2.36e-5,  6.46e-6, 9.84e-15, 6.16e-6, 3.61e-5,
                                        1.05e-14, 2.13e+2, 1.52e+2,  7.21e-4};
  return spreads;
}

double NormalSource::uniform_open() {
  // 53 random bits mapped to (0, 1]: never 0, so that log() below is finite.
  return static_cast<double>((engine_() >> 11) + 1) * 0x1p-53;
}

double NormalSource::next() {
  if (spare_) {
    const double z = *spare_;
    spare_.reset();
    return z;
  }
  const double r = std::sqrt(-2.0 * std::log(uniform_open()));
  const double theta = 2.0 * std::numbers::pi * uniform_open();
  spare_ = r * std::sin(theta);
  return r * std::cos(theta);
}

namespace {

/// A planned reading before the system shows anything: where and when.
struct Visit {
  ReadingKind kind;
  int ssn;
  double clock;  ///< seconds after midnight
  std::string remark;
};

/// Flying time between two stations, with the zero-velocity stops made on the way.
double flight_time(const Station& from, const Station& to, const Course& course,
                   const FieldTiming& timing) {
  double distance = 0.0;
  course.ellipsoid.geodesic().Inverse(degrees(from.latitude), degrees(from.longitude),
                                      degrees(to.latitude), degrees(to.longitude), distance);
  const double flying = std::round(distance / timing.speed);
  const double stops = std::max(0.0, std::ceil(flying / timing.zupt_interval) - 1.0);
  return flying + stops * timing.zupt_duration;
}

// A binary search first (every course lists its stations in SSN order; a hit is the station
// whatever the order), a linear one only when it misses: a grid of 10^5 stations is looked up
// twice per reading.
const Station& station_of(const std::vector<Station>& stations, int ssn) {
  const auto it = std::lower_bound(stations.begin(), stations.end(), ssn,
                                   [](const Station& s, int n) { return s.ssn < n; });
  if (it != stations.end() && it->ssn == ssn) return *it;
  for (const auto& s : stations)
    if (s.ssn == ssn) return s;
  throw std::logic_error("course has no station " + std::to_string(ssn));
}

/// The visits of one leg along `path`, starting at `start` (seconds after midnight).
std::vector<Visit> plan_leg(const std::vector<int>& path, double start, int repeat_mark,
                            const Course& course, const FieldTiming& timing) {
  std::vector<Visit> visits{{ReadingKind::Update, path.front(), start, "UPDATE, START OF LEG"}};
  double depart = start + timing.update_departure;
  for (std::size_t k = 1; k < path.size(); ++k) {
    const double landing =
        depart + flight_time(station_of(course.stations, path[k - 1]),
                             station_of(course.stations, path[k]), course, timing);
    if (k + 1 == path.size()) {
      visits.push_back(
          {ReadingKind::Update, path[k], landing + timing.arrival_reading, "UPDATE, END OF LEG"});
      break;
    }
    const double reading = landing + timing.mark_reading;
    visits.push_back({ReadingKind::Mark, path[k], reading, ""});
    depart = landing + timing.mark_stop;
    if (static_cast<int>(k) == repeat_mark) {
      visits.push_back(
          {ReadingKind::Mark, path[k], reading + timing.repeat_gap, "REPEAT AFTER ZUPT"});
      depart += timing.repeat_gap;
    }
  }
  return visits;
}

int repeat_mark_of(const Course& course, int leg_number) {
  for (const auto& [leg, mark] : course.repeat_marks)
    if (leg == leg_number) return mark;
  return 0;
}

/// Legs, runs and reading times (no coordinates yet) of every planned run, day by day.
std::pair<Network, std::vector<std::vector<Visit>>> plan_survey(const Course& course,
                                                                const FieldTiming& timing) {
  Network network;
  network.stations = course.stations;
  std::vector<std::vector<Visit>> visits;
  std::optional<CivilDate> day;
  double clock = 0.0;
  for (std::size_t r = 0; r < course.runs.size(); ++r) {
    const PlannedRun& planned = course.runs[r];
    if (!day || *day != planned.date) clock = timing.day_start;
    day = planned.date;
    const TraverseLine& line = course.lines[planned.line];
    const int run_number = static_cast<int>(r) + 1;
    Run run{run_number, {}, planned.date, north_south(line.outbound)};
    const Direction back = line.outbound == Direction::East    ? Direction::West
                           : line.outbound == Direction::West  ? Direction::East
                           : line.outbound == Direction::North ? Direction::South
                                                               : Direction::North;
    std::vector<int> path = line.stations;
    for (int half = 0; half < 2; ++half) {
      Leg leg;
      leg.number = 2 * run_number - 1 + half;
      leg.run = run_number;
      leg.date = planned.date;
      leg.direction = half == 0 ? line.outbound : back;
      leg.remark = (half == 0 ? "FORWARD " : "REVERSE ") + std::to_string(path.front()) + " TO " +
                   std::to_string(path.back());
      auto leg_visits = plan_leg(path, clock, repeat_mark_of(course, leg.number), course, timing);
      clock = leg_visits.back().clock + timing.turnaround;
      run.legs.push_back(network.legs.size());
      network.legs.push_back(std::move(leg));
      visits.push_back(std::move(leg_visits));
      std::reverse(path.begin(), path.end());
    }
    clock += timing.run_gap - timing.turnaround;
    network.runs.push_back(run);
  }
  return {std::move(network), std::move(visits)};
}

std::vector<HeldStation> held_stations(const Course& course, HeldMode mode) {
  std::vector<int> ssns;
  if (mode == HeldMode::All) {
    for (const auto& s : course.stations) ssns.push_back(s.ssn);
  } else {
    // The junction, then each line's midpoint and far end, in station order (§4.3.2).
    for (const auto& s : course.stations) {
      bool held = s.ssn == course.lines.front().stations.front();
      for (const auto& line : course.lines)
        held = held || s.ssn == line.midpoint || s.ssn == line.stations.back();
      if (held) ssns.push_back(s.ssn);
    }
  }
  std::vector<HeldStation> held;
  for (int ssn : ssns) held.push_back(HeldStation{ssn, {}, {}, {}, 0});
  return held;
}

/// True coordinates: the published ones disturbed by the standard errors they are held with
/// (§4.3.3, Table 1 note): 1 mm in latitude and longitude, the printed precision in elevation.
std::vector<Station> true_stations(const Course& course, NormalSource& normal, bool disturb) {
  std::vector<Station> stations = course.stations;
  for (Station& s : stations) {
    const MetresPerRadian radii = course.ellipsoid.metres_per_radian(s.latitude);
    const double dlat = normal.next(0.001) / radii.latitude;
    const double dlon = normal.next(0.001) / radii.longitude;
    const double dh = normal.next(s.elevation_precision());
    if (!disturb) continue;
    s.latitude += dlat;
    s.longitude = longitude_difference(s.longitude + dlon, 0.0);  // within (-180, 180]
    s.elevation += dh;
  }
  return stations;
}

/// `spread`: the multiple of the §6.1.1 spreads to draw with (1 but for the error model's).
std::vector<TrueParameter> true_parameters(const Allocation& allocation, const Network& network,
                                           double spread, NormalSource& normal) {
  std::vector<TrueParameter> parameters;
  for (int c = 0; c < kCategories; ++c) {
    for (int k = 1; k <= allocation.count(c); ++k) {
      TrueParameter p{
          c, k, representative_parameters()[c] + spread * normal.next(parameter_spreads()[c]), {}};
      for (std::size_t leg : allocation.legs_using(c, k))
        p.legs.push_back(network.legs[leg].number);
      parameters.push_back(std::move(p));
    }
  }
  return parameters;
}

/// The parameter values in force on leg `index`; off categories are 0.
SystemParameters leg_parameters(const Allocation& allocation, std::size_t index,
                                const std::vector<TrueParameter>& parameters) {
  SystemParameters s{};
  for (int c = 0; c < kCategories; ++c) {
    const auto k = allocation.parameter(index, c);
    if (!k) continue;
    for (const auto& p : parameters)
      if (p.category == c && p.number == *k) s[c] = p.value;
  }
  return s;
}

/// The readings of one leg: the first shows the published coordinates of its update point,
/// each next one the previous plus the model (eq. 3.2) between the true positions plus noise.
/// `extra`: the error model's errors of the leg's differences (north, east, up, m), or empty.
void observe_leg(Leg& leg, const std::vector<Visit>& visits, const ObservationModel& model,
                 const SystemParameters& s, const Course& course, const std::vector<Station>& truth,
                 const std::array<double, 3>& noise,
                 const std::vector<std::array<double, 3>>& extra, NormalSource& normal) {
  const double t0 = visits.front().clock;
  const Station& start = station_of(course.stations, visits.front().ssn);
  Reading shown{visits.front().kind, visits.front().ssn, visits.front().clock,  0.0, start.latitude,
                start.longitude,     start.elevation,    visits.front().remark, 0,   {}};
  leg.readings.push_back(shown);
  for (std::size_t k = 1; k < visits.size(); ++k) {
    const Station& from = station_of(truth, visits[k - 1].ssn);
    const Station& to = station_of(truth, visits[k].ssn);
    const TimedPosition i{from.latitude, from.longitude, from.elevation, visits[k - 1].clock - t0};
    const TimedPosition j{to.latitude, to.longitude, to.elevation, visits[k].clock - t0};
    const CoordinateDifference d = model.differences(s, i, j);
    const MetresPerRadian radii =
        course.ellipsoid.metres_per_radian(0.5 * (from.latitude + to.latitude));
    const double e_lat = normal.next(noise[0]) / radii.latitude;
    const double e_lon = normal.next(noise[1]) / radii.longitude;
    const double e_h = normal.next(noise[2]);
    if (!extra.empty()) {
      shown.latitude += extra[k - 1][0] / radii.latitude;
      shown.longitude += extra[k - 1][1] / radii.longitude;
      shown.elevation += extra[k - 1][2];
    }
    shown.kind = visits[k].kind;
    shown.ssn = visits[k].ssn;
    shown.clock = visits[k].clock;
    shown.time = visits[k].clock - t0;
    shown.latitude += d.latitude + e_lat;
    // A reading that steps past 180° is shown on the other side, as the card writes it.
    shown.longitude = longitude_difference(shown.longitude + d.longitude + e_lon, 0.0);
    shown.elevation += d.elevation + e_h;
    shown.remark = visits[k].remark;
    leg.readings.push_back(shown);
  }
}

/// The timing variation of the error model: each interval between readings of a leg stretched
/// by exp(sd z), whole seconds, at least one; a leg starts no earlier than planned and no
/// earlier after the previous leg of its day than planned.
void vary_timing(std::vector<std::vector<Visit>>& visits, const Network& network, double sd,
                 NormalSource& normal) {
  double delay = 0.0;  // how much later than planned the previous leg of the day ended
  for (std::size_t i = 0; i < visits.size(); ++i) {
    auto& leg = visits[i];
    if (i == 0 || network.legs[i].date != network.legs[i - 1].date) delay = 0.0;
    const double planned_end = leg.back().clock;
    std::vector<double> intervals;
    for (std::size_t k = 1; k < leg.size(); ++k)
      intervals.push_back(leg[k].clock - leg[k - 1].clock);
    leg.front().clock += delay;
    for (std::size_t k = 1; k < leg.size(); ++k)
      leg[k].clock = leg[k - 1].clock +
                     std::max(1.0, std::round(intervals[k - 1] * std::exp(sd * normal.next())));
    delay = std::max(0.0, leg.back().clock - planned_end);
  }
}

/// The true position and time of every reading, leg by leg.
std::vector<std::vector<TimedPosition>> true_positions(
    const std::vector<std::vector<Visit>>& visits, const std::vector<Station>& truth) {
  std::vector<std::vector<TimedPosition>> positions;
  for (const auto& leg : visits) {
    std::vector<TimedPosition> at;
    for (const Visit& v : leg) {
      const Station& s = station_of(truth, v.ssn);
      at.push_back({s.latitude, s.longitude, s.elevation, v.clock - leg.front().clock});
    }
    positions.push_back(std::move(at));
  }
  return positions;
}

// The course with its first station at `origin` and the others at the same metres north and
// east of it as before, on the cards' 1e-5 arc-second.
Course moved_course(Course course, const std::array<double, 2>& origin) {
  if (course.stations.empty()) return course;
  const Station first = course.stations.front();
  const MetresPerRadian home = course.ellipsoid.metres_per_radian(first.latitude);
  const MetresPerRadian there = course.ellipsoid.metres_per_radian(origin[0]);
  for (Station& s : course.stations) {
    const double north = (s.latitude - first.latitude) * home.latitude;
    const double east = longitude_difference(s.longitude, first.longitude) * home.longitude;
    s.latitude = on_card(origin[0] + north / there.latitude);
    // North offsets are carried in latitude alone, which past a pole would be no position.
    if (std::abs(s.latitude) >= std::numbers::pi / 2)
      throw std::invalid_argument("the course moved there puts station " + std::to_string(s.ssn) +
                                  " at or past a pole");
    s.longitude = on_card(longitude_difference(origin[1] + east / there.longitude, 0.0));
  }
  return course;
}

std::string held_suffix(HeldMode mode) {
  return mode == HeldMode::Free ? "FREE" : "CALIBRATION";
}

}  // namespace

Simulation simulate(const SimulationOptions& options) {
  const Course course =
      options.origin
          ? moved_course(course_by_name(options.course, options.grid_lines), *options.origin)
          : course_by_name(options.course, options.grid_lines);
  auto [network, visits] = plan_survey(course, options.timing);
  network.held = held_stations(course, options.held);
  // The error model's stream of its own, so that the deck's other numbers do not depend on it.
  NormalSource extra(options.seed ^ 0x9e3779b97f4a7c15ULL);
  if (options.errors.timing_variation > 0.0)
    vary_timing(visits, network, options.errors.timing_variation, extra);

  NormalSource normal(options.seed);
  Truth truth;
  truth.course = course.name;
  truth.seed = options.seed;
  truth.scheme = options.truth_scheme_text;
  truth.noise = options.noise;
  truth.component_noise = options.component_noise;
  const std::array<double, 3> noise = options.component_noise.value_or(
      std::array<double, 3>{options.noise, options.noise, options.noise});
  truth.stations = true_stations(course, normal, options.disturb_control);
  const Allocation allocation = allocate(options.truth_scheme, network);
  truth.parameters = true_parameters(allocation, network, options.errors.truth_spread, normal);
  truth.error_model = options.errors;
  if (options.errors.name != "ideal") {
    truth.errors = realise_errors(options.errors, network, true_positions(visits, truth.stations),
                                  course.ellipsoid, parameter_spreads(), extra);
  }
  for (std::size_t i = 0; i < network.legs.size(); ++i) {
    SystemParameters s = leg_parameters(allocation, i, truth.parameters);
    if (!truth.errors.leg_offsets.empty())
      for (std::size_t c = 0; c < s.size(); ++c) s[c] += truth.errors.leg_offsets[i][c];
    static const std::vector<std::array<double, 3>> none;
    observe_leg(network.legs[i], visits[i], *options.model, s, course, truth.stations, noise,
                truth.errors.difference_errors.empty() ? none : truth.errors.difference_errors[i],
                normal);
  }

  Deck deck;
  deck.title =
      course.title + " " + held_suffix(options.held) + (options.study.empty() ? "" : " STUDY");
  deck.ellipsoid = course.ellipsoid;
  deck.ellipsoid_from_deck = course.ellipsoid_on_deck;
  deck.network = std::move(network);
  if (options.deck_scheme) {
    const auto code = SchemeCode::parse(*options.deck_scheme);
    if (!code) throw std::invalid_argument("bad scheme code '" + *options.deck_scheme + "'");
    deck.allocation_source = AllocationSource::Scheme;
    deck.scheme = *code;
    deck.scheme_text = *options.deck_scheme;
  } else {
    deck.scheme = *SchemeCode::parse("AAA");
  }
  deck.allocation = allocate(deck.scheme, deck.network);
  if (!options.study.empty()) deck.study_cards.push_back(options.study);
  if (needs_wide_numbering(deck.network)) deck.options.numbering = Numbering::Wide;
  return {std::move(deck), std::move(truth)};
}

namespace {

/// The error model's magnitudes and what it drew (error_model.hpp for the meaning and units).
nlohmann::ordered_json error_realisation_json(const Truth& truth) {
  const ErrorModel& m = truth.error_model;
  nlohmann::ordered_json j;
  j["model"] = m.name;
  j["random_walk_m_per_sqrt_s"] = {{"horizontal", m.random_walk_horizontal},
                                   {"vertical", m.random_walk_vertical}};
  j["reading_noise_m"] = {{"north", m.reading_noise[0]},
                          {"east", m.reading_noise[1]},
                          {"up", m.reading_noise[2]},
                          {"correlation", m.reading_correlation}};
  j["parameter_variation_in_spreads"] = {
      {"heading", m.heading_variation}, {"run", m.run_variation}, {"leg", m.leg_variation}};
  auto& field = j["field"];
  field["amplitude_m"] = {{"horizontal", m.field_horizontal}, {"vertical", m.field_vertical}};
  field["wavelength_m"] = m.field_wavelength;
  field["origin"] = {{"latitude", truth.errors.field.origin_latitude},
                     {"longitude", truth.errors.field.origin_longitude}};
  static constexpr std::array<const char*, 3> components{"north", "east", "up"};
  for (std::size_t c = 0; c < 3; ++c) {
    auto& waves = field["waves"][components[c]] = nlohmann::ordered_json::array();
    for (const FieldWave& w : truth.errors.field.waves[c])
      waves.push_back({{"k_north_rad_per_m", w.k_north},
                       {"k_east_rad_per_m", w.k_east},
                       {"phase_rad", w.phase},
                       {"amplitude_m", w.amplitude}});
  }
  auto& legs = j["leg_parameter_offsets"] = nlohmann::ordered_json::array();
  for (const auto& offset : truth.errors.leg_offsets) legs.push_back(offset);
  auto& differences = j["difference_errors_m"] = nlohmann::ordered_json::array();
  for (const auto& leg : truth.errors.difference_errors) differences.push_back(leg);
  return j;
}

}  // namespace

std::string truth_json(const Truth& truth) {
  nlohmann::ordered_json j;
  j["course"] = truth.course;
  j["seed"] = truth.seed;
  j["scheme"] = truth.scheme;
  j["noise_m"] = truth.noise;
  j["units"] = {
      {"latitude", "radians"},
      {"longitude", "radians, positive east"},
      {"elevation", "metres"},
      {"parameters", "eq. 3.2: S1 S2 S4 S5 unitless; S3 S6 rad/s^2; S7 S8 m/rad; S9 m/s"}};
  if (truth.component_noise) j["noise_components_m"] = *truth.component_noise;
  auto& parameters = j["parameters"] = nlohmann::ordered_json::array();
  for (const auto& p : truth.parameters)
    parameters.push_back(
        {{"category", p.category + 1}, {"number", p.number}, {"value", p.value}, {"legs", p.legs}});
  auto& stations = j["stations"] = nlohmann::ordered_json::array();
  for (const auto& s : truth.stations)
    stations.push_back({{"ssn", s.ssn},
                        {"name", s.name},
                        {"latitude", s.latitude},
                        {"longitude", s.longitude},
                        {"elevation", s.elevation}});
  if (truth.error_model.name != "ideal") j["errors"] = error_realisation_json(truth);
  if (!truth.blunders.empty()) {
    auto& blunders = j["blunders"] = nlohmann::ordered_json::array();
    for (const auto& b : truth.blunders)
      blunders.push_back({{"leg", b.leg},
                          {"reading", b.reading},
                          {"ssn", b.ssn},
                          {"deck_line", b.line},
                          {"north_m", b.metres[0]},
                          {"east_m", b.metres[1]},
                          {"up_m", b.metres[2]},
                          {"mdb_multiple", b.mdb_multiple}});
  }
  if (!truth.wrong_stations.empty()) {
    auto& wrong = j["wrong_stations"] = nlohmann::ordered_json::array();
    for (const auto& w : truth.wrong_stations)
      wrong.push_back({{"leg", w.leg},
                       {"reading", w.reading},
                       {"deck_line", w.line},
                       {"true_ssn", w.true_ssn},
                       {"written_ssn", w.written_ssn}});
  }
  return j.dump(2) + "\n";
}

}  // namespace inertc
