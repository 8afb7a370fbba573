// ORDER= through the program: section 3 names the method the deck asks for, the
// "ordering" JSON object carries the same figures, the time only without SOURCE_DATE_EPOCH;
// the poorly determined unknowns are the same under every ORDER.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "support/deck_edits.hpp"
#include "support/numeric_text.hpp"
#include "support/run_in_process.hpp"
#include "support/truth_decks.hpp"

using inertc::test::json_request;
using inertc::test::read_file;
using inertc::test::run_in_process;
using inertc::test::run_process;
using inertc::test::with_options;

namespace {

using inertc::test::kExe;

/// The deck's first adjustment in the --json file, and its listing.
nlohmann::json adjustment_of(const std::string& deck, bool reproducible, std::string& listing) {
  namespace fs = std::filesystem;
  const fs::path file =
      fs::temp_directory_path() / ("inertc-cli-order-" + std::to_string(::getpid()) + ".json");
  // Reproducible: in process, as `SOURCE_DATE_EPOCH=0 inertc` would run it. Not: the
  // executable itself, which takes its time from the clock when the variable is not set.
  const auto r = reproducible ? run_in_process(deck, json_request(file.string()))
                              : run_process(kExe + " --json '" + file.string() + "'", deck);
  REQUIRE(r.exit_code == 0);
  listing = r.out;
  const nlohmann::json j = nlohmann::json::parse(read_file(file));
  fs::remove(file);
  return j["adjustments"][0];
}

nlohmann::json ordering_of(const std::string& deck, bool reproducible, std::string& listing) {
  return adjustment_of(deck, reproducible, listing)["ordering"];
}

}  // namespace

TEST_CASE("ORDER= selects the method of section 3 and of the JSON ordering object", "[cli]") {
  std::optional<nlohmann::json> first_poorly_determined;
  for (const char* method : {"BANKER", "RCM", "AMD", "NATURAL", "METIS"}) {
    INFO(method);
    std::string listing;
    const nlohmann::json a = adjustment_of(
        with_options(inertc::test::arizona_text(), std::string("ORDER=") + method), true, listing);
    const nlohmann::json& o = a["ordering"];
    CHECK(o["method"] == method);
    CHECK(listing.find(std::string(" METHOD OF REORDERING                ") + method) !=
          std::string::npos);
    // 24 stations x 3 + 198 parameters of DCA (data/README.md).
    CHECK(o["unknowns"] == 270);
    CHECK((o["profile"]["after"].get<long>() <= o["profile"]["before"].get<long>()));
    CHECK_FALSE(o.contains("seconds"));
    CHECK(listing.find("NOT PRINTED (SOURCE_DATE_EPOCH IS SET)") != std::string::npos);
    if (std::string(method) == "NATURAL") CHECK(o["profile"]["after"] == o["profile"]["before"]);
    // The poorly determined unknowns are the same whatever the order (their determinacies to
    // rounding: each order factors the matrix differently).
    nlohmann::json unknowns = nlohmann::json::array();
    for (const nlohmann::json& p : a["poorly_determined"]) unknowns.push_back(p["unknown"]);
    CHECK_FALSE(unknowns.empty());
    if (!first_poorly_determined) first_poorly_determined = unknowns;
    CHECK(unknowns == *first_poorly_determined);
  }
}

TEST_CASE("Without SOURCE_DATE_EPOCH the time of the reordering is given", "[cli]") {
  std::string listing;
  const nlohmann::json o = ordering_of(inertc::test::arizona_text(), false, listing);
  // The default, ORDER=AUTO, takes one of its candidates; the time covers all their analyses.
  CHECK(o["requested"] == "AUTO");
  const std::string taken = o["method"];
  CHECK((taken == "AMD" || taken == "METIS" || taken == "BANKER"));
  REQUIRE(o.contains("seconds"));
  CHECK(o["seconds"].get<double>() >= 0.0);
  const std::string label = " TIME TAKEN (ORDERING AND ANALYSIS)";
  const std::size_t at = listing.find(label);
  REQUIRE(at != std::string::npos);
  CHECK(listing.find("NOT PRINTED (SOURCE_DATE_EPOCH IS SET)") == std::string::npos);
  // The listing and the JSON give the same time: the iterations' analyses and, since the run
  // makes covariances, that of the factor at the solution.
  REQUIRE(o.contains("covariance_factor"));
  const double printed = std::stod(listing.substr(at + label.size(), 14));
  CHECK(printed == Approx(o["seconds"].get<double>()).margin(0.0005));
}
