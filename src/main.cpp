// inertc: the adjustment. Parses the command line, reads the deck, hands it to the library and
// maps the outcome to the exit status: 0 success, 1 adjustment failed, 2 deck errors, 64 usage.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdlib>
#include <iostream>
#include <optional>
#include <utility>
#include <vector>

#include "inertc/deck/command_line.hpp"
#include "inertc/deck/deck_error.hpp"
#include "inertc/deck/option_ranges.hpp"
#include "inertc/deck/version.hpp"
#include "inertc/program/program.hpp"
#include "inertc/report/output_file.hpp"
#include "inertc/report/run_time.hpp"
#include "inertc/simulator/error_model.hpp"
#include "inertc/study/allocation_search.hpp"
#include "parse_failure.hpp"

namespace {

using inertc::kExitAdjustmentFailed;
using inertc::kExitUsage;
using inertc::kHelpFooter;

constexpr const char* kHelpHint = "\nRun 'inertc --help' for the options.\n";

// CLI11's Range prints a double bound with six fixed decimals (1e-9 as 0.000000).
CLI::Validator plain_range(double min, double max) {
  return CLI::Validator(
      [min, max](std::string& text) -> std::string {
        double value = 0.0;
        if (!CLI::detail::lexical_cast(text, value))
          return "expected a number, found " + inertc::quote_input(text);
        if (value >= min && value <= max) return {};
        return "expected a number from " + inertc::plain_number(min) + " to " +
               inertc::plain_number(max) + ", found " + text;  // a number: nothing to escape
      },
      "NUMBER in [" + inertc::plain_number(min) + " - " + inertc::plain_number(max) + "]");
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
  // A bad INERTC_GNUPLOT_TIMEOUT matters only with --plots: said after the parse.
  std::string timeout_error;
  try {
    plots = inertc::plots_from_environment(std::getenv("PATH"), std::getenv("INERTC_GNUPLOT"),
                                           std::getenv("INERTC_GNUPLOT_TIMEOUT"));
  } catch (const std::invalid_argument& e) {
    plots = inertc::plots_from_environment(std::getenv("PATH"), std::getenv("INERTC_GNUPLOT"));
    timeout_error = e.what();
  }
  app.footer(inertc::kHelpFooter);
  app.add_option("DECK", deck_path, "deck file (80-column cards); standard input when omitted or -")
      ->option_text(" ");
  app.add_flag("--check", request.check_only,
               "read and check the deck, print sections 1, 2 and the end");
  app.add_option("--json", request.json_path, "also write the results as JSON to FILE")
      ->option_text("FILE");
  app.add_option(
         "--bluebook", request.exports.bluebook_path,
         "also write the adjusted positions of every station as NGS *80* and *86* records to FILE")
      ->option_text("FILE");
  app.add_option("--geojson", request.exports.geojson_path,
                 "also write the network (stations, legs, section 9's lines) as GeoJSON to FILE")
      ->option_text("FILE");
  app.add_option("--kml", request.exports.kml_path,
                 "also write the network with its error ellipses (CONFIDENCE=) as KML to FILE")
      ->option_text("FILE");
  app.add_option("--crs", request.crs,
                 "also give the adjusted positions in the projected CRS (UTM, State Plane: "
                 "EPSG:26912, EPSG:2223), with grid convergence and scale factor")
      ->option_text("EPSG:NNNN");
  app.add_option("--html", request.exports.html_path,
                 "also write the results as one self-contained HTML page to FILE")
      ->option_text("FILE");
  app.add_option("--csv", request.exports.csv_path,
                 "also write the adjusted stations as CSV to FILE")
      ->option_text("FILE");
  app.add_option("--plots", plots.dir,
                 "also draw the thesis' figures (SVG, PNG, their data as CSV, gnuplot scripts, "
                 "index.html) into DIR")
      ->option_text("DIR");
  auto* gnuplot_option =
      app.add_option("--gnuplot", plots.gnuplot,
                     "the gnuplot program for --plots (default: $INERTC_GNUPLOT, else gnuplot on "
                     "PATH)")
          ->option_text("PROGRAM");
  std::vector<std::string> compare_paths;
  double alpha = 0.05;
  app.add_option("--compare", compare_paths,
                 "table of prior results, one scheme per line (CODE DF [VTPV] "
                 "VARIANCE_OF_UNIT_WEIGHT): print the F-tests between nested schemes, judged "
                 "nested by the letters of Figure 2; or the tables of --shard runs: their "
                 "merged ranking; no DECK")
      ->option_text("TABLE...");
  std::string shard_text;
  app.add_option("--shard", shard_text,
                 "screen the K-th of N equal slices of the 6^9 per-category allocations and "
                 "write its ranked table (merge the tables with --compare) instead of a listing")
      ->option_text("K/N");
  // Only with --compare: a deck sets its level with ALPHA= on an *OP* card, which its listing
  // shows, so a second way would let the listing and the command line disagree.
  auto* alpha_option =
      app.add_option("--alpha", alpha,
                     "significance level of the F-tests with --compare (default 0.05, from "
                     "1e-9 to 0.5); a deck sets it with ALPHA=")
          ->option_text("A")
          ->check(plain_range(inertc::kSignificanceRange.min, inertc::kSignificanceRange.max));
  bool plan = false;
  int simulations = 0;
  std::string errors = "ideal";
  std::uint64_t seed = 1;
  app.add_flag(
      "--plan", plan,
      "plan the deck's survey: the propagated accuracies and FGCC class it will reach (its "
      "readings may leave their coordinates blank)");
  auto* simulate_option =
      app.add_option("--simulate", simulations, "with --plan: fly and adjust K simulated surveys")
          ->option_text("K")
          ->check(CLI::Range(0, 100000));
  auto* errors_option =
      app.add_option("--errors", errors,
                     "with --plan --simulate: the simulated surveys' errors, ideal or thesis")
          ->option_text("ideal|thesis")
          ->check(CLI::IsMember(inertc::error_model_names()));
  auto* seed_option =
      app.add_option("--seed", seed, "with --plan --simulate: the first simulated survey's seed")
          ->option_text("N");
  unsigned threads = 0;
  auto* threads_option =
      app.add_option("--threads", threads,
                     "threads of the study, the allocation search and the snooping's tests "
                     "(default: OMP_NUM_THREADS, else the processors of the CPU affinity); the "
                     "results do not depend on it")
          ->option_text("N")
          ->check(CLI::Range(1, 4096));
  bool progress = false;
  bool quiet = false;
  app.add_flag(
      "--progress", progress,
      "one line per phase on standard error (reading, ordering, each iteration, covariances, "
      "snooping rounds, writing) with the seconds elapsed; the default when standard error is a "
      "terminal");
  app.add_flag("--quiet", quiet, "no progress lines, even on a terminal");
  app.set_version_flag("--version", "inertc " INERTC_VERSION);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return inertc::exit_after_parse_failure(app, e, "inertc");
  }
  if (deck_path == inertc::kStandardStream) deck_path.clear();
  // The one thread setting is OpenMP's (available_threads() in threads.hpp): --threads N is
  // OMP_NUM_THREADS=N for this process, set before any pool or OpenMP team starts.
  if (threads_option->count() > 0) setenv("OMP_NUM_THREADS", std::to_string(threads).c_str(), 1);
  if (!plots.dir.empty() && !timeout_error.empty()) {
    std::cerr << "inertc: " << timeout_error << '\n';
    return kExitUsage;
  }
  // CLI11's Range lets NaN through (every comparison with it is false).
  if (alpha_option->count() > 0 &&
      !(alpha >= inertc::kSignificanceRange.min && alpha <= inertc::kSignificanceRange.max)) {
    std::cerr << "inertc: --alpha: expected a number from "
              << inertc::plain_number(inertc::kSignificanceRange.min) << " to "
              << inertc::plain_number(inertc::kSignificanceRange.max) << ", found " << alpha
              << kHelpHint;
    return kExitUsage;
  }
  inertc::CommandLineUse use{
      !compare_paths.empty(),
      !deck_path.empty(),
      alpha_option->count() > 0,
      request.check_only,
      plan,
      simulate_option->count() + errors_option->count() + seed_option->count() > 0,
      !shard_text.empty(),
      progress,
      quiet,
      gnuplot_option->count() > 0,
      {}};
  const std::pair<const char*, const std::string*> output_options[] = {
      {"--json", &request.json_path},
      {"--bluebook", &request.exports.bluebook_path},
      {"--geojson", &request.exports.geojson_path},
      {"--kml", &request.exports.kml_path},
      {"--csv", &request.exports.csv_path},
      {"--html", &request.exports.html_path},
      {"--plots", &plots.dir}};
  for (const auto& [option, path] : output_options)
    if (!path->empty()) use.outputs.push_back(option);
  // Not a file, but an addition to the adjustment's results as the outputs are.
  if (!request.crs.empty()) use.outputs.push_back("--crs");
  if (const auto misuse = inertc::command_line_conflict(use)) {
    std::cerr << "inertc: " << *misuse << kHelpHint;
    return kExitUsage;
  }

  // Before anything is read or computed: no output may replace an input or another output.
  std::vector<inertc::NamedFile> inputs;
  // Standard input by its device and inode too, so that `inertc --json deck < deck` is caught.
  inputs.push_back(deck_path.empty() ? inertc::NamedFile{"standard input", "/dev/stdin"}
                                     : inertc::NamedFile{"DECK", deck_path});
  for (const std::string& table : compare_paths)
    inputs.push_back({"--compare", table == inertc::kStandardStream ? "/dev/stdin" : table});
  std::vector<inertc::NamedFile> outputs;
  const std::pair<const char*, const std::string*> named_outputs[] = {
      {"--json", &request.json_path},
      {"--bluebook", &request.exports.bluebook_path},
      {"--geojson", &request.exports.geojson_path},
      {"--kml", &request.exports.kml_path},
      {"--csv", &request.exports.csv_path},
      {"--html", &request.exports.html_path}};
  // "-" is standard output, which takes one document: the listing or that one file.
  const char* to_standard_output = nullptr;
  for (const auto& [option, path] : named_outputs) {
    if (path->empty()) continue;
    if (*path == inertc::kStandardStream) {
      if (to_standard_output) {
        std::cerr << "inertc: " << to_standard_output << " - and " << option
                  << " - both ask for standard output, which takes one file: give one a FILE"
                  << kHelpHint;
        return kExitUsage;
      }
      to_standard_output = option;
      outputs.push_back({option, "/dev/stdout"});
    } else {
      outputs.push_back({option, *path});
    }
  }
  if (const auto clash = inertc::file_clash(inputs, outputs)) {
    std::cerr << "inertc: " << *clash << '\n';
    return kExitUsage;
  }

  // Before anything is read or computed: every output can be written, so that an unwritable
  // path fails at once, not after the whole adjustment.
  for (const inertc::NamedFile& output : outputs) {
    if (output.path == "/dev/stdout") continue;  // "-": checked as the listing is
    if (const auto problem = inertc::output_file_problem(output.path)) {
      std::cerr << "inertc: cannot write the " << output.option << " file \"" << output.path
                << "\": " << *problem << '\n';
      return kExitUsage;
    }
  }
  if (!plots.dir.empty())
    if (const auto problem = inertc::output_directory_problem(plots.dir)) {
      std::cerr << "inertc: cannot write the --plots directory \"" << plots.dir
                << "\": " << *problem << '\n';
      return kExitUsage;
    }

  if (plan)
    request.plan = inertc::PlanRequest{simulations, inertc::error_model_by_name(errors), seed};

  if (!shard_text.empty()) {
    const auto slash = shard_text.find('/');
    try {
      std::size_t used_k = 0, used_n = 0;
      request.shard = std::stoi(shard_text.substr(0, slash), &used_k);
      request.shards = std::stoi(shard_text.substr(slash + 1), &used_n);
      // More slices than the 6^9 schemes would leave some empty (schemes 0 to 0).
      if (slash == std::string::npos || used_k != slash ||
          used_n != shard_text.size() - slash - 1 || request.shards < 1 || request.shard < 1 ||
          request.shard > request.shards ||
          static_cast<std::uint64_t>(request.shards) > inertc::kSearchSpaceSize)
        throw std::invalid_argument("range");
    } catch (const std::exception&) {
      std::cerr << "inertc: --shard: expected K/N with 1 <= K <= N <= " << inertc::kSearchSpaceSize
                << " (6^9, the allocations screened), found " << inertc::quote_input(shard_text)
                << '\n';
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
    // A directory on standard input reads as an empty deck through std::cin: ask the file
    // system what /dev/stdin is.
    const std::string source = deck_path.empty() ? "/dev/stdin" : deck_path;
    std::optional<std::string> text;
    try {
      if (!inertc::is_directory(source))
        text =
            deck_path.empty() ? inertc::read_stream(std::cin) : inertc::read_text_file(deck_path);
    } catch (const inertc::InputTooLarge& e) {
      std::cerr << "inertc: the deck \"" << (deck_path.empty() ? "-" : deck_path)
                << "\" is not read: " << e.what() << '\n';
      return inertc::kExitDeckErrors;
    }
    if (!text) {
      std::cerr << "inertc: cannot read deck file \"" << (deck_path.empty() ? "-" : deck_path)
                << "\": " << inertc::unreadable_reason(source) << '\n';
      return kExitUsage;
    }
    // Progress is for a person watching: on by default only where one may be (a terminal).
    if (progress || (!quiet && isatty(STDERR_FILENO)))
      request.progress = inertc::progress_printer(std::cerr);
    return inertc::run_deck(*text, request, when, std::cout, std::cerr);
  } catch (const std::exception& e) {
    // Nothing should reach here; if something does, say so instead of aborting.
    std::cerr << "inertc: internal error: " << e.what() << '\n';
    return kExitAdjustmentFailed;
  }
}
