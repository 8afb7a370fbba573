#pragma once
// Simulated decks with the truth they were drawn from, and the comparison of an adjustment
// with that truth in units of its standard deviations. Test support only: the truth comes from
// the simulator (or a shipped truth file), never from the adjustment under test.

#include <array>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "inertc/adjustment/adjustment.hpp"
#include "inertc/adjustment/error_ellipse.hpp"
#include "inertc/deck/deck_reader.hpp"
#include "inertc/simulator/simulator.hpp"
#include "support/text_files.hpp"

namespace inertc::test {

/// A deck, a name for messages, and the truth behind it.
struct TruthDeck {
  std::string label;
  Deck deck;
  Truth truth;
};

/// A truth file written by `inertc-sim --truth` (category 1-9 there, 0-8 here).
inline Truth read_truth(const std::string& path) {
  const nlohmann::json j = nlohmann::json::parse(read_file(path));
  Truth truth;
  truth.course = j.at("course").get<std::string>();
  truth.seed = j.at("seed").get<std::uint64_t>();
  truth.scheme = j.at("scheme").get<std::string>();
  truth.noise = j.at("noise_m").get<double>();
  for (const auto& p : j.at("parameters"))
    truth.parameters.push_back({p.at("category").get<int>() - 1, p.at("number").get<int>(),
                                p.at("value").get<double>(), p.at("legs").get<std::vector<int>>()});
  for (const auto& s : j.at("stations")) {
    Station station;
    station.ssn = s.at("ssn").get<int>();
    station.latitude = s.at("latitude").get<double>();
    station.longitude = s.at("longitude").get<double>();
    station.elevation = s.at("elevation").get<double>();
    truth.stations.push_back(station);
  }
  return truth;
}

/// The Arizona course simulated with seed `seed`, its deck written with the truth's own scheme,
/// so that the adjustment's model is the one the readings were drawn from: the decks of the
/// coverage tests.
inline Simulation free_arizona(std::uint64_t seed) {
  SimulationOptions o;
  o.seed = seed;
  o.deck_scheme = o.truth_scheme_text;
  return simulate(o);
}

/// Whether the offset (north, east), metres, lies inside the ellipse `e`, by the ellipse's own
/// geometry: the offset turned into the axes' frame (major axis at `azimuth` clockwise from
/// north).
inline bool inside_ellipse(const ErrorEllipse& e, double north, double east) {
  const double along = north * std::cos(e.azimuth) + east * std::sin(e.azimuth);
  const double across = -north * std::sin(e.azimuth) + east * std::cos(e.azimuth);
  const double a = along / e.semi_major, b = across / e.semi_minor;
  return a * a + b * b <= 1.0;
}

/// The text of data/arizona.dat, read once.
inline const std::string& arizona_text() {
  static const std::string text = read_file(INERTC_DATA_DIR "/arizona.dat");
  return text;
}

/// data/arizona.dat as read.
inline Deck arizona_deck() {
  return read_deck(arizona_text());
}

/// The grid course of `lines` x `lines` stations under scheme AAA
/// (`inertc-sim --course grid --lines N --seed S --scheme AAA`).
inline Deck grid_deck(int lines, std::uint64_t seed) {
  SimulationOptions options;
  options.course = "grid";
  options.grid_lines = lines;
  options.seed = seed;
  options.deck_scheme = "AAA";
  return simulate(options).deck;
}

/// data/arizona-study.dat as read.
inline Deck arizona_study_deck() {
  return read_deck(read_file(INERTC_DATA_DIR "/arizona-study.dat"));
}

/// A shipped deck (data/NAME.dat) with its truth (data/NAME.truth.json).
inline TruthDeck shipped_deck(const std::string& name) {
  const std::string base = std::string(INERTC_DATA_DIR) + "/" + name;
  return {name + ".dat", read_deck(read_file(base + ".dat")), read_truth(base + ".truth.json")};
}

/// A simulated Arizona deck whose `*AS*` is its truth scheme.
inline TruthDeck simulated_deck(const std::string& scheme, std::uint64_t seed, HeldMode held) {
  SimulationOptions options;
  options.truth_scheme = *SchemeCode::parse(scheme);
  options.truth_scheme_text = scheme;
  options.seed = seed;
  options.held = held;
  options.deck_scheme = scheme;
  Simulation simulation = simulate(options);
  const std::string label = "simulated " + scheme + " seed " + std::to_string(seed) +
                            (held == HeldMode::Free ? " free" : " calibration");
  return {label, std::move(simulation.deck), std::move(simulation.truth)};
}

/// (estimate - truth) / sd of every true parameter.
inline std::vector<double> parameter_ratios(const AdjustmentResult& result, const Truth& truth) {
  std::vector<double> ratios;
  for (const TrueParameter& p : truth.parameters) {
    const int k = result.unknowns.parameter(p.category, p.number);
    ratios.push_back((result.values[k] - p.value) / result.standard_deviations[k]);
  }
  return ratios;
}

inline bool is_held(const Deck& deck, int ssn) {
  for (const HeldStation& h : deck.network.held)
    if (h.ssn == ssn) return true;
  return false;
}

/// True minus adjusted position of the station `truth`, metres north, east, up (M and
/// N cos(phi) at the adjusted latitude): the offset a confidence region must hold.
inline std::array<double, 3> truth_offset(const Deck& deck, const AdjustmentResult& result,
                                          const Station& truth) {
  const std::size_t s = *deck.network.find_station(truth.ssn);
  const double phi = result.station_value(s, Component::Latitude);
  return {(truth.latitude - phi) * deck.ellipsoid.meridian_radius(phi),
          (truth.longitude - result.station_value(s, Component::Longitude)) *
              deck.ellipsoid.prime_vertical_radius(phi) * std::cos(phi),
          truth.elevation - result.station_value(s, Component::Elevation)};
}

/// (adjusted - true) / sd of the three coordinates of every station the deck does not hold.
inline std::vector<double> station_ratios(const Deck& deck, const AdjustmentResult& result,
                                          const Truth& truth) {
  std::vector<double> ratios;
  for (const Station& t : truth.stations) {
    if (is_held(deck, t.ssn)) continue;
    const std::size_t s = *deck.network.find_station(t.ssn);
    const double values[3] = {t.latitude, t.longitude, t.elevation};
    for (int c = 0; c < 3; ++c) {
      const int k = result.unknowns.station(s, static_cast<Component>(c));
      ratios.push_back((result.values[k] - values[c]) / result.standard_deviations[k]);
    }
  }
  return ratios;
}

struct RatioSummary {
  std::size_t count = 0;
  double sum_of_squares = 0.0;
  double largest = 0.0;  ///< max |ratio|
  void add(const std::vector<double>& ratios) {
    for (double r : ratios) {
      ++count;
      sum_of_squares += r * r;
      largest = std::max(largest, std::abs(r));
    }
  }
  [[nodiscard]] double rms() const {
    return count ? std::sqrt(sum_of_squares / static_cast<double>(count)) : 0.0;
  }
};

/// A nine-letter truth scheme with at least three different letters, drawn from `seed` (the
/// simulator plants it; the allocation search never sees it).
inline std::string drawn_truth(std::uint64_t seed) {
  std::mt19937_64 random(seed * 7919 + 17);
  for (;;) {
    std::string code;
    for (int c = 0; c < 9; ++c) code += "ABCDEF"[random() % 6];
    if (std::set<char>(code.begin(), code.end()).size() >= 3) return code;
  }
}

/// A deck of `course` (inertc-sim's --course) simulated with 0.1 m noise from the nine-letter
/// `truth`, adjusted with the scheme `deck_scheme`. `disturb_control` false: the held stations
/// at their true coordinates, so that the adjustment's model is the simulation's exactly.
inline Deck simulated_course(const std::string& course, std::uint64_t seed,
                             const std::string& truth, const char* deck_scheme,
                             bool disturb_control = true) {
  SimulationOptions o;
  o.disturb_control = disturb_control;
  o.course = course;
  o.seed = seed;
  o.noise = 0.1;
  o.truth_scheme = *SchemeCode::parse(truth);
  o.truth_scheme_text = truth;
  o.deck_scheme = deck_scheme;
  return simulate(o).deck;
}

/// The adjusted station coordinates of `deck` (what AllocationScreen is linearised at); none
/// when its adjustment does not converge.
inline std::optional<std::vector<double>> adjusted_stations(const Deck& deck) {
  const AdjustmentResult r = adjust(deck);
  if (!r.converged) return std::nullopt;
  return std::vector<double>(r.values.data(), r.values.data() + r.unknowns.station_unknowns());
}

}  // namespace inertc::test
