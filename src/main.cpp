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
#include "inertc/listing_study.hpp"
#include "inertc/run_time.hpp"
#include "inertc/study.hpp"
#include "inertc/study_json.hpp"

namespace {

constexpr int kUsage = 64;

std::string read_all(std::istream& in) {
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::int64_t now_utc_seconds() {
  using namespace std::chrono;
  return duration_cast<seconds>(system_clock::now().time_since_epoch()).count();
}

// --compare: the F-test tables of a table of prior results (no deck, so nesting by the
// letters of Figure 2). Exit 2 when the table cannot be read.
int compare(const std::string& text, const std::string& path, bool json, double alpha,
            std::int64_t utc_seconds) {
  try {
    const inertc::Study study =
        inertc::compare_prior_results(inertc::read_prior_results(text), alpha);
    if (json) {
      nlohmann::ordered_json out;
      out["study"] = inertc::study_json(study);
      std::cout << out.dump(2) << '\n';
      return 0;
    }
    inertc::Listing listing(std::cout, {"COMPARISON OF PRIOR RESULTS " + path, utc_seconds});
    inertc::write_study(listing, study, nullptr);
    return 0;
  } catch (const inertc::PriorResultsError& e) {
    std::cerr << path << ": " << e.what() << '\n';
    return 2;
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"inertc: least squares adjustment of inertial surveying system data"};
  std::string deck_path;
  bool check = false;
  auto* deck_option =
      app.add_option("DECK", deck_path, "deck file (80-column cards); standard input when omitted");
  app.add_flag("--check", check, "read and check the deck, print sections 1, 2 and the end");
  std::string compare_path;
  bool json = false;
  double alpha = 0.05;
  app.add_option("--compare", compare_path,
                 "table of prior results (CODE DF [VTPV] VARIANCE per line): print the F-tests "
                 "between nested schemes, nesting judged by the letters of Figure 2")
      ->excludes(deck_option);
  app.add_flag("--json", json, "write JSON instead of the listing");
  app.add_option("--alpha", alpha, "significance level of the F-tests with --compare")
      ->check(CLI::Range(1e-9, 1.0 - 1e-9));
  app.set_version_flag("--version", "inertc " INERTC_VERSION);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : kUsage;
  }

  if (!compare_path.empty()) {
    std::ifstream file(compare_path, std::ios::binary);
    if (!file) {
      std::cerr << "inertc: cannot read table \"" << compare_path << "\"\n";
      return kUsage;
    }
    const char* epoch = std::getenv("SOURCE_DATE_EPOCH");
    std::int64_t when = now_utc_seconds();
    try {
      when = inertc::run_time(epoch, when).utc_seconds;
    } catch (const std::invalid_argument& e) {
      std::cerr << "inertc: " << e.what() << '\n';
      return kUsage;
    }
    return compare(read_all(file), compare_path, json, alpha, when);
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
