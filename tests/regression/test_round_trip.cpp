#include <catch2/catch.hpp>
#include <filesystem>
#include <sstream>
#include <string>

#include "inertc/deck/deck_reader.hpp"
#include "inertc/deck/deck_writer.hpp"
#include "support/run_process.hpp"

using inertc::test::read_file;

namespace {

/// The deck without its leading `#` comment lines.
std::string cards_of(const std::string& text) {
  std::istringstream in(text);
  std::string cards;
  for (std::string line; std::getline(in, line);)
    if (line.empty() || line[0] != '#') cards += line + '\n';
  return cards;
}

}  // namespace

TEST_CASE("Every shipped deck reads and writes back to the same cards", "[deck_writer]") {
  namespace fs = std::filesystem;
  int decks = 0;
  for (const auto& entry : fs::directory_iterator(INERTC_DATA_DIR)) {
    if (entry.path().extension() != ".dat") continue;
    INFO(entry.path().filename().string());
    const std::string text = read_file(entry.path());
    const inertc::Deck deck = inertc::read_deck(text);
    CHECK(inertc::deck_text(deck) == cards_of(text));
    ++decks;
  }
  CHECK(decks >= 3);
}

TEST_CASE("The shipped Arizona deck, read back, has Table 2's structure", "[deck_writer]") {
  const inertc::Deck deck = inertc::read_deck(read_file(INERTC_DATA_DIR "/arizona.dat"));
  const auto& net = deck.network;
  CHECK(net.stations.size() == 24);
  CHECK(net.legs.size() == 36);
  CHECK(net.runs.size() == 18);
  CHECK(net.day_count() == 9);
  CHECK(net.direction_day_count() == 18);
  CHECK(net.direction_count() == 4);
  CHECK(net.held.size() == 5);
  CHECK(deck.ellipsoid_from_deck);
  CHECK(deck.ellipsoid.a() == 6378206.4);
  CHECK(deck.scheme_text == "DCA");
  // DCA on this network: 2 x 9 days + 4 x 18 direction-days + 3 x 36 legs.
  CHECK(deck.allocation.total() == 198);
}
