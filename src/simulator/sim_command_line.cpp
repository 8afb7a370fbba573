#include "inertc/simulator/sim_command_line.hpp"

#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <stdexcept>

#include "inertc/deck/parse_failure.hpp"
#include "inertc/deck/version.hpp"
#include "inertc/simulator/error_model.hpp"

namespace inertc {

namespace {

constexpr const char* kHelpHint = "\nRun 'inertc-sim --help' for the options.\n";

constexpr const char* kSimHelpFooter =
    "The deck goes to standard output, messages to standard error; --truth - is refused (the\n"
    "deck takes standard output). Exit status: 0 success; 1 the simulation failed (a blunder\n"
    "that cannot be planted); 64 usage error (command line, a file or the deck on standard\n"
    "output that cannot be written): the same scheme as inertc's. inertc-sim(1), README.md.";

/// The largest standard deviation of a coordinate difference --noise and --noise-components
/// take, metres (man page inertc-sim(1)): a kilometre, far beyond any inertial system, and
/// small enough that every reading still fits its deck columns. CLI11's NonNegativeNumber let
/// NaN (every comparison with it is false), infinities and 1e300 through to the deck writer.
constexpr double kLargestNoise = 1e3;
/// The largest error magnitude of --error KEY=VALUE, in its own unit (field_wavelength, in
/// metres, up to kLargestWavelength).
constexpr double kLargestErrorMagnitude = 1e3;
constexpr double kLargestWavelength = 1e8;

/// A metre value of the command line: finite, from 0 to `largest`.
void check_metres(const std::string& option, double value, double largest) {
  if (!(value >= 0.0 && value <= largest))
    throw CLI::ValidationError(option, fmt::format("expected a number of metres from 0 to {}, "
                                                   "found {}",
                                                   largest, value));
}

/// The seed as a whole number from 0 to 2^64 - 1: CLI11 read "-1" as 2^64 - 1.
std::uint64_t seed_of(const std::string& text) {
  const bool digits =
      !text.empty() && text.size() <= 20 &&
      std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; });
  std::uint64_t value = 0;
  if (digits) try {
      std::size_t used = 0;
      value = std::stoull(text, &used);
      if (used == text.size()) return value;
    } catch (const std::exception&) {
    }
  throw CLI::ValidationError("--seed",
                             "expected a whole number from 0 to "
                             "18446744073709551615, found " +
                                 text);
}

/// `*ST*` tokens: blank-separated within each argument, each a scheme code, ALL96, ALL216,
/// SEARCH or EXHAUSTIVE.
std::vector<std::string> study_tokens(const std::vector<std::string>& arguments) {
  std::vector<std::string> tokens;
  for (const auto& argument : arguments) {
    std::istringstream words(argument);
    for (std::string token; words >> token;) {
      if (token != "ALL96" && token != "ALL216" && token != "SEARCH" && token != "EXHAUSTIVE" &&
          !SchemeCode::parse(token))
        throw CLI::ValidationError(
            "--study", "not a scheme code, ALL96, ALL216, SEARCH or EXHAUSTIVE: " + token);
      tokens.push_back(token);
    }
  }
  return tokens;
}

/// NONE names the scheme with every parameter off: a model without system parameters, which
/// "---------" also writes but a command line reads as an option unless given with "=".
std::string scheme_code_text(const std::string& text) {
  return text == "NONE" ? std::string(kCategories, '-') : text;
}

/// The scheme as the command line takes it back.
std::string scheme_argument(const std::string& text) {
  return text == std::string(kCategories, '-') ? std::string("NONE") : text;
}

}  // namespace

std::variant<SimInvocation, UsageOutcome> parse_sim_command_line(
    const std::vector<std::string>& args) {
  SimInvocation run;
  SimulationOptions& options = run.options;
  std::string& held = run.held;
  std::string& truth_file = run.truth_file;
  CLI::App app{"inertc-sim: simulated inertial survey decks (Challstrom 1982, eq. 3.2)",
               "inertc-sim"};
  app.set_version_flag("--version", std::string("inertc-sim ") + INERTC_VERSION);
  app.footer(kSimHelpFooter);
  std::string truth_scheme = "DCA";
  std::string scheme;
  std::vector<std::string> study;
  app.add_option("--course", options.course, "test course")
      ->check(CLI::IsMember(course_names()))
      ->capture_default_str();
  app.add_option("--lines", options.grid_lines,
                 "grid course: traverse lines each way (lines x lines stations; beyond 99 "
                 "the deck is written with NUMBERS=WIDE)")
      ->check(CLI::Range(2, kMostGridLines))
      ->capture_default_str();
  app.add_option("--truth-scheme", truth_scheme,
                 "allocation of the true system parameters (3- or 9-letter code, or NONE: "
                 "readings without system-parameter errors)")
      ->capture_default_str();
  app.add_option("--noise", options.noise,
                 "standard deviation of each coordinate-difference component, metres (0 to 1000)")
      ->capture_default_str();
  std::string errors = "ideal";
  app.add_option("--errors", errors,
                 "errors beyond eq. 3.2 and --noise: ideal (none) or thesis (a 1981 system)")
      ->check(CLI::IsMember(error_model_names()))
      ->capture_default_str();
  std::vector<std::string> error_settings;
  app.add_option("--error", error_settings,
                 "change one magnitude of the error model: KEY=VALUE (keys in data/README.md)");
  std::string seed_text = "1";
  app.add_option("--seed", seed_text, "seed of the random generator (0 to 2^64 - 1)")
      ->option_text("UINT=1");
  app.add_option("--held", held, "held stations: free (3 per line) or all (calibration)")
      ->check(CLI::IsMember({"free", "all"}))
      ->capture_default_str();
  app.add_option("--scheme", scheme, "allocation scheme written as *AS* (3- or 9-letter code)");
  app.add_option("--study", study, "*ST* tokens: scheme codes, ALL96, ALL216, SEARCH, EXHAUSTIVE");
  app.add_option("--truth", truth_file, "write the truth as JSON to this file");
  std::vector<double> component_noise;
  std::vector<std::string> blunders;
  std::vector<std::string> wrong_ssns;
  app.add_option("--noise-components", component_noise,
                 "standard deviations of the latitude, longitude and elevation differences, "
                 "metres (LAT,LON,ELEV)")
      ->delimiter(',')
      ->expected(3);
  app.add_option("--blunder", blunders,
                 "plant a blunder: LEG:READING:N,E,U (metres), LEG:READING:KMDB, random:N,E,U "
                 "or random:KMDB (repeatable)");
  app.add_option("--wrong-ssn", wrong_ssns,
                 "write the reading LEG:READING with the station number SSN (LEG:READING:SSN, "
                 "repeatable)");
  // CLI11 takes argv's shape; the program is named above, whatever args[0] says.
  std::vector<const char*> argv;
  for (const std::string& arg : args) argv.push_back(arg.c_str());
  if (argv.empty()) argv.push_back("inertc-sim");
  try {
    app.parse(static_cast<int>(argv.size()), argv.data());
    const auto truth_code = SchemeCode::parse(scheme_code_text(truth_scheme));
    if (!truth_code)
      throw CLI::ValidationError("--truth-scheme", "not a scheme code: " + truth_scheme);
    options.truth_scheme = *truth_code;
    options.truth_scheme_text = scheme_argument(truth_scheme);
    options.seed = seed_of(seed_text);
    check_metres("--noise", options.noise, kLargestNoise);
    options.errors = error_model_by_name(errors);
    for (const auto& setting : error_settings) {
      const auto equals = setting.find('=');
      if (equals == std::string::npos)
        throw CLI::ValidationError("--error", "expected KEY=VALUE, found '" + setting + "'");
      try {
        const std::string key = setting.substr(0, equals);
        std::size_t used = 0;
        const double value = std::stod(setting.substr(equals + 1), &used);
        if (used != setting.size() - equals - 1)
          throw CLI::ValidationError("--error", "expected KEY=NUMBER, found '" + setting + "'");
        const double largest =
            key == "field_wavelength" ? kLargestWavelength : kLargestErrorMagnitude;
        // set_error_magnitude refuses NaN and negatives, not infinities or 1e300.
        if (std::isfinite(value) && value > largest)
          throw CLI::ValidationError(
              "--error", fmt::format("{} must be at most {}, found {}", key, largest, value));
        if (std::isinf(value))
          throw CLI::ValidationError("--error", "expected a finite number in '" + setting + "'");
        set_error_magnitude(options.errors, key, value);
      } catch (const std::invalid_argument& e) {
        throw CLI::ValidationError("--error", e.what());
      } catch (const std::out_of_range&) {
        throw CLI::ValidationError("--error", "value out of range in '" + setting + "'");
      }
    }
    if (!scheme.empty()) {
      if (!SchemeCode::parse(scheme_code_text(scheme)))
        throw CLI::ValidationError("--scheme", "not a scheme code: " + scheme);
      options.deck_scheme = scheme_code_text(scheme);
    }
    options.study = study_tokens(study);
    options.held = held == "all" ? HeldMode::All : HeldMode::Free;
    if (!component_noise.empty()) {
      if (component_noise.size() != 3)
        throw CLI::ValidationError("--noise-components", "three numbers >= 0 expected");
      for (const double v : component_noise) check_metres("--noise-components", v, kLargestNoise);
      options.component_noise = {component_noise[0], component_noise[1], component_noise[2]};
    }
  } catch (const CLI::ParseError& e) {
    return usage_outcome(app, e, "inertc-sim");
  }
  if (truth_file == kStandardStream)
    return UsageOutcome{
        kExitUsage,
        {},
        "inertc-sim: --truth -: the deck goes to standard output; give the truth a FILE" +
            std::string(kHelpHint)};
  try {
    for (const auto& b : blunders) {
      run.blunders.push_back(parse_blunder_request(b));
      run.plants.push_back("--blunder " + b);
    }
    for (const auto& w : wrong_ssns) {
      run.wrong_stations.push_back(parse_wrong_station_request(w));
      run.plants.push_back("--wrong-ssn " + w);
    }
  } catch (const std::invalid_argument& e) {
    return UsageOutcome{kExitUsage, {}, "inertc-sim: " + std::string(e.what()) + kHelpHint};
  }
  return run;
}

std::string canonical_command(const SimInvocation& run) {
  const SimulationOptions& o = run.options;
  const std::string& held = run.held;
  const std::vector<std::string>& plants = run.plants;
  // {} prints the shortest text that reads back as the same double.
  std::string s =
      fmt::format("inertc-sim --course {} --truth-scheme {} --noise {} --seed {} --held {}",
                  o.course, scheme_argument(o.truth_scheme_text), o.noise, o.seed, held);
  if (o.course == "grid") s += fmt::format(" --lines {}", o.grid_lines);
  if (o.errors.name != "ideal") s += " --errors " + o.errors.name;
  const ErrorModel preset = error_model_by_name(o.errors.name);
  for (const auto& key : error_magnitude_keys())
    if (const double v = error_magnitude(o.errors, key); v != error_magnitude(preset, key))
      s += fmt::format(" --error {}={}", key, v);
  if (o.deck_scheme) s += " --scheme " + scheme_argument(*o.deck_scheme);
  if (!o.study.empty()) {
    s += " --study";
    for (const auto& t : o.study) s += ' ' + t;
  }
  if (o.component_noise)
    s += fmt::format(" --noise-components {},{},{}", (*o.component_noise)[0],
                     (*o.component_noise)[1], (*o.component_noise)[2]);
  for (const auto& p : plants) s += ' ' + p;
  return s;
}

}  // namespace inertc
