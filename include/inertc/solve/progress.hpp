#pragma once
/// \file progress.hpp
/// What a run says as it goes (`inertc --progress`; README, the options of `inertc`): one line per
/// phase it reaches (reading, ordering, iteration k of MAXITER, covariances, snooping round r,
/// writing), so that a user of a 316 x 316 grid, which runs for minutes, sees where it is. In the
/// solve stage, the first whose phases last long enough to report; the stages above pass it on.

#include <functional>
#include <string>

namespace inertc {

/// Receives the words of each phase a run begins ("iteration 2 of 10"), without the time or
/// a newline, which the receiver adds (progress_printer() in program.hpp). Empty: nobody
/// listens. Called on the thread that runs the phase; a receiver shared by threads must lock.
/// A run has a few dozen phases, not one per reading or scheme: their words cost nothing.
using ProgressSink = std::function<void(const std::string& phase)>;

/// Tells `progress` that `phase` begins, when anyone listens.
inline void report_phase(const ProgressSink& progress, const std::string& phase) {
  if (progress) progress(phase);
}

}  // namespace inertc
