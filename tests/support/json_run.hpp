#pragma once
// A deck run through run_deck with `--json` to a file of its own, and everything the run gave:
// the exit status, the listing, the messages and the JSON document. For the tests that compare
// the listing with the JSON. Test support only.

#include <unistd.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "support/run_in_process.hpp"

namespace inertc::test {

struct JsonRun {
  int status = 0;
  std::string listing;
  std::string errors;
  nlohmann::json json;  ///< null when no file was written
};

/// `inertc --json FILE < deck`, FILE a temporary file named after `name` and the process, so
/// that tests running at once do not share one; the file is removed.
inline JsonRun run_with_json(std::string_view deck, const std::string& name) {
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() /
      ("inertc-" + name + "-" + std::to_string(::getpid()) + ".json");
  const ProcessResult result = run_in_process(deck, json_request(file.string()));
  JsonRun r{result.exit_code, result.out, result.err, nullptr};
  if (std::filesystem::exists(file)) {
    r.json = nlohmann::json::parse(read_file(file));
    std::filesystem::remove(file);
  }
  return r;
}

}  // namespace inertc::test
