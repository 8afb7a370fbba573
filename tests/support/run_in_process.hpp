#pragma once
// Runs a deck through inertc::run_deck, the function run_invocation hands inertc's deck to, and
// returns what a run of the executable would have given (run_process.hpp): the listing, the
// messages and the exit status, without starting a process. For the tests that feed a deck and
// look at what comes out; what only the executable does (the command line, SOURCE_DATE_EPOCH,
// a deck file argument, standard output that cannot be written, the man pages) stays with
// run_process. Test support only.

#include <exception>
#include <sstream>
#include <string>
#include <string_view>

#include "inertc/program/program.hpp"
#include "inertc/report/run_time.hpp"
#include "support/run_process.hpp"

namespace inertc::test {

/// The run time of `SOURCE_DATE_EPOCH=0 inertc`, with which the golden listings were made:
/// 1970-01-01 00:00:00 UTC and no processor time, so that two runs give the same bytes.
inline constexpr RunTime kReproducibleRunTime{0, true};

/// What `inertc [options] < deck` gives, `request` standing for the options. An exception
/// out of run_deck is exit 1 with the message main() writes for it.
inline ProcessResult run_in_process(std::string_view deck, const AdjustmentRequest& request = {},
                                    const RunTime& when = kReproducibleRunTime) {
  std::ostringstream out, err;
  ProcessResult result;
  try {
    result.exit_code = run_deck(deck, request, when, out, err);
  } catch (const std::exception& e) {
    err << "inertc: internal error: " << e.what() << '\n';
    result.exit_code = kExitAdjustmentFailed;
  }
  result.out = out.str();
  result.err = err.str();
  return result;
}

/// An AdjustmentRequest with `--json path`.
inline AdjustmentRequest json_request(const std::string& path) {
  AdjustmentRequest request;
  request.json_path = path;
  return request;
}

}  // namespace inertc::test
