// inertc: the adjustment. Parses the command line, reads the deck, hands it to the library and
// maps the outcome to the exit status: 0 success, 1 adjustment failed, 2 deck errors, 64 usage.
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>

#include "inertc/deck_reader.hpp"
#include "inertc/listing.hpp"
#include "inertc/run_time.hpp"

namespace {

constexpr int kUsage = 64;

std::string read_all(std::istream& in) {
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::int64_t now_utc_seconds() {
  using namespace std::chrono;
  return duration_cast<seconds>(system_clock::now().time_since_epoch()).count();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"inertc: least squares adjustment of inertial surveying system data"};
  std::string deck_path;
  bool check = false;
  app.add_option("DECK", deck_path, "deck file (80-column cards); standard input when omitted");
  app.add_flag("--check", check, "read and check the deck, print sections 1, 2 and the end");
  app.set_version_flag("--version", "inertc " INERTC_VERSION);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : kUsage;
  }

  std::string text;
  if (deck_path.empty()) {
    text = read_all(std::cin);
  } else {
    std::ifstream file(deck_path, std::ios::binary);
    if (!file) {
      std::cerr << "inertc: cannot read deck file \"" << deck_path << "\"\n";
      return kUsage;
    }
    text = read_all(file);
  }

  inertc::RunTime when;
  try {
    when = inertc::run_time(std::getenv("SOURCE_DATE_EPOCH"), now_utc_seconds());
  } catch (const std::invalid_argument& e) {
    std::cerr << "inertc: " << e.what() << '\n';
    return kUsage;
  }

  try {
    const inertc::Deck deck = inertc::read_deck(std::string_view(text));
    if (!check) {
      std::cerr << "inertc: the adjustment is not implemented yet; use --check to read and "
                   "check the deck\n";
      return 1;
    }
    inertc::Listing listing(std::cout, {deck.title, when.utc_seconds});
    inertc::write_check_sections(listing, deck, text);
    std::optional<double> cpu;
    if (!when.reproducible) cpu = static_cast<double>(std::clock()) / CLOCKS_PER_SEC;
    inertc::write_end(listing, 0, cpu);
  } catch (const inertc::DeckError& e) {
    for (const auto& diagnostic : e.diagnostics()) std::cerr << diagnostic.message() << '\n';
    return 2;
  }
  return 0;
}
