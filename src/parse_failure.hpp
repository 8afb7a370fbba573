#pragma once
// What both executables do when CLI11's parse throws, beside the two main files that alone link
// CLI11: --help and --version print and exit 0; arguments no option takes are named (an unknown
// option with the nearest known one); any other parse error is said in the programs' own words
// (usage_words). Both of these exit 64 (kExitUsage) with the hint to --help.
#include <CLI/CLI.hpp>
#include <iostream>
#include <string>
#include <vector>

#include "inertc/deck/command_line.hpp"

namespace inertc {

/// The exit status of `program` after `app.parse()` threw `e`, having said why on std::cerr
/// (or printed the help or version on std::cout).
inline int exit_after_parse_failure(CLI::App& app, const CLI::ParseError& e,
                                    const std::string& program) {
  const std::string hint = "\nRun '" + program + " --help' for the options.\n";
  if (dynamic_cast<const CLI::CallForHelp*>(&e) || dynamic_cast<const CLI::CallForVersion*>(&e))
    return app.exit(e);
  if (dynamic_cast<const CLI::ExtrasError*>(&e)) {
    std::vector<std::string> known;
    for (const CLI::Option* option : app.get_options()) known.push_back(option->get_name());
    std::cerr << unexpected_arguments(program, app.remaining(), known) << hint;
    return kExitUsage;
  }
  std::cerr << usage_words(program, e.what()) << hint;
  return kExitUsage;
}

}  // namespace inertc
