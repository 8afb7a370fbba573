#pragma once
/// \file gnuplot_process.hpp
/// How `--plots` runs gnuplot (POSIX): a program looked up on a search path, as a shell
/// would, and run by fork and exec with an argument vector, so that no shell sees the file
/// names. Nothing here knows gnuplot: the program and its arguments are the caller's.

#include <chrono>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace inertc {

/// The program `name` as it would be run: itself if it contains a '/' and is an executable
/// file, else the first executable `dir/name` of the ':'-separated `path` (an empty entry is
/// the current directory). None when there is no such program.
[[nodiscard]] std::optional<std::string> find_program(const std::string& name,
                                                      std::string_view path);

/// What a program run came to.
struct ProgramRun {
  /// Its exit status; 127 when it could not be executed (exec or the change of directory
  /// failed), -1 when it did not exit normally (a signal ended it).
  int exit_status = -1;
  /// Its standard output and standard error, interleaved as it wrote them: gnuplot says
  /// what went wrong on either.
  std::string output;
  /// It had not finished when the timeout came, and was killed (with its process group).
  bool timed_out = false;
};

/// Runs `program` (a path, as find_program gives it) with `arguments` in `directory`, its
/// standard input /dev/null, in a process group of its own, and waits for it: for ever
/// without a `timeout`, else until it has run that long, when it and its group are killed
/// (SIGKILL) and the run is `timed_out`. None when it could not be started (no pipe or no
/// process).
[[nodiscard]] std::optional<ProgramRun> run_program(
    const std::string& program, const std::vector<std::string>& arguments,
    const std::string& directory, std::optional<std::chrono::milliseconds> timeout = {});

}  // namespace inertc
