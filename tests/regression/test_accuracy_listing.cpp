// Sections 9 and 10 and the accuracy JSON as `inertc` writes them for the shipped Arizona deck.
#include <catch2/catch.hpp>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "support/run_in_process.hpp"

using inertc::test::json_request;
using inertc::test::read_file;
using inertc::test::run_in_process;

namespace {

// The shipped deck with an *OP* card asking for correlations, after the *13* record.
std::string with_correlations(const std::string& deck) {
  const auto at = deck.find("*13*");
  const auto next = deck.find('\n', at) + 1;
  return deck.substr(0, next) + "    25*OP*PRINT=RESIDUALS,ACCURACY,CORRELATIONS\n" +
         deck.substr(next);
}

nlohmann::json run_with_json(const std::string& deck, std::string& listing) {
  const auto json_path = std::filesystem::temp_directory_path() / "inertc-accwire-test.json";
  const auto r = run_in_process(deck, json_request(json_path.string()));
  REQUIRE(r.exit_code == 0);
  listing = r.out;
  const nlohmann::json j = nlohmann::json::parse(read_file(json_path));
  std::filesystem::remove(json_path);
  return j;
}

}  // namespace

TEST_CASE("inertc prints section 9 with both minima; section 10 only when asked", "[accwire]") {
  const std::string deck = read_file(std::string(INERTC_DATA_DIR) + "/arizona.dat");
  std::string listing;
  const nlohmann::json j = run_with_json(deck, listing);
  const nlohmann::json& a = j["adjustments"][0];
  CHECK(listing.find(" 9. LENGTH RELATIVE ACCURACIES") != std::string::npos);
  CHECK(listing.find("MINIMUM LENGTH RELATIVE ACCURACY BY ERROR PROPAGATION") != std::string::npos);
  CHECK(listing.find("MINIMUM LENGTH RELATIVE ACCURACY BY LENGTH SHIFTS") != std::string::npos);
  CHECK(listing.find("FGCC HORIZONTAL CLASSIFICATION") != std::string::npos);
  CHECK(listing.find(a["fgcc_class"].get<std::string>()) != std::string::npos);
  CHECK(listing.find("\n10. CORRELATIONS") == std::string::npos);
  REQUIRE(a["length_relative_accuracies"].size() > 5);
  CHECK_FALSE(a.contains("correlations"));

  std::string asked;
  const nlohmann::json k = run_with_json(with_correlations(deck), asked);
  CHECK(asked.find("\n10. CORRELATIONS OF THE SYSTEM PARAMETERS") != std::string::npos);
  REQUIRE(k["adjustments"][0].contains("correlations"));
  CHECK(k["adjustments"][0]["correlations"]["blocks"].size() > 0);
}
