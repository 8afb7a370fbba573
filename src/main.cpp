// inertc: the adjustment. Parses the command line, reads the deck, hands it to the library and
// maps the outcome to the exit status: 0 success, 1 adjustment failed, 2 deck errors, 64 usage.
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <iterator>

#include "inertc/error_model.hpp"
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
  app.add_option("--bluebook", request.exports.bluebook_path,
                 "also write the adjusted positions of every station as *80* cards to FILE")
      ->option_text("FILE");
  app.add_option("--geojson", request.exports.geojson_path,
                 "also write the network (stations, legs, section 9's lines) as GeoJSON to FILE")
      ->option_text("FILE");
  app.add_option("--kml", request.exports.kml_path,
                 "also write the network with its 95 % error ellipses as KML to FILE")
      ->option_text("FILE");
  app.add_option("--csv", request.exports.csv_path,
                 "also write the adjusted stations as CSV to FILE")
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
  std::string compare_path;
  double alpha = 0.05;
  app.add_option("--compare", compare_path,
                 "table of prior results, one scheme per line (CODE DF [VTPV] "
                 "VARIANCE_OF_UNIT_WEIGHT): print the F-tests between nested schemes, judged "
                 "nested by the letters of Figure 2")
      ->option_text("TABLE")
      ->excludes(deck_option);
  app.add_option("--alpha", alpha, "significance level of the F-tests with --compare")
      ->check(CLI::Range(1e-9, 1.0 - 1e-9));
  bool plan = false;
  int simulations = 0;
  std::string errors = "ideal";
  std::uint64_t seed = 1;
  auto* plan_flag = app.add_flag(
      "--plan", plan,
      "plan the deck's survey: the propagated accuracies and FGCC class it will reach (its "
      "readings may leave their coordinates blank)");
  app.add_option("--simulate", simulations, "with --plan: fly and adjust K simulated surveys")
      ->option_text("K")
      ->check(CLI::Range(0, 100000))
      ->needs(plan_flag);
  app.add_option("--errors", errors,
                 "with --plan --simulate: the simulated surveys' errors, ideal or thesis")
      ->check(CLI::IsMember(inertc::error_model_names()))
      ->needs(plan_flag);
  app.add_option("--seed", seed, "with --plan --simulate: the first simulated survey's seed")
      ->needs(plan_flag);
  plan_flag->excludes(app.get_option("--check"));
  app.set_version_flag("--version", "inertc " INERTC_VERSION);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : kExitUsage;
  }

  if (plan)
    request.plan = inertc::PlanRequest{simulations, inertc::error_model_by_name(errors), seed};

  inertc::RunTime when;
  try {
    when = inertc::run_time(std::getenv("SOURCE_DATE_EPOCH"), now_utc_seconds());
  } catch (const std::invalid_argument& e) {
    std::cerr << "inertc: " << e.what() << '\n';
    return kExitUsage;
  }

  try {
    if (!compare_path.empty())
      return inertc::run_compare(compare_path, request.json_path, alpha, when, std::cout,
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
