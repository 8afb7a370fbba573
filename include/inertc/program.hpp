#pragma once
/// \file program.hpp
/// What `inertc` does with a deck once its command line is parsed: read the deck, compute its
/// results once (run_results.hpp), write the listing, the JSON and the plots from them, and
/// map the outcome to the exit status. In the library, so that main() only parses the command line
/// and so that the whole run can be tested without a process.

#include <ostream>
#include <string>
#include <string_view>

#include "inertc/run_results.hpp"
#include "inertc/run_time.hpp"

namespace inertc {

/// Exit status of `inertc` (README.md): success, adjustment failed (singular normals,
/// no convergence, an internal error), deck errors, usage (command line, unreadable or
/// unwritable files).
inline constexpr int kExitSuccess = 0;
inline constexpr int kExitAdjustmentFailed = 1;
inline constexpr int kExitDeckErrors = 2;
inline constexpr int kExitUsage = 64;

/// Where `--plots` draws and with what program; an empty `dir`: no plots.
struct PlotsRequest {
  std::string dir;
  std::string gnuplot = "gnuplot";            ///< a name looked up in `search_path`, or a path
  std::string search_path = "/usr/bin:/bin";  ///< the PATH in which to look for it
};

/// What the command line asks of one deck.
struct AdjustmentRequest {
  bool check_only = false;  ///< --check: read and check, print sections 1, 2 and the end
  std::string json_path;    ///< --json FILE; empty: none
  PlotsRequest plots;       ///< --plots DIR
};

/// Reads the deck `text`, then checks or adjusts it as `request` says: the listing goes to
/// `out`, messages to `err`. A deck with errors or an adjustment that fails writes nothing to
/// `out`. Returns the exit status.
[[nodiscard]] int run_deck(std::string_view text, const AdjustmentRequest& request,
                           const RunTime& when, std::ostream& out, std::ostream& err);

/// What run_deck does with a deck's results once they are computed (compute_results): the
/// plots, the listing on `out`, the JSON file, messages on `err`; all of them only print
/// `results`. Returns the exit status (1 for an adjustment that did not converge).
[[nodiscard]] int write_outputs(const Deck& deck, std::string_view text, const RunResults& results,
                                const AdjustmentRequest& request, const RunTime& when,
                                std::ostream& out, std::ostream& err);

/// `--compare TABLE`: the F-test tables of a table of prior results (no deck: nesting is judged
/// by the letters of Figure 2). Returns the exit status.
[[nodiscard]] int run_compare(const std::string& table_path, const std::string& json_path,
                              double alpha, const RunTime& when, std::ostream& out,
                              std::ostream& err);

}  // namespace inertc
