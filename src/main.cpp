// inertc: the adjustment. Hands its arguments and environment to parse_command_line, prints what
// a command line that asks for no run gives (--help, --version, a usage error), makes the
// process-wide settings once and runs the rest (invocation.hpp); the exit status is the run's:
// 0 success, 1 adjustment failed, 2 deck errors, 64 usage.
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <string>
#include <variant>
#include <vector>

#include "inertc/program/invocation.hpp"
#include "inertc/program/program.hpp"
#include "inertc/solve/threads.hpp"

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv, argv + argc);
  inertc::Environment env;
  for (const char* name : inertc::kEnvironmentVariables)
    if (const char* value = std::getenv(name)) env.variables[name] = value;
  using namespace std::chrono;
  env.now_utc_seconds = duration_cast<seconds>(system_clock::now().time_since_epoch()).count();
  env.standard_error_is_terminal = isatty(STDERR_FILENO) != 0;
  env.processors = inertc::affinity_processors();

  const auto parsed = inertc::parse_command_line(args, env);
  if (const auto* outcome = std::get_if<inertc::UsageOutcome>(&parsed)) {
    std::cout << outcome->out << std::flush;
    std::cerr << outcome->err;
    return outcome->exit_status;
  }
  const auto& invocation = std::get<inertc::Invocation>(parsed);
  inertc::configure_process();
  try {
    return inertc::run_invocation(invocation, std::cin, std::cout, std::cerr);
  } catch (const std::exception& e) {
    // Nothing should reach here; if something does, say so instead of aborting.
    std::cerr << "inertc: internal error: " << e.what() << '\n';
    return inertc::kExitAdjustmentFailed;
  }
}
