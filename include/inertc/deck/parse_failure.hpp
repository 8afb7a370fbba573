#pragma once
/// \file parse_failure.hpp
/// What both programs make of a CLI11 parse that threw: --help and --version are text for
/// standard output and exit 0; arguments no option takes are named (an unknown option with the
/// nearest known one); any other parse error is said in the programs' own words (usage_words).
/// Both of these exit 64 (kExitUsage) with the hint to --help. Header-only, because only what
/// parses a command line (inertc's invocation.cpp, sim_main.cpp) uses CLI11; in the first stage
/// beside command_line.hpp, for inertc-sim, which links nothing after the simulator.
#include <CLI/CLI.hpp>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "inertc/deck/command_line.hpp"

namespace inertc {

/// What `program` says, and exits with, after `app.parse()` threw `e`.
inline UsageOutcome usage_outcome(const CLI::App& app, const CLI::ParseError& e,
                                  const std::string& program) {
  const std::string hint = "\nRun '" + program + " --help' for the options.\n";
  if (dynamic_cast<const CLI::CallForHelp*>(&e) || dynamic_cast<const CLI::CallForVersion*>(&e)) {
    std::ostringstream out, err;
    const int status = app.exit(e, out, err);
    return {status, out.str(), err.str()};
  }
  if (dynamic_cast<const CLI::ExtrasError*>(&e)) {
    std::vector<std::string> known;
    for (const CLI::Option* option : app.get_options()) known.push_back(option->get_name());
    return {kExitUsage, {}, unexpected_arguments(program, app.remaining(), known) + hint};
  }
  // CLI11 says an option given without its value as "--shard: 1 required TEXT missing": its own
  // type's name, not the value --help shows (K/N), and nothing of what it found instead.
  const std::string words = e.what();
  const auto colon = words.find(": 1 required ");
  constexpr std::string_view kMissing = " missing";
  if (dynamic_cast<const CLI::ArgumentMismatch*>(&e) && colon != std::string::npos &&
      words.ends_with(kMissing)) {
    const std::string name = words.substr(0, colon);
    const auto type_start = colon + std::string_view(": 1 required ").size();
    std::string value = words.substr(type_start, words.size() - kMissing.size() - type_start);
    try {
      const std::string text = app.get_option(name)->get_option_text();
      if (!text.empty() && text != " ") value = text.substr(0, text.find('='));  // UINT=1: UINT
    } catch (const CLI::OptionNotFound&) {
      // CLI11's type name stays
    }
    return {kExitUsage,
            {},
            program + ": " + name + ": expected " + value + " after it, found none" + hint};
  }
  return {kExitUsage, {}, usage_words(program, e.what()) + hint};
}

}  // namespace inertc
