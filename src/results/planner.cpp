#include "inertc/results/planner.hpp"

#include <numbers>

#include "inertc/deck/angle.hpp"
#include "inertc/deck/observation_model.hpp"
#include "inertc/simulator/simulator.hpp"

namespace inertc {

namespace {

// compute_results(deck) with the pools' thread count: the deck checked as it stands.
RunResults results_of(const Deck& deck, unsigned threads) {
  return compute_results(deck, check_deck(deck, deck_check_options(deck)), {.threads = threads});
}

bool readings_have_coordinates(const Network& network) {
  for (const Leg& leg : network.legs)
    for (const Reading& r : leg.readings)
      if (!r.has_coordinates) return false;
  return true;
}

// Index into the planned deck's stations of the station `ssn`, by `stations` (made from them).
std::size_t station_of(const StationIndex& stations, int ssn) {
  const auto index = stations.find(ssn);
  if (!index) throw std::logic_error("planned deck has no station " + std::to_string(ssn));
  return *index;
}

/// True positions of the simulated survey: the preliminary ones, a held station's disturbed by
/// the standard errors it is held with (the adjustment's weights, §4.3.3).
std::vector<Station> true_stations(const Deck& deck, NormalSource& normal) {
  std::vector<Station> truth = deck.network.stations;
  for (const HeldStation& held : deck.network.held) {
    const auto index = deck.network.find_station(held.ssn);
    if (!index) continue;
    Station& s = truth[*index];
    const MetresPerRadian radii = deck.ellipsoid.metres_per_radian(s.latitude);
    s.latitude += normal.next(held.latitude_sd()) / radii.latitude;
    s.longitude =
        longitude_difference(s.longitude + normal.next(held.longitude_sd()) / radii.longitude, 0.0);
    s.elevation += normal.next(held.elevation_sd(deck.network.stations[*index]));
  }
  return truth;
}

/// S1..S9 of each leg: the deck's allocation, each parameter drawn as the simulator draws the
/// truth's (§6.1.1 centres and spreads, times the error model's truth spread).
std::vector<SystemParameters> leg_parameters(const Deck& deck, double spread,
                                             NormalSource& normal) {
  std::vector<std::vector<double>> values(kCategories);
  for (int c = 0; c < kCategories; ++c)
    for (int k = 0; k < deck.allocation.count(c); ++k)
      values[static_cast<std::size_t>(c)].push_back(
          representative_parameters()[static_cast<std::size_t>(c)] +
          spread * normal.next(parameter_spreads()[static_cast<std::size_t>(c)]));
  std::vector<SystemParameters> legs;
  for (std::size_t i = 0; i < deck.network.legs.size(); ++i) {
    SystemParameters s{};
    for (int c = 0; c < kCategories; ++c)
      if (const auto k = deck.allocation.parameter(i, c))
        s[static_cast<std::size_t>(c)] =
            values[static_cast<std::size_t>(c)][static_cast<std::size_t>(*k - 1)];
    legs.push_back(s);
  }
  return legs;
}

/// The probability that every line reaches `a` by its shift, shifts N(0, sd^2) and
/// independent (Šidák: a lower bound for correlated ones); 0 when a line's propagated ratio
/// already falls short.
double predicted_probability(const AccuracyAnalysis& accuracy, double a) {
  double p = 1.0;
  for (const LineResult& line : accuracy.lines) {
    const LineAccuracy& l = line.accuracy;
    if (l.propagated.denominator < a) return 0.0;
    if (l.sd <= 0.0) continue;
    p *= std::erf(l.length / a / (l.sd * std::numbers::sqrt2));
  }
  return p;
}

SimulatedSurvey simulate_one(const Deck& planned, const PlanRequest& request, std::uint64_t seed,
                             unsigned threads) {
  SimulatedSurvey s;
  s.seed = seed;
  try {
    const Deck flown = simulated_readings(planned, request.errors, seed);
    const RunResults r = results_of(flown, threads);
    s.adjusted = true;
    s.converged = r.adjustment.converged;
    s.variance_of_unit_weight = r.adjustment.variance_of_unit_weight;
    if (r.adjustment.chi_square) s.chi_square_accepted = r.adjustment.chi_square->accepted;
    if (r.accuracy.summary) {
      s.min_ratio_shift = r.accuracy.summary->from_shift.accuracy;
      const RelativeAccuracy worse = std::min(r.accuracy.summary->from_shift.accuracy,
                                              r.accuracy.summary->propagated.accuracy);
      s.fgcc_class = FgccClass::of(worse);
    }
  } catch (const std::exception& e) {
    s.failure = e.what();
  }
  return s;
}

}  // namespace

Deck noise_free_readings(const Deck& planned) {
  Deck deck = planned;
  const StationIndex stations(planned.network);
  for (Leg& leg : deck.network.legs)
    for (Reading& r : leg.readings) {
      const Station& s = planned.network.stations[station_of(stations, r.ssn)];
      r.latitude = s.latitude;
      r.longitude = s.longitude;
      r.elevation = s.elevation;
      r.has_coordinates = true;
    }
  return deck;
}

Deck simulated_readings(const Deck& planned, const ErrorModel& errors, std::uint64_t seed) {
  NormalSource normal(seed);
  const std::vector<Station> truth = true_stations(planned, normal);
  const std::vector<SystemParameters> parameters =
      leg_parameters(planned, errors.truth_spread, normal);
  Deck deck = planned;
  std::vector<std::vector<TimedPosition>> positions;
  const StationIndex stations(planned.network);  // `truth` is in the same order
  for (const Leg& leg : deck.network.legs) {
    std::vector<TimedPosition> at;
    for (const Reading& r : leg.readings) {
      const Station& s = truth[station_of(stations, r.ssn)];
      at.push_back({s.latitude, s.longitude, s.elevation, r.time});
    }
    positions.push_back(std::move(at));
  }
  NormalSource extra(seed ^ 0x9e3779b97f4a7c15ULL);
  const ErrorRealisation realised =
      realise_errors(errors, deck.network, positions, deck.ellipsoid, parameter_spreads(), extra);
  const Options& o = planned.options;
  // The readings follow the model the adjustment linearises (the deck's MODEL=).
  const ObservationModel& model = observation_model(o.model);
  for (std::size_t l = 0; l < deck.network.legs.size(); ++l) {
    Leg& leg = deck.network.legs[l];
    SystemParameters s = parameters[l];
    for (std::size_t c = 0; c < s.size(); ++c) s[c] += realised.leg_offsets[l][c];
    // The first reading shows the update point's published coordinates.
    const Station& start = planned.network.stations[station_of(stations, leg.readings.front().ssn)];
    Reading* previous = &leg.readings.front();
    previous->latitude = start.latitude;
    previous->longitude = start.longitude;
    previous->elevation = start.elevation;
    previous->has_coordinates = true;
    for (std::size_t k = 1; k < leg.readings.size(); ++k) {
      const CoordinateDifference d = model.differences(s, positions[l][k - 1], positions[l][k]);
      const double mid = 0.5 * (positions[l][k - 1].latitude + positions[l][k].latitude);
      const MetresPerRadian radii = deck.ellipsoid.metres_per_radian(mid);
      const auto& extra_error = realised.difference_errors[l][k - 1];
      Reading& r = leg.readings[k];
      r.latitude = previous->latitude + d.latitude +
                   (normal.next(o.sd_latitude) + extra_error[0]) / radii.latitude;
      // Within (-180, 180], as the card writes it, when the leg steps past 180°.
      r.longitude =
          longitude_difference(previous->longitude + d.longitude +
                                   (normal.next(o.sd_longitude) + extra_error[1]) / radii.longitude,
                               0.0);
      r.elevation = previous->elevation + d.elevation + normal.next(o.sd_height) + extra_error[2];
      r.has_coordinates = true;
      previous = &r;
    }
  }
  return deck;
}

PlannedSurvey plan_survey(const Deck& deck, const PlanRequest& request, unsigned threads) {
  SurveyPlan plan;
  plan.readings_given = readings_have_coordinates(deck.network);
  PlannedSurvey run{plan.readings_given ? deck : noise_free_readings(deck), {}};
  run.results = results_of(run.deck, threads);
  plan.error_model = request.errors.name;
  for (int k = 0; k < request.simulations; ++k)
    plan.simulations.push_back(
        simulate_one(run.deck, request, request.seed + static_cast<std::uint64_t>(k), threads));
  for (FgccOrder order : {FgccOrder::First, FgccOrder::SecondClassI, FgccOrder::SecondClassII,
                          FgccOrder::ThirdClassI, FgccOrder::ThirdClassII}) {
    ClassReached c;
    c.fgcc_class = FgccClass{order};
    c.predicted = predicted_probability(run.results.accuracy, c.fgcc_class.minimum_denominator());
    for (const SimulatedSurvey& s : plan.simulations)
      if (s.adjusted && s.converged && s.fgcc_class.order <= order) ++c.surveys;
    plan.classes.push_back(c);
  }
  run.results.plan = Computed<SurveyPlan>::made(std::move(plan));
  return run;
}

}  // namespace inertc
