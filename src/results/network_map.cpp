#include "inertc/results/network_map.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace inertc {

const char* role_name(StationRole role) {
  switch (role) {
    case StationRole::Held:
      return "held";
    case StationRole::Known:
      return "known";
    case StationRole::New:
      return "new";
  }
  return "known";
}

NetworkMap network_map(const Deck& deck, const AdjustmentResult& result,
                       const AccuracyAnalysis& accuracy,
                       const std::vector<StationQuality>& quality) {
  const Network& network = deck.network;
  NetworkMap map;
  map.title = deck.title;
  map.scheme = deck.scheme_code();
  map.ellipsoid = deck.ellipsoid;
  map.converged = result.converged;
  map.ellipses =
      quality.empty() ? confidence_level(deck.options, result) : quality.front().quality.level;

  const std::vector<AdjustedStation> adjusted = adjusted_stations(deck, result);
  for (std::size_t s = 0; s < adjusted.size(); ++s) {
    MapStation station;
    station.adjusted = adjusted[s];
    station.quality = quality.at(s).quality;
    station.state_code = network.stations[s].state_code;
    if (adjusted[s].is_new)
      station.role = StationRole::New;
    else if (adjusted[s].held)
      station.role = StationRole::Held;
    map.stations.push_back(std::move(station));
  }

  const StationIndex stations(network);
  for (std::size_t l = 0; l < network.legs.size(); ++l) {
    const Leg& leg = network.legs[l];
    MapLeg m{leg.number,         leg.run, leg.date, leg.direction, is_forward_leg(network, l), {},
             leg.readings.size()};
    for (const Reading& r : leg.readings) {
      const std::optional<std::size_t> s = stations.find(r.ssn);
      if (s && (m.stations.empty() || m.stations.back() != *s)) m.stations.push_back(*s);
    }
    map.legs.push_back(std::move(m));
  }

  for (std::size_t i = 0; i < accuracy.lines.size(); ++i) {
    const LineResult& line = accuracy.lines[i];
    MapLine m{line.line.from, line.line.to, line.accuracy, {}, false, false};
    if (accuracy.summary) {
      m.weakest_propagated = accuracy.summary->propagated.line == i;
      m.weakest_shift = accuracy.summary->from_shift.line == i;
    }
    map.lines.push_back(std::move(m));
  }
  for (const UnevaluatedLine& line : accuracy.unevaluated)
    map.lines.push_back({line.line.from, line.line.to, std::nullopt, line.reason, false, false});
  map.summary = accuracy.summary;
  if (map.summary) {
    const AccuracySummary& s = *map.summary;
    map.fgcc = (s.from_shift.accuracy < s.propagated.accuracy ? s.from_shift : s.propagated).fgcc;
  }
  return map;
}

void add_quality_control(NetworkMap& map, const DeckChecks& checks,
                         const std::vector<Suspect>& suspects) {
  const auto station = [&map](int ssn) -> MapStation* {
    for (MapStation& s : map.stations)
      if (s.adjusted.ssn == ssn) return &s;
    return nullptr;  // an unobserved station, left out of the adjustment
  };
  for (const DeckWarning& w : checks.warnings)
    if (MapStation* s = station(w.ssn)) s->warnings.push_back(w.message);
  for (const Suspect& x : suspects)
    if (MapStation* s = station(x.ssn))
      s->suspects.push_back({x.line, x.sequence, x.leg_number, x.round, x.statistic, x.critical,
                             x.blunder[0], x.blunder[1], x.blunder[2]});
}

NetworkMap on_wgs84(NetworkMap map, int source_epsg) {
  std::vector<GeographicPosition> positions;
  positions.reserve(map.stations.size());
  for (const MapStation& s : map.stations)
    positions.push_back({s.adjusted.latitude, s.adjusted.longitude});
  const Wgs84Positions moved = to_wgs84(source_epsg, positions);
  for (std::size_t k = 0; k < map.stations.size(); ++k) {
    map.stations[k].adjusted.latitude = moved.positions[k].latitude;
    map.stations[k].adjusted.longitude = moved.positions[k].longitude;
  }
  map.wgs84 =
      MapTransformation{source_epsg, map.ellipsoid.name(), moved.operations, moved.accuracy_m};
  map.ellipsoid = Ellipsoid("WGS 84", 6378137.0, 298.257223563);
  return map;
}

std::string operations_text(const MapTransformation& t) {
  std::string text;
  for (const std::string& o : t.operations) text += (text.empty() ? "" : "; ") + o;
  return text;
}

std::string datum_note(const NetworkMap& map) {
  if (!map.wgs84) return "positions on the deck's datum, not transformed to WGS 84";
  const MapTransformation& t = *map.wgs84;
  if (t.source_epsg == 4326) return "positions on WGS 84, the deck's datum";
  return fmt::format("positions carried from {} (EPSG:{}) to WGS 84 by PROJ {}: {}, {}",
                     t.source_datum, t.source_epsg, proj_release(), operations_text(t),
                     t.accuracy_m ? fmt::format("stated accuracy {} m", *t.accuracy_m)
                                  : std::string("accuracy not stated"));
}

}  // namespace inertc
