#include "inertc/adjustment/adjustment_report.hpp"

#include <algorithm>
#include <cmath>

#include "inertc/adjustment/adjustment.hpp"
#include "inertc/deck/angle.hpp"

namespace inertc {

namespace {

bool is_held(const Network& network, int ssn) {
  return std::any_of(network.held.begin(), network.held.end(),
                     [ssn](const HeldStation& h) { return h.ssn == ssn; });
}

}  // namespace

std::optional<double> AdjustedParameter::normalized() const {
  if (sd <= 0.0) return std::nullopt;
  return value / sd;
}

std::vector<AdjustedStation> adjusted_stations(const Deck& deck, const AdjustmentResult& result) {
  const Network& network = deck.network;
  std::vector<AdjustedStation> rows;
  rows.reserve(network.stations.size());
  for (std::size_t s = 0; s < network.stations.size(); ++s) {
    const Station& station = network.stations[s];
    const auto unknown = [&](Component c) { return result.unknowns.station(s, c); };
    const int lat = unknown(Component::Latitude);
    const int lon = unknown(Component::Longitude);
    const int up = unknown(Component::Elevation);
    AdjustedStation row;
    row.index = s;
    row.ssn = station.ssn;
    row.name = station.name;
    row.latitude = result.values[lat];
    // An adjusted longitude may step past 180°; it is printed and exported within (-180, 180].
    row.longitude = longitude_difference(result.values[lon], 0.0);
    row.elevation = result.values[up];
    const MetresPerRadian radii = deck.ellipsoid.metres_per_radian(row.latitude);
    row.shift_north = (row.latitude - result.initial[lat]) * radii.latitude;
    row.shift_east = longitude_difference(row.longitude, result.initial[lon]) * radii.longitude;
    row.shift_up = row.elevation - result.initial[up];
    row.sd_north = result.standard_deviations[lat] * radii.latitude;
    row.sd_east = result.standard_deviations[lon] * radii.longitude;
    row.sd_up = result.standard_deviations[up];
    row.held = is_held(network, station.ssn);
    row.is_new = !station.known;
    rows.push_back(std::move(row));
  }
  return rows;
}

std::vector<AdjustedParameter> adjusted_parameters(const Deck& deck,
                                                   const AdjustmentResult& result) {
  std::vector<AdjustedParameter> rows;
  for (int k = result.unknowns.station_unknowns(); k < result.unknowns.size(); ++k) {
    const Unknown& u = result.unknowns[k];
    AdjustedParameter row;
    row.unknown = k;
    row.category = u.category;
    row.number = u.number;
    row.value = result.values[k];
    row.sd = result.standard_deviations[k];
    for (const std::size_t leg : deck.allocation.legs_using(u.category, u.number))
      row.legs.push_back(deck.network.legs[leg].number);
    rows.push_back(std::move(row));
  }
  return rows;
}

std::vector<ObservationReport> observation_reports(const Deck& deck,
                                                   const AdjustmentResult& result) {
  const Network& network = deck.network;
  std::vector<ObservationReport> rows;
  rows.reserve(result.observations.size());
  for (std::size_t i = 0; i < result.observations.size(); ++i) {
    const Observation& o = result.observations[i];
    const ObservationResult& r = result.residuals[i];
    ObservationReport row;
    row.number = static_cast<int>(i) + 1;
    row.kind = o.kind;
    row.component = o.component;
    row.line = o.line;
    switch (o.kind) {
      case ObservationKind::InertialDifference:
        row.leg = network.legs[o.leg].number;
        row.from = network.stations[o.station_from].ssn;
        row.to = network.stations[o.station_to].ssn;
        break;
      case ObservationKind::HeldCoordinate:
        row.to = network.stations[o.station_to].ssn;
        break;
      case ObservationKind::ParameterWeight:
        row.category = result.unknowns[o.unknown].category;
        row.parameter = result.unknowns[o.unknown].number;
        break;
    }
    row.observed = o.observed;
    row.computed = r.computed;
    row.metres_per_unit = o.metres_per_unit;
    row.v = r.residual * o.metres_per_unit;
    row.sd_v = r.residual_sd * o.metres_per_unit;
    row.redundancy = r.redundancy;
    if (r.redundancy >= kNoRedundancy && row.sd_v > 0.0) row.v_over_sd = row.v / row.sd_v;
    rows.push_back(std::move(row));
  }
  return rows;
}

ObservationCounts count_observations(const AdjustmentResult& result) {
  ObservationCounts counts;
  for (const Observation& o : result.observations) switch (o.kind) {
      case ObservationKind::InertialDifference:
        ++counts.inertial_differences;
        break;
      case ObservationKind::HeldCoordinate:
        ++counts.held_coordinates;
        break;
      case ObservationKind::ParameterWeight:
        ++counts.parameter_weights;
        break;
    }
  return counts;
}

}  // namespace inertc
