// inertc-sim: the deck simulator. Parses the command line, simulates, writes the deck to
// standard output and, with --truth, the truth as JSON. Exit 0, or 64 on usage errors.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

#include "inertc/deck_writer.hpp"
#include "inertc/simulator.hpp"

namespace {

constexpr int kUsageError = 64;

/// `*ST*` tokens: blank-separated within each argument, each a scheme code, ALL96, ALL216,
/// SEARCH or EXHAUSTIVE.
std::vector<std::string> study_tokens(const std::vector<std::string>& arguments) {
  std::vector<std::string> tokens;
  for (const auto& argument : arguments) {
    std::istringstream words(argument);
    for (std::string token; words >> token;) {
      if (token != "ALL96" && token != "ALL216" && token != "SEARCH" && token != "EXHAUSTIVE" &&
          !inertc::SchemeCode::parse(token))
        throw CLI::ValidationError(
            "--study", "not a scheme code, ALL96, ALL216, SEARCH or EXHAUSTIVE: " + token);
      tokens.push_back(token);
    }
  }
  return tokens;
}

/// The command line that regenerates the deck, with every option explicit (no --truth file:
/// the deck does not depend on it), for the deck's leading comment.
std::string canonical_command(const inertc::SimulationOptions& o, const std::string& held) {
  // {} prints the shortest text that reads back as the same double.
  std::string s =
      fmt::format("inertc-sim --course {} --truth-scheme {} --noise {} --seed {} --held {}",
                  o.course, o.truth_scheme_text, o.noise, o.seed, held);
  if (o.course == "grid") s += fmt::format(" --lines {}", o.grid_lines);
  if (o.deck_scheme) s += " --scheme " + *o.deck_scheme;
  if (!o.study.empty()) {
    s += " --study";
    for (const auto& t : o.study) s += ' ' + t;
  }
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"inertc-sim: simulated inertial survey decks (Challstrom 1982, eq. 3.2)",
               "inertc-sim"};
  app.set_version_flag("--version", std::string("inertc-sim ") + INERTC_VERSION);
  inertc::SimulationOptions options;
  std::string held = "free";
  std::string truth_scheme = "DCA";
  std::string scheme;
  std::vector<std::string> study;
  std::string truth_file;
  app.add_option("--course", options.course, "test course")
      ->check(CLI::IsMember(inertc::course_names()))
      ->capture_default_str();
  app.add_option("--lines", options.grid_lines,
                 "grid course: traverse lines each way (lines x lines stations)")
      ->check(CLI::Range(2, 99))
      ->capture_default_str();
  app.add_option("--truth-scheme", truth_scheme,
                 "allocation of the true system parameters (3- or 9-letter code)")
      ->capture_default_str();
  app.add_option("--noise", options.noise,
                 "standard deviation of each coordinate-difference component, metres")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--seed", options.seed, "seed of the random generator")->capture_default_str();
  app.add_option("--held", held, "held stations: free (3 per line) or all (calibration)")
      ->check(CLI::IsMember({"free", "all"}))
      ->capture_default_str();
  app.add_option("--scheme", scheme, "allocation scheme written as *AS* (3- or 9-letter code)");
  app.add_option("--study", study, "*ST* tokens: scheme codes, ALL96, ALL216, SEARCH, EXHAUSTIVE");
  app.add_option("--truth", truth_file, "write the truth as JSON to this file");
  try {
    app.parse(argc, argv);
    const auto truth_code = inertc::SchemeCode::parse(truth_scheme);
    if (!truth_code)
      throw CLI::ValidationError("--truth-scheme", "not a scheme code: " + truth_scheme);
    options.truth_scheme = *truth_code;
    options.truth_scheme_text = truth_scheme;
    if (!scheme.empty()) {
      if (!inertc::SchemeCode::parse(scheme))
        throw CLI::ValidationError("--scheme", "not a scheme code: " + scheme);
      options.deck_scheme = scheme;
    }
    options.study = study_tokens(study);
    options.held = held == "all" ? inertc::HeldMode::All : inertc::HeldMode::Free;
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kUsageError;
  }

  inertc::Simulation simulation;
  try {
    simulation = inertc::simulate(options);
  } catch (const std::exception& e) {
    std::cerr << "inertc-sim: " << e.what() << '\n';
    return 1;
  }
  if (!truth_file.empty()) {
    std::ofstream out(truth_file, std::ios::binary);
    out << inertc::truth_json(simulation.truth);
    if (!out) {
      std::cerr << "inertc-sim: cannot write " << truth_file << '\n';
      return 1;
    }
  }
  inertc::write_deck(simulation.deck, std::cout, {canonical_command(options, held)});
  std::cout.flush();
  return std::cout ? 0 : 1;
}
