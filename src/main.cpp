// inertc: the adjustment. Parses the command line, reads the deck, hands it to the library and
// maps the outcome to the exit status: 0 success, 1 adjustment failed, 2 deck errors, 64 usage.
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <iterator>

#include "inertc/program.hpp"
#include "inertc/run_time.hpp"

namespace {

using inertc::kExitAdjustmentFailed;
using inertc::kExitUsage;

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
  inertc::AdjustmentRequest request;
  inertc::PlotsRequest& plots = request.plots;
  if (const char* path = std::getenv("PATH"); path && *path) plots.search_path = path;
  auto* deck_option =
      app.add_option("DECK", deck_path, "deck file (80-column cards); standard input when omitted");
  app.add_flag("--check", request.check_only,
               "read and check the deck, print sections 1, 2 and the end");
  app.add_option("--json", request.json_path, "also write the results as JSON to FILE")
      ->option_text("FILE");
  if (const char* program = std::getenv("INERTC_GNUPLOT"); program && *program)
    plots.gnuplot = program;
  app.add_option("--plots", plots.dir,
                 "also draw the thesis' figures (SVG, PNG, their data as CSV, gnuplot scripts, "
                 "index.html) into DIR")
      ->option_text("DIR");
  app.add_option("--gnuplot", plots.gnuplot,
                 "the gnuplot program for --plots (default: $INERTC_GNUPLOT, else gnuplot on "
                 "PATH)")
      ->option_text("PROGRAM");
  std::vector<std::string> compare_paths;
  double alpha = 0.05;
  auto* compare_option =
      app.add_option("--compare", compare_paths,
                     "table of prior results, one scheme per line (CODE DF [VTPV] "
                     "VARIANCE_OF_UNIT_WEIGHT): print the F-tests between nested schemes, judged "
                     "nested by the letters of Figure 2; or the tables of --shard runs: their "
                     "merged ranking")
          ->option_text("TABLE...")
          ->excludes(deck_option);
  std::string shard_text;
  app.add_option("--shard", shard_text,
                 "screen the K-th of N equal slices of the 6^9 per-category allocations and "
                 "write its ranked table (merge the tables with --compare) instead of a listing")
      ->option_text("K/N")
      ->excludes(compare_option);
  app.add_option("--alpha", alpha, "significance level of the F-tests with --compare")
      ->check(CLI::Range(1e-9, 1.0 - 1e-9));
  app.set_version_flag("--version", "inertc " INERTC_VERSION);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : kExitUsage;
  }

  if (!shard_text.empty()) {
    const auto slash = shard_text.find('/');
    try {
      std::size_t used_k = 0, used_n = 0;
      request.shard = std::stoi(shard_text.substr(0, slash), &used_k);
      request.shards = std::stoi(shard_text.substr(slash + 1), &used_n);
      if (slash == std::string::npos || used_k != slash ||
          used_n != shard_text.size() - slash - 1 || request.shards < 1 || request.shard < 1 ||
          request.shard > request.shards)
        throw std::invalid_argument("range");
    } catch (const std::exception&) {
      std::cerr << "--shard: expected K/N with 1 <= K <= N, found \"" << shard_text << "\"\n";
      return kExitUsage;
    }
  }

  inertc::RunTime when;
  try {
    when = inertc::run_time(std::getenv("SOURCE_DATE_EPOCH"), now_utc_seconds());
  } catch (const std::invalid_argument& e) {
    std::cerr << "inertc: " << e.what() << '\n';
    return kExitUsage;
  }

  try {
    if (!compare_paths.empty())
      return inertc::run_compare(compare_paths, request.json_path, alpha, when, std::cout,
                                 std::cerr);
    std::string text;
    if (deck_path.empty()) {
      text = read_all(std::cin);
    } else {
      std::ifstream file(deck_path, std::ios::binary);
      if (!file) {
        std::cerr << "inertc: cannot read deck file \"" << deck_path << "\"\n";
        return kExitUsage;
      }
      text = read_all(file);
    }
    return inertc::run_deck(text, request, when, std::cout, std::cerr);
  } catch (const std::exception& e) {
    // Nothing should reach here; if something does, say so instead of aborting.
    std::cerr << "inertc: internal error: " << e.what() << '\n';
    return kExitAdjustmentFailed;
  }
}
