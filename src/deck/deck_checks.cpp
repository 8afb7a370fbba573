#include "inertc/deck/deck_checks.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <utility>

#include "inertc/deck/angle.hpp"

namespace inertc {

namespace {

// North, east and up offsets of `to` from `from`, metres, with M and N cos(phi) at the mean
// latitude: the offsets compared here are metres to kilometres, where this is exact to far
// better than the readings are.
struct Offset {
  double north = 0.0;
  double east = 0.0;
  double up = 0.0;
  [[nodiscard]] double horizontal() const { return std::hypot(north, east); }
};

Offset offset(const Ellipsoid& ellipsoid, double lat_from, double lon_from, double h_from,
              double lat_to, double lon_to, double h_to) {
  const double phi = 0.5 * (lat_from + lat_to);
  const MetresPerRadian metres = ellipsoid.metres_per_radian(phi);
  return {(lat_to - lat_from) * metres.latitude,
          longitude_difference(lon_to, lon_from) * metres.longitude, h_to - h_from};
}

Offset reading_offset(const Ellipsoid& ellipsoid, const Station& station, const Reading& r) {
  return offset(ellipsoid, station.latitude, station.longitude, station.elevation, r.latitude,
                r.longitude, r.elevation);
}

double geodesic_distance(const Ellipsoid& ellipsoid, double lat1, double lon1, double lat2,
                         double lon2) {
  double s12 = 0.0;
  ellipsoid.geodesic().Inverse(degrees(lat1), degrees(lon1), degrees(lat2), degrees(lon2), s12);
  return s12;
}

std::string station_words(const Station& s) {
  return s.known ? fmt::format("{} ({})", s.ssn, s.name) : fmt::format("{} (NEW)", s.ssn);
}

void add_warning(std::vector<DeckWarning>& warnings, WarningKind kind, int line,
                 const std::string& sequence, int ssn, const std::string& what) {
  warnings.push_back({kind, line, sequence, ssn, card_reference(line, sequence) + ": " + what});
}

std::vector<LegClosure> leg_closures(const Deck& deck, const StationIndex& stations,
                                     std::vector<int>& without) {
  const Network& network = deck.network;
  std::vector<LegClosure> closures;
  for (const Leg& leg : network.legs) {
    if (leg.readings.size() < 2 || leg.readings.back().kind != ReadingKind::Update) {
      without.push_back(leg.number);
      continue;
    }
    const Reading& first = leg.readings.front();
    const Reading& last = leg.readings.back();
    const auto start = stations.find(first.ssn);
    const auto end = stations.find(last.ssn);
    if (!start || !end) continue;
    const Offset at_start = reading_offset(deck.ellipsoid, network.stations[*start], first);
    const Offset at_end = reading_offset(deck.ellipsoid, network.stations[*end], last);
    LegClosure c;
    c.leg = leg.number;
    c.ssn = last.ssn;
    c.deck_line = last.line;
    c.sequence = last.sequence;
    c.north = at_end.north - at_start.north;
    c.east = at_end.east - at_start.east;
    c.up = at_end.up - at_start.up;
    for (std::size_t r = 0; r + 1 < leg.readings.size(); ++r)
      c.length +=
          geodesic_distance(deck.ellipsoid, leg.readings[r].latitude, leg.readings[r].longitude,
                            leg.readings[r + 1].latitude, leg.readings[r + 1].longitude);
    if (c.length > 0.0) c.ppm = std::hypot(c.north, c.east) / c.length * 1e6;
    closures.push_back(c);
  }
  return closures;
}

// The marks (`*MK*`) of a leg by SSN, the first reading of each.
std::map<int, const Reading*> marks_of(const Leg& leg) {
  std::map<int, const Reading*> marks;
  for (const Reading& r : leg.readings)
    if (r.kind == ReadingKind::Mark) marks.emplace(r.ssn, &r);
  return marks;
}

std::vector<RunComparison> run_comparisons(const Deck& deck) {
  const Network& network = deck.network;
  std::vector<RunComparison> comparisons;
  for (const Run& run : network.runs) {
    if (run.legs.size() < 2) continue;
    const Leg& forward = network.legs[run.legs.front()];
    for (std::size_t k = 1; k < run.legs.size(); ++k) {
      const Leg& reverse = network.legs[run.legs[k]];
      const std::map<int, const Reading*> reverse_marks = marks_of(reverse);
      std::set<int> seen;
      for (const Reading& f : forward.readings) {
        if (f.kind != ReadingKind::Mark || !seen.insert(f.ssn).second) continue;
        const auto found = reverse_marks.find(f.ssn);
        if (found == reverse_marks.end()) continue;
        const Reading& r = *found->second;
        const Offset d = offset(deck.ellipsoid, r.latitude, r.longitude, r.elevation, f.latitude,
                                f.longitude, f.elevation);
        comparisons.push_back({run.number, forward.number, reverse.number, f.ssn, f.line, r.line,
                               d.north, d.east, d.up});
      }
    }
  }
  return comparisons;
}

// A reading's position less the error the leg shows at that time: the offsets (reading
// minus `*80*`) of the leg's nearest readings of known stations before and after it,
// interpolated linearly in time (the one that exists when it lies outside them). An inertial
// traverse drifts by tens of metres over a leg, far more than the few metres that tell a
// mistyped station number, but smoothly, so that its neighbours' offsets remove most of it.
struct Position {
  double latitude = 0.0;
  double longitude = 0.0;
};

Position drift_corrected(const Network& network, const StationIndex& stations, const Leg& leg,
                         std::size_t index) {
  const Reading& reading = leg.readings[index];
  const auto known_offset = [&](std::size_t k) -> std::optional<Position> {
    const auto s = stations.find(leg.readings[k].ssn);
    if (!s || !network.stations[*s].known) return std::nullopt;
    const Station& station = network.stations[*s];
    return Position{leg.readings[k].latitude - station.latitude,
                    longitude_difference(leg.readings[k].longitude, station.longitude)};
  };
  std::optional<std::size_t> before, after;
  for (std::size_t k = index; k-- > 0;)
    if (known_offset(k)) {
      before = k;
      break;
    }
  for (std::size_t k = index + 1; k < leg.readings.size(); ++k)
    if (known_offset(k)) {
      after = k;
      break;
    }
  Position error;
  if (before && after) {
    const Position a = *known_offset(*before), b = *known_offset(*after);
    const double t0 = leg.readings[*before].time, t1 = leg.readings[*after].time;
    const double w = t1 > t0 ? (reading.time - t0) / (t1 - t0) : 0.5;
    error = {a.latitude + w * (b.latitude - a.latitude),
             a.longitude + w * (b.longitude - a.longitude)};
  } else if (before || after) {
    error = *known_offset(before ? *before : *after);
  }
  return {reading.latitude - error.latitude,
          longitude_difference(reading.longitude, error.longitude)};
}

// The far-reading check, with the leg's drift removed. An inertial system's shown coordinates
// drift along a leg by eq. 3.2 (§3.1): the error of a reading against the leg's start is
// S1 dphi + S2 dlam + S3 (t^2 - t0^2) in latitude and likewise in longitude, i.e. linear in the
// coordinate differences travelled (scale, misalignment) and quadratic in time (drift). Over a
// leg of hours and tens of kilometres that reaches hundreds of metres, so the raw distance of a
// reading from its `*80*` position says nothing about its station number. Instead, per leg and
// per component (north, east), the offsets (reading - `*80*` position) of the readings of known
// stations are fitted by least squares with the terms of eq. 3.2: 1, t, t^2 and the `*80*`
// north and east offsets from the leg's first known station (fewer terms when the leg has
// few such readings: at most n - 2, so that every fit is checked by the rest; columns that
// the others already span, as time and distance along a straight leg, are dropped). The fit is
// made robust by leaving readings out one at a time, as data snooping does (Baarda
// 1968, the w-test): the reading with the largest normalized residual |e_i| / sqrt(1 - h_ii), which
// under a single gross error is the erroneous reading, is left out while its leave-one-out
// residual |e_i| / (1 - h_ii) (its offset less the trend the other readings give at its
// time) exceeds FARREADING, and the trend is fitted again. A reading is warned about when its
// offset differs from the trend of the other readings by more than FARREADING horizontally.
void far_reading_warnings(const Deck& deck, const StationIndex& stations,
                          const DeckCheckOptions& options, const Leg& leg,
                          std::vector<DeckWarning>& warnings) {
  const Network& network = deck.network;
  struct Checked {
    const Reading* reading;
    const Station* station;
    Offset offset;  // reading - *80*
  };
  std::vector<Checked> checked;
  for (const Reading& r : leg.readings) {
    const auto index = stations.find(r.ssn);
    if (!r.has_coordinates || !index || !network.stations[*index].known) continue;
    const Station& station = network.stations[*index];
    checked.push_back({&r, &station, reading_offset(deck.ellipsoid, station, r)});
  }
  const std::size_t n = checked.size();
  if (n == 0) return;
  // Terms of eq. 3.2, scaled to order 1: hours, (hours)^2, tens of kilometres.
  std::vector<std::vector<double>> a(5, std::vector<double>(n));
  const Station& first = *checked.front().station;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = (checked[i].reading->time - checked.front().reading->time) / 3600.0;
    const Offset travelled = offset(deck.ellipsoid, first.latitude, first.longitude,
                                    first.elevation, checked[i].station->latitude,
                                    checked[i].station->longitude, checked[i].station->elevation);
    a[0][i] = 1.0;
    a[1][i] = t;
    a[2][i] = t * t;
    a[3][i] = travelled.north / 1e4;
    a[4][i] = travelled.east / 1e4;
  }
  std::vector<bool> kept(n, true);
  std::vector<double> trend_north(n, 0.0), trend_east(n, 0.0), leverage(n, 0.0);
  std::size_t in = n;
  // The trend of the kept readings, evaluated at every reading; leverage of the kept ones.
  const auto refit = [&] {
    // At most n - 2 terms (one for two readings), so that the others check each reading.
    const auto terms = static_cast<std::size_t>(std::clamp<long>(static_cast<long>(in) - 2, 1, 5));
    std::fill(trend_north.begin(), trend_north.end(), 0.0);
    std::fill(trend_east.begin(), trend_east.end(), 0.0);
    std::fill(leverage.begin(), leverage.end(), 0.0);
    // Modified Gram-Schmidt of the terms over the kept readings (a term whose remainder is
    // below 1e-9 of its norm is spanned by the others and dropped), each combination carried
    // to every reading, so that the trend is evaluated at the left-out ones as well.
    std::vector<std::vector<double>> basis;
    for (std::size_t c = 0; c < a.size() && basis.size() < terms; ++c) {
      std::vector<double> v = a[c];
      double norm0 = 0.0;
      for (std::size_t i = 0; i < n; ++i)
        if (kept[i]) norm0 += v[i] * v[i];
      if (norm0 == 0.0) continue;
      for (int pass = 0; pass < 2; ++pass)
        for (const std::vector<double>& u : basis) {
          double dot = 0.0;
          for (std::size_t i = 0; i < n; ++i)
            if (kept[i]) dot += u[i] * v[i];
          for (std::size_t i = 0; i < n; ++i) v[i] -= dot * u[i];
        }
      double norm = 0.0;
      for (std::size_t i = 0; i < n; ++i)
        if (kept[i]) norm += v[i] * v[i];
      if (norm <= 1e-18 * norm0) continue;
      norm = std::sqrt(norm);
      for (double& x : v) x /= norm;
      basis.push_back(std::move(v));
    }
    for (const std::vector<double>& u : basis) {
      double dn = 0.0, de = 0.0;
      for (std::size_t i = 0; i < n; ++i)
        if (kept[i]) {
          dn += u[i] * checked[i].offset.north;
          de += u[i] * checked[i].offset.east;
        }
      for (std::size_t i = 0; i < n; ++i) {
        trend_north[i] += dn * u[i];
        trend_east[i] += de * u[i];
        if (kept[i]) leverage[i] += u[i] * u[i];
      }
    }
  };
  // The horizontal residual of reading i from the trend of the others (leave-one-out for a
  // kept reading; a left-out one is not in the trend). None when the others cannot predict it.
  const auto residual = [&](std::size_t i) -> std::optional<double> {
    const double e = std::hypot(checked[i].offset.north - trend_north[i],
                                checked[i].offset.east - trend_east[i]);
    if (!kept[i]) return e;
    if (leverage[i] > 1.0 - 1e-9) return std::nullopt;
    return e / (1.0 - leverage[i]);
  };
  for (;;) {
    refit();
    std::optional<std::size_t> worst;
    double worst_w = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      if (!kept[i] || leverage[i] > 1.0 - 1e-9) continue;
      const double w = std::hypot(checked[i].offset.north - trend_north[i],
                                  checked[i].offset.east - trend_east[i]) /
                       std::sqrt(1.0 - leverage[i]);
      if (!worst || w > worst_w) {
        worst = i;
        worst_w = w;
      }
    }
    if (!worst || in <= 2) break;
    const std::optional<double> e = residual(*worst);
    if (!e || *e <= options.far_reading) break;
    kept[*worst] = false;
    --in;
  }
  for (std::size_t i = 0; i < n; ++i) {
    // A leg with a single reading of a known station has no trend: its raw offset is compared.
    const std::optional<double> e =
        n == 1 ? std::optional<double>(checked[i].offset.horizontal()) : residual(i);
    if (!e || *e <= options.far_reading) continue;
    const Checked& c = checked[i];
    add_warning(warnings, WarningKind::FarReading, c.reading->line, c.reading->sequence,
                c.reading->ssn,
                fmt::format("the reading of station {} in leg {} lies {:.1f} m from its *80* "
                            "position after the leg's drift there is removed (its offset "
                            "{:.1f} m north, {:.1f} m east, of which the trend of the leg's "
                            "other readings gives {:.1f} m north, {:.1f} m east), more than "
                            "FARREADING = {:g} m: a wrong station number?",
                            station_words(*c.station), leg.number, *e, c.offset.north,
                            c.offset.east, trend_north[i], trend_east[i], options.far_reading));
  }
}

void station_warnings(const Deck& deck, const StationIndex& stations,
                      const DeckCheckOptions& options, std::vector<DeckWarning>& warnings) {
  const Network& network = deck.network;
  std::map<int, std::set<int>> legs_of;  // SSN -> leg numbers reading it
  // Where each station is: the `*80*` position, or for a new point its first reading less
  // the leg's drift there.
  std::map<int, Position> where;
  for (const Station& s : network.stations)
    if (s.known) where[s.ssn] = {s.latitude, s.longitude};
  for (const Leg& leg : network.legs)
    for (std::size_t r = 0; r < leg.readings.size(); ++r) {
      const Reading& reading = leg.readings[r];
      legs_of[reading.ssn].insert(leg.number);
      if (!where.count(reading.ssn))
        where[reading.ssn] = drift_corrected(network, stations, leg, r);
    }

  // The stations with a position, by latitude: a new point is compared only with those whose
  // latitude alone leaves them within the screen below (its north offset is at least the
  // latitude difference times the meridian radius at the equator, the least), so that a deck of
  // many new points is not a comparison of every pair. The band is widened by a part in a million
  // against rounding.
  const double screen = 2.0 * options.near_station + 1000.0;
  const double screen_latitude = screen / deck.ellipsoid.metres_per_radian(0.0).latitude;
  std::vector<std::pair<double, std::size_t>> by_latitude;
  for (std::size_t i = 0; i < network.stations.size(); ++i)
    if (const auto at = where.find(network.stations[i].ssn); at != where.end())
      by_latitude.emplace_back(at->second.latitude, i);
  std::sort(by_latitude.begin(), by_latitude.end());

  for (const Station& s : network.stations) {
    if (s.known) {
      if (!legs_of.count(s.ssn))
        add_warning(warnings, WarningKind::UnobservedStation, s.line, s.sequence, s.ssn,
                    fmt::format("station {} is read by no leg; it is left out of the "
                                "adjustment",
                                station_words(s)));
      continue;
    }
    const std::set<int>& legs = legs_of[s.ssn];
    if (legs.size() == 1)
      add_warning(warnings, WarningKind::NewStationOneLeg, s.line, s.sequence, s.ssn,
                  fmt::format("new station {} is read in leg {} only: nothing checks its "
                              "position (a mistyped station number?)",
                              s.ssn, *legs.begin()));
    // The nearest other station: a new point a few metres from another one is most likely
    // that station under a mistyped number.
    const Position here = where[s.ssn];
    const Station* nearest = nullptr;
    std::size_t nearest_index = 0;
    double nearest_distance = 0.0;
    const auto from = std::lower_bound(
        by_latitude.begin(), by_latitude.end(),
        std::pair<double, std::size_t>{here.latitude - 1.000001 * screen_latitude, 0});
    for (auto c = from;
         c != by_latitude.end() && c->first <= here.latitude + 1.000001 * screen_latitude; ++c) {
      const Station& other = network.stations[c->second];
      if (other.ssn == s.ssn) continue;
      const Position there = where[other.ssn];
      // The plane offset screens out the far stations cheaply (a grid of new points would
      // otherwise cost a geodesic for every pair).
      if (offset(deck.ellipsoid, here.latitude, here.longitude, 0.0, there.latitude,
                 there.longitude, 0.0)
              .horizontal() > screen)
        continue;
      const double d = geodesic_distance(deck.ellipsoid, here.latitude, here.longitude,
                                         there.latitude, there.longitude);
      // Of equal distances the first station of the deck, whatever the latitudes' order.
      if (!nearest || d < nearest_distance ||
          (d == nearest_distance && c->second < nearest_index)) {
        nearest = &other;
        nearest_index = c->second;
        nearest_distance = d;
      }
    }
    if (nearest && nearest_distance <= options.near_station)
      add_warning(warnings, WarningKind::NewStationNearStation, s.line, s.sequence, s.ssn,
                  fmt::format("new station {} lies {:.2f} m from station {} (its reading "
                              "less the leg's drift there): the same point under a mistyped "
                              "number?",
                              s.ssn, nearest_distance, station_words(*nearest)));
  }

  for (const Leg& leg : network.legs) far_reading_warnings(deck, stations, options, leg, warnings);
}

}  // namespace

std::string to_string(WarningKind kind) {
  switch (kind) {
    case WarningKind::NewStationOneLeg:
      return "new_station_one_leg";
    case WarningKind::NewStationNearStation:
      return "new_station_near_station";
    case WarningKind::FarReading:
      return "far_reading";
    case WarningKind::UnobservedStation:
      return "unobserved_station";
  }
  return "?";
}

std::string card_reference(int line, const std::string& sequence) {
  return sequence.empty() ? fmt::format("deck line {}, no sequence number", line)
                          : fmt::format("deck line {}, sequence {}", line, sequence);
}

double RunComparison::horizontal() const {
  return std::hypot(north, east);
}

DeckChecks check_deck(const Deck& deck, const DeckCheckOptions& options) {
  DeckChecks checks;
  const StationIndex stations(deck.network);
  checks.closures = leg_closures(deck, stations, checks.legs_without_closure);
  checks.run_comparisons = run_comparisons(deck);
  station_warnings(deck, stations, options, checks.warnings);
  std::stable_sort(
      checks.warnings.begin(), checks.warnings.end(),
      [](const DeckWarning& a, const DeckWarning& b) { return a.deck_line < b.deck_line; });
  checks.unobserved = unobserved_stations(deck.network);
  return checks;
}

std::string likely_divergence_cause(const DeckChecks& checks, double far_reading) {
  std::vector<int> lines;
  for (const DeckWarning& w : checks.warnings)
    if (w.kind == WarningKind::FarReading) lines.push_back(w.deck_line);
  if (lines.empty())
    return fmt::format(
        "no reading lies farther than FARREADING = {:g} m from its station once its leg's "
        "drift is removed (section 1): look at the largest corrections of section 4",
        far_reading);
  constexpr std::size_t kNamed = 10;  // the summary stays one line or two
  std::string named = fmt::format(
      "{}", fmt::join(lines.begin(), lines.begin() + std::min(lines.size(), kNamed), ", "));
  if (lines.size() > kNamed) named += fmt::format(" and {} more", lines.size() - kNamed);
  return fmt::format(
      "the reading{} on deck line{} {}, farther than FARREADING = {:g} m from {} station{} once "
      "{} leg's drift is removed (section 1): correct or remove {}, then adjust again",
      lines.size() == 1 ? "" : "s", lines.size() == 1 ? "" : "s", named, far_reading,
      lines.size() == 1 ? "its" : "their", lines.size() == 1 ? "" : "s",
      lines.size() == 1 ? "its" : "each", lines.size() == 1 ? "it" : "them");
}

DeckCheckOptions deck_check_options(const Deck& deck) {
  DeckCheckOptions options;
  options.far_reading = deck.options.far_reading;
  return options;
}

std::vector<int> unobserved_stations(const Network& network) {
  std::set<int> read;
  for (const Leg& leg : network.legs)
    for (const Reading& r : leg.readings) read.insert(r.ssn);
  std::vector<int> unobserved;
  for (const Station& s : network.stations)
    if (s.known && !read.count(s.ssn)) unobserved.push_back(s.ssn);
  return unobserved;
}

Deck without_unobserved_stations(const Deck& deck) {
  const std::vector<int> unobserved = unobserved_stations(deck.network);
  if (unobserved.empty()) return deck;
  const std::set<int> drop(unobserved.begin(), unobserved.end());
  Deck adjusted = deck;
  std::erase_if(adjusted.network.stations,
                [&drop](const Station& s) { return drop.count(s.ssn) != 0; });
  std::erase_if(adjusted.network.held,
                [&drop](const HeldStation& h) { return drop.count(h.ssn) != 0; });
  return adjusted;
}

}  // namespace inertc
