// inertc-sim: the deck simulator. Hands its arguments to parse_sim_command_line, prints what a
// command line that asks for no deck gives (--help, --version, a usage error), or simulates and
// writes the deck to standard output and, with --truth, the truth as JSON. Exit statuses as
// inertc's (command_line.hpp): 0 success, 1 the simulation failed, 64 usage (command line, an
// output that cannot be written).
#include <cerrno>
#include <cstdio>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <variant>
#include <vector>

#include "inertc/deck/command_line.hpp"
#include "inertc/deck/deck_reader.hpp"
#include "inertc/deck/deck_writer.hpp"
#include "inertc/simulator/blunder_planting.hpp"
#include "inertc/simulator/sim_command_line.hpp"
#include "inertc/simulator/simulator.hpp"

namespace {

using inertc::kExitAdjustmentFailed;
using inertc::kExitUsage;

// Writes the truth file, with the system's reason when it cannot (a full disk shows only at the
// close).
std::optional<std::string> write_truth(const std::string& path, const std::string& text) {
  errno = 0;
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (!file) return inertc::system_reason(errno);
  const bool written = std::fwrite(text.data(), 1, text.size(), file) == text.size();
  int error = errno;
  if (std::fclose(file) != 0 && written) error = errno;
  if (written && error == 0) return std::nullopt;
  return inertc::system_reason(error != 0 ? error : EIO);
}

}  // namespace

int main(int argc, char** argv) {
  const auto parsed = inertc::parse_sim_command_line(std::vector<std::string>(argv, argv + argc));
  if (const auto* outcome = std::get_if<inertc::UsageOutcome>(&parsed)) {
    std::cout << outcome->out << std::flush;
    std::cerr << outcome->err;
    return outcome->exit_status;
  }
  const auto& run = std::get<inertc::SimInvocation>(parsed);
  const std::string& truth_file = run.truth_file;
  inertc::Simulation simulation;
  std::string deck_text;
  try {
    simulation = inertc::simulate(run.options);
    inertc::plant(simulation, run.blunders, run.wrong_stations, run.options.seed);
    std::ostringstream text;
    inertc::write_deck(simulation.deck, text, {inertc::canonical_command(run)});
    deck_text = text.str();
    if (!simulation.truth.blunders.empty() || !simulation.truth.wrong_stations.empty())
      inertc::record_deck_lines(simulation.truth, inertc::read_deck(deck_text));
  } catch (const std::exception& e) {
    std::cerr << "inertc-sim: " << e.what() << '\n';
    return kExitAdjustmentFailed;
  }
  if (!truth_file.empty())
    if (const auto failure = write_truth(truth_file, inertc::truth_json(simulation.truth))) {
      std::cerr << "inertc-sim: cannot write the truth file \"" << truth_file << "\": " << *failure
                << '\n';
      return kExitUsage;
    }
  std::cout << deck_text;
  std::cout.flush();
  if (std::cout) return 0;
  // A deck that was not written (a full disk, a closed output) is said to be lost.
  std::cerr << "inertc-sim: cannot write the deck to standard output (disk full, or output "
               "closed?)\n";
  return kExitUsage;
}
