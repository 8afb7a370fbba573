#include "inertc/simulator/blunder_planting.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <random>
#include <stdexcept>

#include "inertc/adjustment/adjustment.hpp"
#include "inertc/adjustment/covariance_cliques.hpp"
#include "inertc/deck/angle.hpp"
#include "inertc/quality/reading_tests.hpp"
#include "inertc/quality/testing_theory.hpp"

namespace inertc {

namespace {

std::string format_limit(double v) {
  if (v == 0.0) return "0";
  std::string text = std::to_string(v);
  text.erase(text.find_last_not_of('0') + 1);
  if (!text.empty() && text.back() == '.') text.pop_back();
  return text;
}

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const auto at = text.find(separator, start);
    parts.push_back(text.substr(start, at == std::string::npos ? std::string::npos : at - start));
    if (at == std::string::npos) return parts;
    start = at + 1;
  }
}

// A number of a request, from -largest to largest: std::from_chars reads "nan" and "inf", which
// the deck writer then failed on (a reading that fits no columns).
double number(const std::string& text, const std::string& what, double least, double largest) {
  double v = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size() || text.empty() ||
      !(v >= least && v <= largest))
    throw std::invalid_argument(what + " from " + format_limit(least) + " to " +
                                format_limit(largest) + " expected, found '" + text + "'");
  return v;
}

int integer(const std::string& text, const std::string& what) {
  int v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size() || text.empty() || v < 1)
    throw std::invalid_argument(what + " (a positive integer) expected, found '" + text + "'");
  return v;
}

void parse_size(const std::string& text, BlunderRequest& r) {
  if (text.size() > 3 && text.substr(text.size() - 3) == "MDB") {
    r.mdb_multiple = number(text.substr(0, text.size() - 3), "a multiple of the MDB", 0.0,
                            kLargestBlunderMdbMultiple);
    if (!(r.mdb_multiple > 0.0))
      throw std::invalid_argument("a positive multiple of the MDB expected");
    return;
  }
  const auto parts = split(text, ',');
  if (parts.size() != 3)
    throw std::invalid_argument("N,E,U in metres or KMDB expected, found '" + text + "'");
  for (int k = 0; k < 3; ++k)
    r.metres[k] =
        number(parts[k], "a blunder in metres", -kLargestBlunderMetres, kLargestBlunderMetres);
}

std::size_t leg_index(const Deck& deck, int number) {
  for (std::size_t l = 0; l < deck.network.legs.size(); ++l)
    if (deck.network.legs[l].number == number) return l;
  throw std::invalid_argument("the deck has no leg " + std::to_string(number));
}

std::size_t reading_index(const Leg& leg, int reading) {
  if (reading < 1 || static_cast<std::size_t>(reading) > leg.readings.size())
    throw std::invalid_argument("leg " + std::to_string(leg.number) + " has no reading " +
                                std::to_string(reading) + " (it has " +
                                std::to_string(leg.readings.size()) + ")");
  return static_cast<std::size_t>(reading - 1);
}

}  // namespace

BlunderRequest parse_blunder_request(const std::string& text) {
  const auto parts = split(text, ':');
  BlunderRequest r;
  if (parts.size() == 2 && parts[0] == "random") {
    parse_size(parts[1], r);
    return r;
  }
  if (parts.size() != 3)
    throw std::invalid_argument(
        "LEG:READING:N,E,U, LEG:READING:KMDB, random:N,E,U or random:KMDB "
        "expected, found '" +
        text + "'");
  r.leg = integer(parts[0], "a leg number");
  r.reading = integer(parts[1], "a reading number");
  parse_size(parts[2], r);
  return r;
}

WrongStationRequest parse_wrong_station_request(const std::string& text) {
  const auto parts = split(text, ':');
  if (parts.size() != 3)
    throw std::invalid_argument("LEG:READING:SSN expected, found '" + text + "'");
  const int ssn = integer(parts[2], "a station number");
  if (ssn > 9999) throw std::invalid_argument("a station number 1-9999 expected");
  return {integer(parts[0], "a leg number"), integer(parts[1], "a reading number"), ssn};
}

void plant(Simulation& simulation, const std::vector<BlunderRequest>& blunders,
           const std::vector<WrongStationRequest>& wrong_stations, std::uint64_t seed) {
  Deck& deck = simulation.deck;
  const bool need_tests = std::any_of(blunders.begin(), blunders.end(),
                                      [](const auto& b) { return b.mdb_multiple > 0.0 || !b.leg; });
  std::optional<ReadingTests> tests;
  if (need_tests) {
    const AdjustmentResult clean = adjust(deck, {.covariance_cliques = listing_cliques(true)});
    // The MDB the listing of the deck prints: at its own detection level (SNOOPLEVEL=).
    tests = test_readings(deck, clean, reading_cofactors(clean));
  }
  // A stream of its own, so that planting leaves the deck's noise as it was.
  std::mt19937_64 engine(seed ^ 0x9e3779b97f4a7c15ULL);
  std::vector<ReadingRef> taken;
  for (const BlunderRequest& request : blunders) {
    ReadingRef ref;
    if (request.leg) {
      ref.leg = leg_index(deck, *request.leg);
      ref.reading = reading_index(deck.network.legs[ref.leg], request.reading.value_or(1));
    } else {
      std::vector<ReadingRef> candidates;
      for (const ReadingTest& t : tests->readings)
        if (t.testable && std::find(taken.begin(), taken.end(), t.ref) == taken.end())
          candidates.push_back(t.ref);
      if (candidates.empty()) throw std::invalid_argument("no testable reading left to plant in");
      std::uniform_int_distribution<std::size_t> pick(0, candidates.size() - 1);
      ref = candidates[pick(engine)];
    }
    taken.push_back(ref);
    Eigen::Vector3d nabla(request.metres[0], request.metres[1], request.metres[2]);
    if (request.mdb_multiple > 0.0) {
      const auto test = std::find_if(tests->readings.begin(), tests->readings.end(),
                                     [&](const ReadingTest& t) { return t.ref == ref; });
      if (test == tests->readings.end() || !test->testable)
        throw std::invalid_argument("the reading has no MDB (a blunder in it cannot be detected)");
      if (request.direction) {
        Eigen::Vector3d d((*request.direction)[0], (*request.direction)[1],
                          (*request.direction)[2]);
        d.normalize();
        const double length =
            std::sqrt(tests->levels.lambda0 * deck.options.variance / d.dot(test->information * d));
        nabla = request.mdb_multiple * length * d;
      } else {
        nabla = request.mdb_multiple * test->mdb_vector;
      }
    }
    Leg& leg = deck.network.legs[ref.leg];
    Reading& reading = leg.readings[ref.reading];
    const Eigen::Vector3d metres = reading_metres_per_unit(deck, reading);
    reading.latitude += nabla[0] / metres[0];
    // Within (-180, 180], as the card writes it, when the blunder moves it past 180°.
    reading.longitude = longitude_difference(reading.longitude + nabla[1] / metres[1], 0.0);
    reading.elevation += nabla[2];
    PlantedBlunder planted;
    planted.leg = leg.number;
    planted.reading = static_cast<int>(ref.reading) + 1;
    planted.ssn = reading.ssn;
    planted.metres = {nabla[0], nabla[1], nabla[2]};
    planted.mdb_multiple = request.mdb_multiple;
    simulation.truth.blunders.push_back(planted);
  }
  for (const WrongStationRequest& request : wrong_stations) {
    Leg& leg = deck.network.legs[leg_index(deck, request.leg)];
    Reading& reading = leg.readings[reading_index(leg, request.reading)];
    simulation.truth.wrong_stations.push_back(
        {leg.number, request.reading, reading.ssn, request.ssn, 0});
    reading.ssn = request.ssn;
  }
}

void record_deck_lines(Truth& truth, const Deck& read_back) {
  const auto line_of = [&read_back](int leg, int reading) {
    for (const Leg& l : read_back.network.legs)
      if (l.number == leg && reading >= 1 && static_cast<std::size_t>(reading) <= l.readings.size())
        return l.readings[static_cast<std::size_t>(reading - 1)].line;
    return 0;
  };
  for (PlantedBlunder& b : truth.blunders) b.line = line_of(b.leg, b.reading);
  for (PlantedWrongStation& w : truth.wrong_stations) w.line = line_of(w.leg, w.reading);
}

}  // namespace inertc
