#pragma once
/// \file invocation.hpp
/// The command line of `inertc` and the environment it reads, made into one value:
/// parse_command_line() parses and decides, but prints nothing and exits nothing, so that every
/// option and every usage error can be tested in process; run_invocation() then runs what it
/// asks. main() does no more than hand over its arguments and environment, print a usage
/// outcome, configure the process once (configure_process) and return the status.

#include <cstdint>
#include <istream>
#include <map>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "inertc/deck/command_line.hpp"
#include "inertc/program/program.hpp"
#include "inertc/report/run_time.hpp"

namespace inertc {

/// What parse_command_line reads besides the arguments: the environment variables by name (an
/// absent name is unset), the clock and whether standard error is a terminal.
struct Environment {
  /// PATH and INERTC_GNUPLOT (the gnuplot of --plots), INERTC_GNUPLOT_TIMEOUT,
  /// SOURCE_DATE_EPOCH, OMP_NUM_THREADS: kEnvironmentVariables. Others are not looked at.
  std::map<std::string, std::string> variables;
  /// The processors of the CPU affinity (affinity_processors() in threads.hpp): the threads
  /// without --threads or OMP_NUM_THREADS; 0 when unknown (then 1).
  unsigned processors = 0;
  std::int64_t now_utc_seconds = 0;         ///< the page headings' time without SOURCE_DATE_EPOCH
  bool standard_error_is_terminal = false;  ///< then the phases are shown without --progress
};

/// The variables parse_command_line reads, for main() to copy out of its environment.
inline constexpr const char* kEnvironmentVariables[] = {
    "PATH", "INERTC_GNUPLOT", "INERTC_GNUPLOT_TIMEOUT", "SOURCE_DATE_EPOCH", "OMP_NUM_THREADS"};

/// What inertc reads: a deck (checked, adjusted, planned or screened by shard, as `request`
/// says), or the tables of --compare.
enum class RunMode { Deck, Compare };

/// A command line that asks for a run, with everything the environment added to it.
struct Invocation {
  RunMode mode = RunMode::Deck;
  std::string deck_path;            ///< DECK; empty for standard input (omitted or -)
  std::vector<std::string> tables;  ///< --compare TABLE..., as given (- is standard input)
  double alpha = 0.05;              ///< --alpha, with --compare only
  /// The deck's options; its `plots` with PATH, INERTC_GNUPLOT and INERTC_GNUPLOT_TIMEOUT, its
  /// `progress` empty (run_invocation sets it from `progress`, on the stream it writes to), its
  /// `threads` --threads N, else available_threads(OMP_NUM_THREADS, processors): never 0.
  AdjustmentRequest request;
  /// The phases on standard error: --progress, or a terminal there without --quiet.
  bool progress = false;
  RunTime when;  ///< from SOURCE_DATE_EPOCH, else the clock
};

/// The command line `args` (args[0] the program's name as invoked, which the help's usage line
/// shows, then the arguments) and `env` as a run to make, or as what to print instead of one
/// (--help, --version, a usage error). Never prints, never exits, never throws.
[[nodiscard]] std::variant<Invocation, UsageOutcome> parse_command_line(
    const std::vector<std::string>& args, const Environment& env);

/// `--shard K/N` as the pair (K, N), 1 <= K <= N <= 6^9; throws std::invalid_argument saying
/// what was expected and what was found.
[[nodiscard]] std::pair<int, int> parse_shard(std::string_view text);

/// Runs `invocation`: every output path is checked before anything is read (no output over an
/// input or another output, each writable), then the deck, read from `in` when it is standard
/// input, goes to run_deck, or the tables to run_compare. The listing goes to `out`, messages
/// to `err`. Returns the exit status.
[[nodiscard]] int run_invocation(const Invocation& invocation, std::istream& in, std::ostream& out,
                                 std::ostream& err);

}  // namespace inertc
