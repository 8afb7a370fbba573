#include "inertc/simulator/error_model.hpp"

#include <cmath>
#include <map>
#include <numbers>
#include <stdexcept>
#include <tuple>

#include "inertc/deck/allocation.hpp"
#include "inertc/deck/angle.hpp"
#include "inertc/deck/ellipsoid.hpp"
#include "inertc/deck/network.hpp"
#include "inertc/simulator/simulator.hpp"

namespace inertc {

namespace {

/// Plane waves per component of a field with the given amplitude and wavelength: six waves of
/// random direction and phase, wavelengths 0.7-1.3 times the nominal one, scaled so that the
/// field's standard deviation over the plane is `amplitude`.
std::vector<FieldWave> draw_waves(double amplitude, double wavelength, NormalSource& normal) {
  constexpr int kWaves = 6;
  std::vector<FieldWave> waves;
  if (amplitude <= 0.0) return waves;
  // Each cos() has variance 1/2 over the plane, so kWaves of them sum to kWaves/2.
  const double a = amplitude / std::sqrt(0.5 * kWaves);
  for (int w = 0; w < kWaves; ++w) {
    // Uniform deviates from normal ones (the source gives normals only): Φ(z) is uniform.
    auto uniform = [&normal] { return 0.5 * std::erfc(-normal.next() / std::numbers::sqrt2); };
    const double azimuth = 2.0 * std::numbers::pi * uniform();
    const double length = wavelength * (0.7 + 0.6 * uniform());
    const double k = 2.0 * std::numbers::pi / length;
    waves.push_back(
        {k * std::cos(azimuth), k * std::sin(azimuth), 2.0 * std::numbers::pi * uniform(), a});
  }
  return waves;
}

PositionField draw_field(const ErrorModel& model, const Network& network,
                         const Ellipsoid& ellipsoid, NormalSource& normal) {
  PositionField field;
  if (!network.stations.empty()) {
    field.origin_latitude = network.stations.front().latitude;
    field.origin_longitude = network.stations.front().longitude;
  }
  const MetresPerRadian metres = ellipsoid.metres_per_radian(field.origin_latitude);
  field.metres_per_radian_north = metres.latitude;
  field.metres_per_radian_east = metres.longitude;
  field.waves[0] = draw_waves(model.field_horizontal, model.field_wavelength, normal);
  field.waves[1] = draw_waves(model.field_horizontal, model.field_wavelength, normal);
  field.waves[2] = draw_waves(model.field_vertical, model.field_wavelength, normal);
  return field;
}

/// One deviate per key, drawn on first use, in the order the legs ask for them.
class DeviateTable {
 public:
  template <typename Key>
  double get(const Key& key, double sd, std::map<Key, double>& table, NormalSource& normal) {
    auto it = table.find(key);
    if (it == table.end()) it = table.emplace(key, normal.next(sd)).first;
    return it->second;
  }
};

/// The deviation of each leg's S1..S9 from the truth scheme's values: heading within the day,
/// run and leg deviates, each in multiples of the category's spread.
std::vector<SystemParameters> draw_leg_offsets(const ErrorModel& model, const Network& network,
                                               const SystemParameters& spreads,
                                               NormalSource& normal) {
  std::map<std::tuple<long, int, int>, double> by_heading;  // day, axis, category
  std::map<std::pair<int, int>, double> by_run;             // run, category
  DeviateTable table;
  std::vector<SystemParameters> offsets;
  for (const Leg& leg : network.legs) {
    SystemParameters offset{};
    for (int c = 0; c < 9; ++c) {
      const auto g = static_cast<std::size_t>(kGroupOfCategory[static_cast<std::size_t>(c)]);
      const double spread = spreads[static_cast<std::size_t>(c)];
      double d = 0.0;
      // A heading error changes sign with the heading: it is drawn once per day and axis of
      // travel, + for north and east, - for south and west, so that the mean of a forward and
      // a reverse leg is free of it (it shows in their disagreement, not in the positions).
      if (model.heading_variation[g] > 0.0) {
        const bool ns = north_south(leg.direction);
        const double sign =
            leg.direction == Direction::North || leg.direction == Direction::East ? 1.0 : -1.0;
        d += sign * table.get(std::tuple{leg.date.days_since_epoch(), ns ? 0 : 1, c},
                              model.heading_variation[g] * spread, by_heading, normal);
      }
      if (model.run_variation[g] > 0.0)
        d += table.get(std::pair{leg.run, c}, model.run_variation[g] * spread, by_run, normal);
      if (model.leg_variation[g] > 0.0) d += normal.next(model.leg_variation[g] * spread);
      offset[static_cast<std::size_t>(c)] = d;
    }
    offsets.push_back(offset);
  }
  return offsets;
}

/// The errors of the differences of one leg: random walk, correlated reading error and field.
std::vector<std::array<double, 3>> leg_difference_errors(const ErrorModel& model,
                                                         const PositionField& field,
                                                         const std::vector<TimedPosition>& at,
                                                         NormalSource& normal) {
  std::vector<std::array<double, 3>> errors;
  std::array<double, 3> reading{};  // the correlated reading error; 0 at the starting update
  const double rho = model.reading_correlation;
  const double innovation = std::sqrt(std::max(0.0, 1.0 - rho * rho));
  for (std::size_t k = 1; k < at.size(); ++k) {
    const double dt = std::max(0.0, at[k].time - at[k - 1].time);
    const auto f0 = field.at(at[k - 1].latitude, at[k - 1].longitude);
    const auto f1 = field.at(at[k].latitude, at[k].longitude);
    std::array<double, 3> e{};
    for (std::size_t c = 0; c < 3; ++c) {
      const double q = c < 2 ? model.random_walk_horizontal : model.random_walk_vertical;
      if (q > 0.0) e[c] += normal.next(q * std::sqrt(dt));
      if (model.reading_noise[c] > 0.0) {
        // Stationary first-order Gauss–Markov: the first reading after the update starts it.
        const double next =
            k == 1 ? normal.next(model.reading_noise[c])
                   : rho * reading[c] + innovation * normal.next(model.reading_noise[c]);
        e[c] += next - reading[c];
        reading[c] = next;
      }
      e[c] += f1[c] - f0[c];
    }
    errors.push_back(e);
  }
  return errors;
}

}  // namespace

ErrorModel ideal_errors() {
  return ErrorModel{};
}

ErrorModel thesis_errors() {
  // Fitted to the pattern of the thesis' Appendices 1-2 and Table 3 on the Arizona course with
  // --truth-scheme DDD (a random local search scored on the worst of seeds 1981, 2 and 3;
  // tests/bench/thesis_calibration.py checks the targets for any seed), rounded to two digits.
  ErrorModel m;
  m.name = "thesis";
  m.random_walk_horizontal = 0.0034;
  m.random_walk_vertical = 0.0058;
  m.reading_noise = {0.085, 0.028, 0.14};
  m.reading_correlation = 0.63;
  m.truth_spread = 0.096;
  m.heading_variation = {1.6, 1.1, 0.6};
  m.run_variation = {0.14, 0.5, 0.3};
  m.leg_variation = {0.0, 0.12, 0.048};
  m.field_horizontal = 0.44;
  m.field_vertical = 0.0;
  m.field_wavelength = 60000.0;
  m.timing_variation = 0.14;
  return m;
}

ErrorModel error_model_by_name(const std::string& name) {
  if (name == "ideal") return ideal_errors();
  if (name == "thesis") return thesis_errors();
  throw std::invalid_argument("unknown error model '" + name + "'");
}

std::vector<std::string> error_model_names() {
  return {"ideal", "thesis"};
}

namespace {

/// Every magnitude of the model by its key, for setting and listing.
std::vector<std::pair<std::string, double*>> magnitudes(ErrorModel& m) {
  std::vector<std::pair<std::string, double*>> keys{
      {"random_walk_horizontal", &m.random_walk_horizontal},
      {"random_walk_vertical", &m.random_walk_vertical},
      {"reading_noise_north", &m.reading_noise[0]},
      {"reading_noise_east", &m.reading_noise[1]},
      {"reading_noise_up", &m.reading_noise[2]},
      {"reading_correlation", &m.reading_correlation},
      {"truth_spread", &m.truth_spread}};
  for (std::size_t g = 0; g < 3; ++g) {
    const std::string n = std::to_string(g + 1);
    keys.emplace_back("heading_variation_" + n, &m.heading_variation[g]);
    keys.emplace_back("run_variation_" + n, &m.run_variation[g]);
    keys.emplace_back("leg_variation_" + n, &m.leg_variation[g]);
  }
  keys.emplace_back("field_horizontal", &m.field_horizontal);
  keys.emplace_back("field_vertical", &m.field_vertical);
  keys.emplace_back("field_wavelength", &m.field_wavelength);
  keys.emplace_back("timing_variation", &m.timing_variation);
  return keys;
}

}  // namespace

void set_error_magnitude(ErrorModel& model, const std::string& key, double value) {
  for (auto& [name, field] : magnitudes(model)) {
    if (name != key) continue;
    const bool correlation = key == "reading_correlation";
    if (!(value >= 0.0) || (correlation && !(value < 1.0)) ||
        (key == "field_wavelength" && !(value > 0.0)))
      throw std::invalid_argument("error magnitude " + key +
                                  " out of range: " + std::to_string(value));
    *field = value;
    return;
  }
  throw std::invalid_argument("unknown error magnitude '" + key + "'");
}

double error_magnitude(const ErrorModel& model, const std::string& key) {
  ErrorModel copy = model;
  for (const auto& [name, field] : magnitudes(copy))
    if (name == key) return *field;
  throw std::invalid_argument("unknown error magnitude '" + key + "'");
}

std::vector<std::string> error_magnitude_keys() {
  ErrorModel m;
  std::vector<std::string> keys;
  for (const auto& [name, field] : magnitudes(m)) keys.push_back(name);
  return keys;
}

std::array<double, 3> PositionField::at(double latitude, double longitude) const {
  const double north = (latitude - origin_latitude) * metres_per_radian_north;
  const double east = longitude_difference(longitude, origin_longitude) * metres_per_radian_east;
  std::array<double, 3> value{};
  for (std::size_t c = 0; c < 3; ++c)
    for (const FieldWave& w : waves[c])
      value[c] += w.amplitude * std::cos(w.k_north * north + w.k_east * east + w.phase);
  return value;
}

ErrorRealisation realise_errors(const ErrorModel& model, const Network& network,
                                const std::vector<std::vector<TimedPosition>>& positions,
                                const Ellipsoid& ellipsoid, const SystemParameters& spreads,
                                NormalSource& normal) {
  ErrorRealisation r;
  r.field = draw_field(model, network, ellipsoid, normal);
  r.leg_offsets = draw_leg_offsets(model, network, spreads, normal);
  for (const auto& at : positions)
    r.difference_errors.push_back(leg_difference_errors(model, r.field, at, normal));
  return r;
}

}  // namespace inertc
