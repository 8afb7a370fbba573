#pragma once
/// \file command_line.hpp
/// What the two programs, `inertc` and `inertc-sim`, share on their command lines: the one
/// exit-status scheme (README "Exit status", inertc(1), inertc-sim(1)), the words of a usage
/// error and `-` for standard input or output. In the first stage because inertc-sim links
/// nothing after the simulator.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace inertc {

/// Exit status of both programs: success; the run failed (inertc: the adjustment, singular
/// normals or no convergence; inertc-sim: the simulation, a blunder that cannot be planted);
/// the input has errors (a deck or a table, each error with its line and columns; inertc only);
/// usage (the command line, an input that cannot be read, an output that cannot be written).
inline constexpr int kExitSuccess = 0;
inline constexpr int kExitAdjustmentFailed = 1;
inline constexpr int kExitDeckErrors = 2;
inline constexpr int kExitUsage = 64;

/// The file name that means standard input (DECK, --compare) or standard output (an output
/// FILE), as in POSIX utilities.
inline constexpr std::string_view kStandardStream = "-";

/// What a command line that asks for no run gives: --help or --version (the text for standard
/// output, exit 0) or a usage error (the message for standard error, with its end, exit 64).
/// A value, so that the parsing can be tested without a process.
struct UsageOutcome {
  int exit_status = kExitUsage;
  std::string out;
  std::string err;
};

/// The known option nearest to `given` by edit distance, when it is near enough to be a typing
/// slip (at most a third of its letters wrong); nothing otherwise.
[[nodiscard]] std::optional<std::string> nearest_option(std::string_view given,
                                                        const std::vector<std::string>& known);

/// What is wrong with the arguments a parser could not place, `extra` in command-line order:
/// the first that looks like an option is named as unknown (with the nearest known option), else
/// the first is named as an argument too many. `program` starts the words ("inertc: ...").
[[nodiscard]] std::string unexpected_arguments(std::string_view program,
                                               const std::vector<std::string>& extra,
                                               const std::vector<std::string>& known);

/// A number as a user writes it: the shortest text that reads back as the same double (0.5,
/// 1e-09, 1000), never std::to_string's six fixed decimals nor 300 digits of a huge bound.
[[nodiscard]] std::string plain_number(double value);

/// The usage message CLI11's own words would make, in the programs' form: prefixed by
/// `program`, a conversion failure said as "OPTION: expected a number, found "TEXT"".
[[nodiscard]] std::string usage_words(std::string_view program, std::string_view cli11_words);

/// The operating system's reason for the last failure (errno), in its own words.
[[nodiscard]] std::string system_reason(int error_number);

}  // namespace inertc
