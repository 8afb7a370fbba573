#pragma once
// Runs one of the executables as a user would, with a deck on standard input, and captures
// standard output, standard error and the exit status. Test support only.

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "support/text_files.hpp"

namespace inertc::test {

struct ProcessResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

/// Whether `text` (a listing, a message) contains `part`.
inline bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

#ifdef INERTC_EXE
/// The inertc executable, quoted for a shell command line.
inline const std::string kInertcCommand = std::string("'") + INERTC_EXE + "'";
/// The name the command-line tests give it.
inline const std::string& kExe = kInertcCommand;
#endif

/// Runs `command` (a shell command line) with `input` on standard input.
inline ProcessResult run_process(const std::string& command, const std::string& input = {}) {
  namespace fs = std::filesystem;
  static int counter = 0;
  const fs::path dir = fs::temp_directory_path() / ("inertc-test-" + std::to_string(::getpid()) +
                                                    "-" + std::to_string(counter++));
  fs::create_directories(dir);
  const fs::path in = dir / "stdin", out = dir / "stdout", err = dir / "stderr";
  { std::ofstream(in, std::ios::binary) << input; }
  const std::string line =
      command + " < '" + in.string() + "' > '" + out.string() + "' 2> '" + err.string() + "'";
  const int status = std::system(line.c_str());
  ProcessResult result;
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  result.out = read_file(out);
  result.err = read_file(err);
  fs::remove_all(dir);
  return result;
}

}  // namespace inertc::test
