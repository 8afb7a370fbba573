#include "inertc/simulator.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>
#include <stdexcept>

#include "inertc/model.hpp"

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
  if (lines < 2 || lines > 99)
    throw std::invalid_argument("grid course: lines must be 2 to 99, not " + std::to_string(lines));
  Course c;
  c.name = "grid";
  c.title = "GRID OF " + std::to_string(lines) + " X " + std::to_string(lines) +
            " TRAVERSE LINES (SIMULATED)";
  const double spacing = 4000.0;  // metres between neighbouring stations
  const double lat0 = 33.0 * std::numbers::pi / 180.0;
  const double lon0 = -112.0 * std::numbers::pi / 180.0;
  const double dlat = spacing / c.ellipsoid.meridian_radius(lat0);
  const double dlon = spacing / (c.ellipsoid.prime_vertical_radius(lat0) * std::cos(lat0));
  const auto ssn = [](int r, int col) { return 100 * (r + 1) + col + 1; };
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
  return {"arizona", "grid"};
}

Course course_by_name(const std::string& name, int grid_lines) {
  if (name == "arizona") return arizona_course();
  if (name == "grid") return grid_course(grid_lines);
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
  course.ellipsoid.geodesic().Inverse(
      from.latitude * 180.0 / std::numbers::pi, from.longitude * 180.0 / std::numbers::pi,
      to.latitude * 180.0 / std::numbers::pi, to.longitude * 180.0 / std::numbers::pi, distance);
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
    const double m = course.ellipsoid.meridian_radius(s.latitude);
    const double n_cos = course.ellipsoid.prime_vertical_radius(s.latitude) * std::cos(s.latitude);
    const double dlat = normal.next(0.001) / m;
    const double dlon = normal.next(0.001) / n_cos;
    const double dh = normal.next(s.elevation_precision());
    if (!disturb) continue;
    s.latitude += dlat;
    s.longitude += dlon;
    s.elevation += dh;
  }
  return stations;
}

std::vector<TrueParameter> true_parameters(const Allocation& allocation, const Network& network,
                                           NormalSource& normal) {
  std::vector<TrueParameter> parameters;
  for (int c = 0; c < kCategories; ++c) {
    for (int k = 1; k <= allocation.count(c); ++k) {
      TrueParameter p{
          c, k, representative_parameters()[c] + normal.next(parameter_spreads()[c]), {}};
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
/// each next one the previous plus eq. 3.2 between the true positions plus noise.
void observe_leg(Leg& leg, const std::vector<Visit>& visits, const SystemParameters& s,
                 const Course& course, const std::vector<Station>& truth, double noise,
                 NormalSource& normal) {
  const double t0 = visits.front().clock;
  const Station& start = station_of(course.stations, visits.front().ssn);
  Reading shown{visits.front().kind, visits.front().ssn, visits.front().clock,  0.0, start.latitude,
                start.longitude,     start.elevation,    visits.front().remark, 0};
  leg.readings.push_back(shown);
  for (std::size_t k = 1; k < visits.size(); ++k) {
    const Station& from = station_of(truth, visits[k - 1].ssn);
    const Station& to = station_of(truth, visits[k].ssn);
    const TimedPosition i{from.latitude, from.longitude, from.elevation, visits[k - 1].clock - t0};
    const TimedPosition j{to.latitude, to.longitude, to.elevation, visits[k].clock - t0};
    const CoordinateDifference d = challstrom_difference(s, i, j);
    const double mid = 0.5 * (from.latitude + to.latitude);
    const double m = course.ellipsoid.meridian_radius(mid);
    const double n_cos = course.ellipsoid.prime_vertical_radius(mid) * std::cos(mid);
    const double e_lat = normal.next(noise) / m;
    const double e_lon = normal.next(noise) / n_cos;
    const double e_h = normal.next(noise);
    shown.kind = visits[k].kind;
    shown.ssn = visits[k].ssn;
    shown.clock = visits[k].clock;
    shown.time = visits[k].clock - t0;
    shown.latitude += d.latitude + e_lat;
    shown.longitude += d.longitude + e_lon;
    shown.elevation += d.elevation + e_h;
    shown.remark = visits[k].remark;
    leg.readings.push_back(shown);
  }
}

std::string held_suffix(HeldMode mode) {
  return mode == HeldMode::Free ? "FREE" : "CALIBRATION";
}

}  // namespace

Simulation simulate(const SimulationOptions& options) {
  const Course course = course_by_name(options.course, options.grid_lines);
  auto [network, visits] = plan_survey(course, options.timing);
  network.held = held_stations(course, options.held);

  NormalSource normal(options.seed);
  Truth truth;
  truth.course = course.name;
  truth.seed = options.seed;
  truth.scheme = options.truth_scheme_text;
  truth.noise = options.noise;
  truth.stations = true_stations(course, normal, options.disturb_control);
  const Allocation allocation = allocate(options.truth_scheme, network);
  truth.parameters = true_parameters(allocation, network, normal);
  for (std::size_t i = 0; i < network.legs.size(); ++i)
    observe_leg(network.legs[i], visits[i], leg_parameters(allocation, i, truth.parameters), course,
                truth.stations, options.noise, normal);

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
  return {std::move(deck), std::move(truth)};
}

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
  return j.dump(2) + "\n";
}

}  // namespace inertc
