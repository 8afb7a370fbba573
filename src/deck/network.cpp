#include "inertc/deck/network.hpp"

#include <algorithm>
#include <numeric>
#include <set>
#include <stdexcept>
#include <unordered_map>
#include <utility>

namespace inertc {

long CivilDate::days_since_epoch() const {
  // Howard Hinnant's days_from_civil: exact for the proleptic Gregorian calendar.
  const int y = year - (month <= 2 ? 1 : 0);
  const long era = (y >= 0 ? y : y - 399) / 400;
  const long yoe = y - era * 400;
  const long doy = (153L * (month + (month > 2 ? -3 : 9)) + 2) / 5 + day - 1;
  const long doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  return era * 146097 + doe - 719468;
}

bool CivilDate::valid() const {
  if (year < 1 || month < 1 || month > 12 || day < 1) return false;
  static constexpr int kDays[] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  const bool leap = (year % 4 == 0 && year % 100 != 0) || year % 400 == 0;
  return day <= kDays[month - 1] + (month == 2 && leap ? 1 : 0);
}

double Station::elevation_precision() const {
  if (elevation_decimals <= 0) return 1.0;
  if (elevation_decimals == 1) return 0.1;
  return 0.01;
}

char direction_letter(Direction d) {
  switch (d) {
    case Direction::North:
      return 'N';
    case Direction::South:
      return 'S';
    case Direction::East:
      return 'E';
    case Direction::West:
      return 'W';
  }
  return '?';
}

double Leg::start_epoch() const {
  const double first_clock = readings.empty() ? 0.0 : readings.front().clock;
  return static_cast<double>(date.days_since_epoch()) * 86400.0 + first_clock;
}

std::optional<std::size_t> Network::find_station(int ssn) const {
  for (std::size_t i = 0; i < stations.size(); ++i)
    if (stations[i].ssn == ssn) return i;
  return std::nullopt;
}

std::optional<std::size_t> Network::find_run(int number) const {
  for (std::size_t i = 0; i < runs.size(); ++i)
    if (runs[i].number == number) return i;
  return std::nullopt;
}

std::size_t Network::known_station_count() const {
  return static_cast<std::size_t>(
      std::count_if(stations.begin(), stations.end(), [](const Station& s) { return s.known; }));
}

std::size_t Network::new_station_count() const {
  return stations.size() - known_station_count();
}

std::size_t Network::day_count() const {
  std::set<CivilDate> days;
  for (const Run& run : runs) days.insert(run.day);
  return days.size();
}

std::size_t Network::direction_day_count() const {
  std::set<std::pair<CivilDate, Direction>> pairs;
  for (const Leg& leg : legs) pairs.insert({run_of(leg).day, leg.direction});
  return pairs.size();
}

std::size_t Network::direction_count() const {
  std::set<Direction> directions;
  for (const Leg& leg : legs) directions.insert(leg.direction);
  return directions.size();
}

const Run& Network::run_of(const Leg& leg) const {
  const auto index = find_run(leg.run);
  if (!index) throw std::logic_error("leg " + std::to_string(leg.number) + " has no run");
  return runs[*index];
}

PlaceInRun place_in_run(const Network& network, std::size_t leg) {
  const Run& run = network.run_of(network.legs.at(leg));
  const auto at = std::find(run.legs.begin(), run.legs.end(), leg);
  return {static_cast<std::size_t>(at - run.legs.begin()), run.legs.size()};
}

bool is_forward_leg(const Network& network, std::size_t leg) {
  const PlaceInRun place = place_in_run(network, leg);
  return place.legs > 0 && place.position == 0;
}

StationIndex::StationIndex(const Network& network) {
  by_ssn_.reserve(network.stations.size());
  for (std::size_t s = 0; s < network.stations.size(); ++s)
    by_ssn_.emplace(network.stations[s].ssn, s);
}

std::optional<std::size_t> StationIndex::find(int ssn) const {
  const auto at = by_ssn_.find(ssn);
  if (at == by_ssn_.end()) return std::nullopt;
  return at->second;
}

// A union-find over station indices, with path halving.
std::vector<std::size_t> connected_parts(const Network& network) {
  std::vector<std::size_t> parent(network.stations.size());
  std::iota(parent.begin(), parent.end(), std::size_t{0});
  const auto root = [&parent](std::size_t s) {
    while (parent[s] != s) s = parent[s] = parent[parent[s]];
    return s;
  };
  const StationIndex by_ssn(network);
  for (const Leg& leg : network.legs)
    for (std::size_t r = 0; r + 1 < leg.readings.size(); ++r) {
      const auto a = by_ssn.find(leg.readings[r].ssn);
      const auto b = by_ssn.find(leg.readings[r + 1].ssn);
      if (a && b) parent[root(*a)] = root(*b);
    }
  for (std::size_t s = 0; s < parent.size(); ++s) parent[s] = root(s);
  return parent;
}

}  // namespace inertc
