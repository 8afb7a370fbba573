// The observation model (eq. 3.2): its value written out again by hand, its analytic partials
// against central finite differences of its value, its structure, and the proof that the
// simulator and the adjustment both evaluate it through the same ObservationModel.

#include <catch2/catch.hpp>
#include <cmath>
#include <map>

#include "inertc/deck/observation_model.hpp"
#include "inertc/simulator/simulator.hpp"
#include "inertc/solve/observation_equations.hpp"

using namespace inertc;

namespace {

constexpr std::array<Component, 3> kComponents{Component::Latitude, Component::Longitude,
                                               Component::Elevation};

// Parameter values of the size the thesis found (§6.1.1), so that every term counts.
const SystemParameters kS{2e-5, -3e-5, 4e-13, -1e-5, 5e-5, -2e-13, 12.0, -7.0, 3e-4};
const TimedPosition kI{0.57, -1.98, 350.0, 600.0};
const TimedPosition kJ{0.5712, -1.9765, 421.5, 1500.0};

ComponentParameters of_component(const SystemParameters& s, Component c) {
  ComponentParameters mine{};
  for (int k = 0; k < 3; ++k) mine[k] = s[kParametersOfComponent[static_cast<int>(c)][k]];
  return mine;
}

double& coordinate(TimedPosition& p, int k) {
  return k == 0 ? p.latitude : k == 1 ? p.longitude : p.elevation;
}

}  // namespace

TEST_CASE("Eq. 3.2: the values of the three components, written out again", "[model]") {
  const ObservationModel& model = observation_model(ObservationModelKind::Challstrom);
  const double dphi = kJ.latitude - kI.latitude;
  const double dlam = kJ.longitude - kI.longitude;
  const double dh = kJ.elevation - kI.elevation;
  const double dt2 = kJ.time * kJ.time - kI.time * kI.time;  // (t_j - t0)^2 - (t_i - t0)^2
  const double dt = kJ.time - kI.time;
  const CoordinateDifference d = model.differences(kS, kI, kJ);
  CHECK(d.latitude == Approx((1 + kS[0]) * dphi + kS[1] * dlam + kS[2] * dt2).epsilon(1e-15));
  CHECK(d.longitude == Approx((1 + kS[3]) * dlam + kS[4] * dphi + kS[5] * dt2).epsilon(1e-15));
  CHECK(d.elevation == Approx(dh + kS[6] * dphi + kS[7] * dlam + kS[8] * dt).epsilon(1e-15));
  // No parameters: the system shows the true differences.
  const CoordinateDifference none = model.differences({}, kI, kJ);
  CHECK(none.latitude == dphi);
  CHECK(none.longitude == dlam);
  CHECK(none.elevation == dh);
}

TEST_CASE("Eq. 3.2: analytic partials match central finite differences", "[model]") {
  const ObservationModel& model = challstrom_model();
  int nonzero = 0;
  for (const Component c : kComponents) {
    INFO(to_string(c));
    const ComponentParameters s = of_component(kS, c);
    const ModelledDifference d = model.difference(c, s, kI, kJ);
    const auto value = [&](const ComponentParameters& ps, const TimedPosition& i,
                           const TimedPosition& j) { return model.difference(c, ps, i, j).value; };
    const auto check = [&](double analytic, double numeric) {
      const double scale = std::max(std::abs(numeric), std::abs(analytic));
      CHECK(std::abs(numeric - analytic) <= 1e-7 * scale + 1e-13);
      if (analytic != 0.0) ++nonzero;
    };
    for (int k = 0; k < 3; ++k) {  // coordinates of both readings: 1e-7 rad, 1e-3 m
      const double h = k == 2 ? 1e-3 : 1e-7;
      TimedPosition ip = kI, im = kI, jp = kJ, jm = kJ;
      coordinate(ip, k) += h;
      coordinate(im, k) -= h;
      coordinate(jp, k) += h;
      coordinate(jm, k) -= h;
      check(d.d_from[k], (value(s, ip, kJ) - value(s, im, kJ)) / (2 * h));
      check(d.d_to[k], (value(s, kI, jp) - value(s, kI, jm)) / (2 * h));
    }
    for (int k = 0; k < 3; ++k) {  // the three parameters: 1e-3 of their size
      const double h = 1e-3 * std::abs(s[k]);
      ComponentParameters plus = s, minus = s;
      plus[k] += h;
      minus[k] -= h;
      check(d.d_parameters[k], (value(plus, kI, kJ) - value(minus, kI, kJ)) / (2 * h));
    }
  }
  // Latitude and longitude: 2 + 2 coordinates and 3 S each; elevation 2 + 2 + 2 and 3 S.
  CHECK(nonzero == (4 + 3) + (4 + 3) + (6 + 3));
}

TEST_CASE("Eq. 3.2: a cross coordinate is involved exactly while its parameter is in the model",
          "[model]") {
  const ObservationModel& model = challstrom_model();
  for (const Component c : kComponents)
    for (int mask = 0; mask < 8; ++mask) {
      const ParametersPresent present{(mask & 1) != 0, (mask & 2) != 0, (mask & 4) != 0};
      ComponentParameters s = of_component(kS, c);
      for (int k = 0; k < 3; ++k)
        if (!present[k]) s[k] = 0.0;
      const ModelledDifference d = model.difference(c, s, kI, kJ);
      for (const Component coordinate : kComponents) {
        const int k = static_cast<int>(coordinate);
        // With every present parameter non-zero the derivative is non-zero iff involved.
        CHECK(model.involves(c, coordinate, present) == (d.d_to[k] != 0.0));
      }
    }
}

TEST_CASE("S1..S9: names, groups, components and units in one place", "[model]") {
  const ObservationModel& model = challstrom_model();
  CHECK(system_parameter_name(0) == "S1");
  CHECK(system_parameter_name(8) == "S9");
  // §4.3.1: scale S1 S4, misalignment S2 S5 S7 S8, drift S3 S6 S9.
  for (int c : {0, 3}) CHECK(kGroupNames[kGroupOfCategory[c]] == "scale");
  for (int c : {1, 4, 6, 7}) CHECK(kGroupNames[kGroupOfCategory[c]] == "misalignment");
  for (int c : {2, 5, 8}) CHECK(kGroupNames[kGroupOfCategory[c]] == "drift");
  for (int c = 0; c < kCategories; ++c)
    CHECK(kParametersOfComponent[static_cast<int>(component_of(c))][c % 3] == c);
  // Units from eq. 3.2's dimensions: S multiplies radians (latitude, longitude) or gives metres.
  CHECK(model.term(0).unit == "1");
  CHECK(model.term(2).unit == "RAD/S**2");
  CHECK(model.term(6).unit == "M/RAD");
  CHECK(model.term(8).unit == "M/S");
  CHECK(model.equation() == "EQ. 3.2");
}

namespace {

/// Eq. 3.2 with a known bias on every latitude difference, counting its evaluations.
class BiasedModel final : public ObservationModel {
 public:
  static constexpr double kBias = 1e-6;  // radians, about 6 m
  [[nodiscard]] ObservationModelKind kind() const override { return base().kind(); }
  [[nodiscard]] std::string_view equation() const override { return "TEST"; }
  [[nodiscard]] const SystemParameterTerm& term(int c) const override { return base().term(c); }
  [[nodiscard]] ModelledDifference difference(Component c, const ComponentParameters& s,
                                              const TimedPosition& i,
                                              const TimedPosition& j) const override {
    ++calls;
    ModelledDifference d = base().difference(c, s, i, j);
    if (c == Component::Latitude) d.value += kBias;
    return d;
  }
  [[nodiscard]] bool involves(Component c, Component coordinate,
                              const ParametersPresent& present) const override {
    return base().involves(c, coordinate, present);
  }
  mutable long calls = 0;

 private:
  static const ObservationModel& base() { return challstrom_model(); }
};

}  // namespace

TEST_CASE("The simulator and the adjustment evaluate eq. 3.2 through the same model",
          "[model][simulator]") {
  // The production path: both hold the one object observation_model() returns.
  SimulationOptions defaults;
  CHECK(defaults.model == &observation_model(ObservationModelKind::Challstrom));

  // Simulate noise-free readings with a model of our own: if either side had a private copy of
  // eq. 3.2 the bias would show up as a misclosure at the truth.
  BiasedModel biased;
  SimulationOptions options;
  options.noise = 0.0;
  options.deck_scheme = options.truth_scheme_text;  // the deck allocates as the truth was drawn
  options.model = &biased;
  const Simulation sim = simulate(options);
  const long simulator_calls = biased.calls;
  std::size_t differences = 0;
  for (const Leg& leg : sim.deck.network.legs) differences += leg.readings.size() - 1;
  CHECK(simulator_calls == static_cast<long>(3 * differences));

  const Deck& deck = sim.deck;
  const UnknownIndex index(deck.network.stations.size(), deck.allocation);
  std::vector<Observation> obs = observations(deck, index);
  Eigen::VectorXd truth = Eigen::VectorXd::Zero(index.size());
  std::map<int, const Station*> true_station;
  for (const Station& s : sim.truth.stations) true_station[s.ssn] = &s;
  for (std::size_t s = 0; s < deck.network.stations.size(); ++s) {
    const Station& t = *true_station.at(deck.network.stations[s].ssn);
    truth[index.station(s, Component::Latitude)] = t.latitude;
    truth[index.station(s, Component::Longitude)] = t.longitude;
    truth[index.station(s, Component::Elevation)] = t.elevation;
  }
  for (const TrueParameter& p : sim.truth.parameters)
    truth[index.parameter(p.category, p.number)] = p.value;

  double plain_worst = 0.0;
  double biased_worst = 0.0;
  std::size_t rows = 0;
  for (Observation& o : obs) {
    if (o.kind != ObservationKind::InertialDifference) continue;
    ++rows;
    CHECK(o.model == &observation_model(deck.options.model));
    const double plain = linearise(o, truth).value - o.observed;
    o.model = &biased;
    const double with_bias = linearise(o, truth).value - o.observed;
    if (o.component == Component::Latitude)
      CHECK(plain == Approx(-BiasedModel::kBias).epsilon(1e-6));
    else
      plain_worst = std::max(plain_worst, std::abs(plain) * o.metres_per_unit);
    biased_worst = std::max(biased_worst, std::abs(with_bias) * o.metres_per_unit);
  }
  CHECK(rows == 3 * differences);
  CHECK(biased.calls == simulator_calls + static_cast<long>(rows));
  // The readings accumulate differences, so the misclosures are rounding only: well below a
  // micrometre, against the 6 m bias.
  CHECK(biased_worst < 1e-6);
  CHECK(plain_worst < 1e-6);
}
