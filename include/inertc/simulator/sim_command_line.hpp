#pragma once
/// \file sim_command_line.hpp
/// The command line of `inertc-sim` made into one value: parse_sim_command_line() parses and
/// checks every option, but prints nothing and exits nothing, so that it can be tested in
/// process; main() prints a usage outcome or simulates what it returns.

#include <string>
#include <variant>
#include <vector>

#include "inertc/deck/command_line.hpp"
#include "inertc/simulator/blunder_planting.hpp"
#include "inertc/simulator/simulator.hpp"

namespace inertc {

/// A command line of inertc-sim that asks for a deck.
struct SimInvocation {
  SimulationOptions options;
  std::string held = "free";             ///< --held as given, for the deck's leading comment
  std::string truth_file;                ///< --truth FILE; empty: none
  std::vector<BlunderRequest> blunders;  ///< --blunder, in order
  std::vector<WrongStationRequest> wrong_stations;  ///< --wrong-ssn, in order
  /// "--blunder SPEC" and "--wrong-ssn SPEC" as given, in order, for the leading comment.
  std::vector<std::string> plants;
};

/// The command line `args` (args[0] the program's name as invoked) as a deck to simulate, or
/// as what to print instead of one (--help, --version, a usage error). Never prints, never
/// exits, never throws.
[[nodiscard]] std::variant<SimInvocation, UsageOutcome> parse_sim_command_line(
    const std::vector<std::string>& args);

/// The command line that regenerates the deck of `run`, with every option explicit (no --truth
/// file: the deck does not depend on it), for the deck's leading comment.
[[nodiscard]] std::string canonical_command(const SimInvocation& run);

}  // namespace inertc
