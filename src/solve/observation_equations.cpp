#include "inertc/solve/observation_equations.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <utility>

#include "inertc/deck/angle.hpp"

namespace inertc {

UnknownIndex::UnknownIndex(std::size_t station_count, const Allocation& allocation)
    : station_count_(station_count) {
  for (std::size_t s = 0; s < station_count; ++s)
    for (int c = 0; c < 3; ++c)
      unknowns_.push_back({Unknown::Kind::StationCoordinate, s, static_cast<Component>(c), 0, 0});
  for (int category = 0; category < kCategories; ++category) {
    parameter_offset_[category] = static_cast<int>(unknowns_.size());
    for (int k = 1; k <= allocation.count(category); ++k)
      unknowns_.push_back({Unknown::Kind::Parameter, 0, Component::Latitude, category, k});
  }
}

namespace {

std::map<int, std::size_t> station_by_ssn(const Network& network) {
  std::map<int, std::size_t> map;
  for (std::size_t i = 0; i < network.stations.size(); ++i) map[network.stations[i].ssn] = i;
  return map;
}

std::size_t station_of(const std::map<int, std::size_t>& map, int ssn) {
  const auto it = map.find(ssn);
  if (it == map.end()) throw std::logic_error("SSN " + std::to_string(ssn) + " has no station");
  return it->second;
}

// Seconds from the leg's first reading to t0 (negative or zero): 0 with T0=LEG; with T0=RUN
// the run's first leg started that much earlier.
double leg_time_offset(const Network& network, const Leg& leg, TimeOrigin origin) {
  if (origin == TimeOrigin::Leg) return 0.0;
  const Run& run = network.run_of(leg);
  const Leg& first = network.legs[run.legs.front()];
  return leg.start_epoch() - first.start_epoch();
}

void add_leg(const Deck& deck, const UnknownIndex& index, std::size_t leg_index,
             const std::map<int, std::size_t>& stations, std::vector<Observation>& out) {
  const Network& network = deck.network;
  const Leg& leg = network.legs[leg_index];
  const double offset = leg_time_offset(network, leg, deck.options.t0);
  const Ellipsoid& ellipsoid = deck.ellipsoid;
  const ObservationModel& model = observation_model(deck.options.model);
  const double sds[3] = {deck.options.sd_latitude, deck.options.sd_longitude,
                         deck.options.sd_height};
  for (std::size_t r = 0; r + 1 < leg.readings.size(); ++r) {
    const Reading& ri = leg.readings[r];
    const Reading& rj = leg.readings[r + 1];
    const MetresPerRadian radii = ellipsoid.metres_per_radian(0.5 * (ri.latitude + rj.latitude));
    const double metres[3] = {radii.latitude, radii.longitude, 1.0};
    const double shown[3] = {rj.latitude - ri.latitude,
                             longitude_difference(rj.longitude, ri.longitude),
                             rj.elevation - ri.elevation};
    for (int c = 0; c < 3; ++c) {
      Observation o;
      o.kind = ObservationKind::InertialDifference;
      o.component = static_cast<Component>(c);
      o.leg = leg_index;
      o.from = r;
      o.to = r + 1;
      o.station_from = station_of(stations, ri.ssn);
      o.station_to = station_of(stations, rj.ssn);
      o.t_from = ri.time + offset;
      o.t_to = rj.time + offset;
      for (int k = 0; k < 3; ++k) {
        const int category = kParametersOfComponent[c][k];
        const auto number = deck.allocation.parameter(leg_index, category);
        o.parameters[k] = number ? index.parameter(category, *number) : -1;
      }
      o.observed = shown[c];
      o.metres_per_unit = metres[c];
      o.sd = sds[c] / metres[c];
      o.line = rj.line;
      o.model = &model;
      out.push_back(o);
    }
  }
}

void add_held(const Deck& deck, const UnknownIndex& index,
              const std::map<int, std::size_t>& stations, std::vector<Observation>& out) {
  for (const HeldStation& held : deck.network.held) {
    const std::size_t s = station_of(stations, held.ssn);
    const Station& station = deck.network.stations[s];
    const MetresPerRadian radii = deck.ellipsoid.metres_per_radian(station.latitude);
    const double metres[3] = {radii.latitude, radii.longitude, 1.0};
    const double values[3] = {station.latitude, station.longitude, station.elevation};
    const double sds[3] = {held.latitude_sd(), held.longitude_sd(), held.elevation_sd(station)};
    for (int c = 0; c < 3; ++c) {
      Observation o;
      o.kind = ObservationKind::HeldCoordinate;
      o.component = static_cast<Component>(c);
      o.station_to = s;
      o.unknown = index.station(s, o.component);
      o.observed = values[c];
      o.metres_per_unit = metres[c];
      o.sd = sds[c] / metres[c];
      o.line = held.line;
      out.push_back(o);
    }
  }
}

void add_weights(const Deck& deck, const UnknownIndex& index, std::vector<Observation>& out) {
  for (const ParameterWeight& w : deck.weights) {
    const int count = deck.allocation.count(w.category);
    const int first = w.number.value_or(1);
    const int last = w.number.value_or(count);
    if (first < 1 || last > count)
      throw std::logic_error("*PW* on line " + std::to_string(w.line) +
                             " names a parameter that does not exist");
    for (int k = first; k <= last; ++k) {
      Observation o;
      o.kind = ObservationKind::ParameterWeight;
      o.unknown = index.parameter(w.category, k);
      o.observed = w.value;
      o.sd = w.sd;
      o.line = w.line;
      out.push_back(o);
    }
  }
}

void add_partial(LinearisedRow& row, int unknown, double partial) {
  for (int k = 0; k < row.size; ++k)
    if (row.unknowns[k] == unknown) {
      row.partials[k] += partial;
      return;
    }
  row.unknowns[row.size] = unknown;
  row.partials[row.size] = partial;
  ++row.size;
}

ParametersPresent present_parameters(const Observation& o) {
  return {o.parameters[0] >= 0, o.parameters[1] >= 0, o.parameters[2] >= 0};
}

// The coordinates a difference row involves: its own component first, then the others the
// model makes it depend on.
std::array<Component, 3> coordinate_order(Component own) {
  switch (own) {
    case Component::Latitude:
      return {Component::Latitude, Component::Longitude, Component::Elevation};
    case Component::Longitude:
      return {Component::Longitude, Component::Latitude, Component::Elevation};
    case Component::Elevation:
      break;
  }
  return {Component::Elevation, Component::Latitude, Component::Longitude};
}

// The model's value and derivatives, placed on the unknowns of both stations and the three S.
LinearisedRow linearise_difference(const Observation& o, const Eigen::VectorXd& x) {
  const int i = static_cast<int>(3 * o.station_from);
  const int j = static_cast<int>(3 * o.station_to);
  const TimedPosition from{x[i], x[i + 1], x[i + 2], o.t_from};
  const TimedPosition to{x[j], x[j + 1], x[j + 2], o.t_to};
  ComponentParameters s{};
  for (int k = 0; k < 3; ++k) s[k] = o.parameters[k] < 0 ? 0.0 : x[o.parameters[k]];
  const ModelledDifference d = o.model->difference(o.component, s, from, to);
  const ParametersPresent present = present_parameters(o);
  LinearisedRow row;
  row.value = d.value;
  for (const Component c : coordinate_order(o.component)) {
    if (!o.model->involves(o.component, c, present)) continue;
    const int k = static_cast<int>(c);
    add_partial(row, i + k, d.d_from[k]);
    add_partial(row, j + k, d.d_to[k]);
  }
  for (int k = 0; k < 3; ++k)
    if (present[k]) add_partial(row, o.parameters[k], d.d_parameters[k]);
  return row;
}

}  // namespace

std::vector<Observation> observations(const Deck& deck, const UnknownIndex& index) {
  const auto stations = station_by_ssn(deck.network);
  std::vector<Observation> out;
  for (std::size_t leg = 0; leg < deck.network.legs.size(); ++leg)
    add_leg(deck, index, leg, stations, out);
  add_held(deck, index, stations, out);
  add_weights(deck, index, out);
  return out;
}

Eigen::VectorXd initial_values(const Network& network, const UnknownIndex& index) {
  Eigen::VectorXd x = Eigen::VectorXd::Zero(index.size());
  for (std::size_t s = 0; s < network.stations.size(); ++s) {
    x[index.station(s, Component::Latitude)] = network.stations[s].latitude;
    x[index.station(s, Component::Longitude)] = network.stations[s].longitude;
    x[index.station(s, Component::Elevation)] = network.stations[s].elevation;
  }
  return x;
}

LinearisedRow linearise(const Observation& observation, const Eigen::VectorXd& x) {
  if (observation.kind == ObservationKind::InertialDifference)
    return linearise_difference(observation, x);
  LinearisedRow row;
  row.value = x[observation.unknown];
  add_partial(row, observation.unknown, 1.0);
  return row;
}

double evaluate(const Observation& observation, const Eigen::VectorXd& x) {
  return linearise(observation, x).value;
}

double LinearisedSystem::weighted_square_sum() const {
  double sum = 0.0;
  for (std::size_t i = 0; i < weights.size(); ++i) {
    const double v = misclosures[static_cast<Eigen::Index>(i)];
    sum += weights[i] * v * v;
  }
  return sum;
}

LinearisedSystem linearised_system(const std::vector<Observation>& observations,
                                   std::vector<double> weights, const Eigen::VectorXd& x) {
  if (weights.size() != observations.size())
    throw std::invalid_argument("one weight per observation expected");
  LinearisedSystem system;
  system.weights = std::move(weights);
  system.rows.reserve(observations.size());
  system.misclosures.resize(static_cast<Eigen::Index>(observations.size()));
  for (std::size_t i = 0; i < observations.size(); ++i) {
    system.rows.push_back(linearise(observations[i], x));
    system.misclosures[static_cast<Eigen::Index>(i)] =
        system.rows.back().value - observations[i].observed;
  }
  return system;
}

namespace {

// The structural unknowns of an observation appended to `out`, unsorted, perhaps repeated.
void append_unknowns(const Observation& observation, std::vector<int>& out) {
  if (observation.kind != ObservationKind::InertialDifference) {
    out.push_back(observation.unknown);
    return;
  }
  const int i = static_cast<int>(3 * observation.station_from);
  const int j = static_cast<int>(3 * observation.station_to);
  const ParametersPresent present = present_parameters(observation);
  for (const Component c : coordinate_order(observation.component))
    if (observation.model->involves(observation.component, c, present))
      out.insert(out.end(), {i + static_cast<int>(c), j + static_cast<int>(c)});
  for (int p : observation.parameters)
    if (p >= 0) out.push_back(p);
}

}  // namespace

std::vector<int> row_pattern(const Observation& observation) {
  std::vector<int> pattern;
  append_unknowns(observation, pattern);
  std::sort(pattern.begin(), pattern.end());
  pattern.erase(std::unique(pattern.begin(), pattern.end()), pattern.end());
  return pattern;
}

std::vector<std::vector<std::size_t>> difference_rows(const std::vector<Observation>& observations,
                                                      std::size_t legs) {
  std::vector<std::vector<std::size_t>> rows(legs);
  for (std::size_t i = 0; i < observations.size(); ++i) {
    const Observation& o = observations[i];
    if (o.kind != ObservationKind::InertialDifference || o.component != Component::Latitude)
      continue;
    auto& leg = rows[o.leg];
    if (leg.size() <= o.from) leg.resize(o.from + 1, observations.size());
    leg[o.from] = i;
  }
  return rows;
}

std::vector<std::vector<int>> reading_couplings(const std::vector<Observation>& observations) {
  std::size_t legs = 0;
  for (const Observation& o : observations)
    if (o.kind == ObservationKind::InertialDifference) legs = std::max(legs, o.leg + 1);
  const std::size_t none = observations.size();  // difference_rows' filler
  std::vector<std::vector<int>> couplings;
  for (const auto& leg : difference_rows(observations, legs))
    for (std::size_t r = 0; r < leg.size(); ++r) {
      if (r + 1 == leg.size() && r > 0) break;  // the last difference: coupled with the one before
      std::vector<int> u;
      for (std::size_t k : {leg[r], r + 1 < leg.size() ? leg[r + 1] : none}) {
        if (k == none) continue;
        for (std::size_t c = 0; c < 3; ++c) append_unknowns(observations[k + c], u);
      }
      std::sort(u.begin(), u.end());
      u.erase(std::unique(u.begin(), u.end()), u.end());
      couplings.push_back(std::move(u));
    }
  return couplings;
}

}  // namespace inertc
