// The --json document as the program streams it (write_results_json) against nlohmann's dump(2)
// of the same document built whole (results_json), byte for byte, on every shipped deck and on
// the options that add members (correlations, variance components, the robust estimator, the
// snooping's removal, the projection); and the streamed file as output_file.hpp writes it.
#include <catch2/catch.hpp>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <string>

#include "inertc/deck/deck_reader.hpp"
#include "inertc/report/json_writer.hpp"
#include "inertc/report/output_file.hpp"
#include "inertc/results/run_results.hpp"
#include "support/deck_edits.hpp"
#include "support/text_files.hpp"

using inertc::test::read_file;

namespace {

namespace fs = std::filesystem;

void check_streamed_equals_whole(const std::string& deck_text, bool print_times,
                                 const std::string& crs = {}) {
  const inertc::Deck deck = inertc::read_deck(deck_text);
  inertc::RunResults results = inertc::compute_results(deck);
  inertc::add_projection(results, deck, crs);
  std::ostringstream streamed;
  inertc::write_results_json(streamed, deck, results, print_times);
  const std::string whole = inertc::results_json(deck, results, print_times).dump(2) + '\n';
  CHECK(streamed.str().size() == whole.size());
  CHECK(streamed.str() == whole);
}

}  // namespace

TEST_CASE("The streamed JSON document is dump(2) of the whole, on every shipped deck",
          "[json][outputs]") {
  for (const char* name :
       {"arizona", "arizona-calibration", "arizona-study", "arizona-thesis", "tutorial"}) {
    INFO(name);
    check_streamed_equals_whole(read_file(fs::path(INERTC_DATA_DIR) / (std::string(name) + ".dat")),
                                name == std::string("tutorial"));
  }
}

TEST_CASE("The streamed JSON document is dump(2) of the whole with every optional member",
          "[json][outputs]") {
  std::string deck = read_file(fs::path(INERTC_DATA_DIR) / "arizona.dat");
  deck = inertc::test::with_options(deck, "PRINT=RESIDUALS,CORRELATIONS,ACCURACY SNOOP=REMOVE");
  deck = inertc::test::with_options(deck, "VCE=COMPONENT ESTIMATOR=HUBER");
  check_streamed_equals_whole(deck, false, "EPSG:26912");
}

TEST_CASE("write_output_file writes what a writer streams, or leaves the old file", "[outputs]") {
  const fs::path dir =
      fs::temp_directory_path() / ("inertc-streamed-output-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path file = dir / "out.json";
  // Several times the writer's 64 KiB buffer, in pieces that do not divide it.
  std::string expected;
  for (int i = 0; i < 40000; ++i) expected += std::to_string(i) + (i % 7 == 0 ? "\n" : ",");
  CHECK_FALSE(inertc::write_output_file(file.string(), [](std::ostream& out) {
    for (int i = 0; i < 40000; ++i) out << i << (i % 7 == 0 ? "\n" : ",");
  }));
  CHECK(read_file(file) == expected);
  // A writer that fails half way: the old file stays, and no temporary file is left.
  CHECK_THROWS_AS(inertc::write_output_file(file.string(),
                                            [](std::ostream& out) {
                                              out << std::string(200000, 'x');
                                              throw std::runtime_error("half way");
                                            }),
                  std::runtime_error);
  CHECK(read_file(file) == expected);
  CHECK(std::distance(fs::directory_iterator(dir), fs::directory_iterator{}) == 1);
  // A device that takes nothing: the system's reason.
  const auto full = inertc::write_output_file(
      "/dev/full", [](std::ostream& out) { out << std::string(300000, 'y'); });
  REQUIRE(full);
  CHECK(full->find("No space left on device") != std::string::npos);
  fs::remove_all(dir);
}
