#include "inertc/program/invocation.hpp"

#include <CLI/CLI.hpp>
#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>

#include "inertc/deck/deck_error.hpp"
#include "inertc/deck/option_ranges.hpp"
#include "inertc/deck/parse_failure.hpp"
#include "inertc/deck/version.hpp"
#include "inertc/report/output_file.hpp"
#include "inertc/simulator/error_model.hpp"
#include "inertc/solve/threads.hpp"
#include "inertc/study/allocation_search.hpp"

namespace inertc {

namespace {

constexpr const char* kHelpHint = "\nRun 'inertc --help' for the options.\n";

// CLI11's Range prints a double bound with six fixed decimals (1e-9 as 0.000000).
CLI::Validator plain_range(double min, double max) {
  return CLI::Validator(
      [min, max](std::string& text) -> std::string {
        double value = 0.0;
        if (!CLI::detail::lexical_cast(text, value))
          return "expected a number, found " + quote_input(text);
        if (value >= min && value <= max) return {};
        return "expected a number from " + plain_number(min) + " to " + plain_number(max) +
               ", found " + text;  // a number: nothing to escape
      },
      "NUMBER in [" + plain_number(min) + " - " + plain_number(max) + "]");
}

// A usage error whose message is `words` as they stand ("inertc: " and the end given).
UsageOutcome usage_error(const std::string& words) {
  return {kExitUsage, {}, "inertc: " + words};
}

}  // namespace

std::pair<int, int> parse_shard(std::string_view text) {
  const std::string shard_text(text);
  const auto slash = shard_text.find('/');
  try {
    std::size_t used_k = 0, used_n = 0;
    const int shard = std::stoi(shard_text.substr(0, slash), &used_k);
    const int shards = std::stoi(shard_text.substr(slash + 1), &used_n);
    // More slices than the 6^9 schemes would leave some empty (schemes 0 to 0).
    if (slash != std::string::npos && used_k == slash && used_n == shard_text.size() - slash - 1 &&
        shards >= 1 && shard >= 1 && shard <= shards &&
        static_cast<std::uint64_t>(shards) <= kSearchSpaceSize)
      return {shard, shards};
  } catch (const std::exception&) {
    // said below, as every other malformed K/N
  }
  throw std::invalid_argument(
      "--shard: expected K/N with 1 <= K <= N <= " + std::to_string(kSearchSpaceSize) +
      " (6^9, the allocations screened), found " + quote_input(shard_text));
}

std::variant<Invocation, UsageOutcome> parse_command_line(const std::vector<std::string>& args,
                                                          const Environment& env) {
  const auto variable = [&env](const char* name) -> const char* {
    const auto found = env.variables.find(name);
    return found == env.variables.end() ? nullptr : found->second.c_str();
  };
  Invocation run;
  AdjustmentRequest& request = run.request;
  PlotsRequest& plots = request.plots;
  // A bad INERTC_GNUPLOT_TIMEOUT matters only with --plots: said after the parse.
  std::string timeout_error;
  try {
    plots = plots_from_environment(variable("PATH"), variable("INERTC_GNUPLOT"),
                                   variable("INERTC_GNUPLOT_TIMEOUT"));
  } catch (const std::invalid_argument& e) {
    plots = plots_from_environment(variable("PATH"), variable("INERTC_GNUPLOT"));
    timeout_error = e.what();
  }

  CLI::App app{"inertc: least squares adjustment of inertial surveying system data"};
  app.footer(kHelpFooter);
  std::string& deck_path = run.deck_path;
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
  app.add_option("--compare", run.tables,
                 "table of prior results, one scheme per line (CODE DF [VTPV] "
                 "VARIANCE_OF_UNIT_WEIGHT): print the F-tests between nested schemes, judged "
                 "nested by the letters of Figure 2; or the tables of --shard runs: their "
                 "merged ranking; no DECK")
      ->option_text("TABLE...");
  std::string shard_text;
  auto* shard_option =
      app.add_option(
             "--shard", shard_text,
             "screen the K-th of N equal slices of the 6^9 per-category allocations and "
             "write its ranked table (merge the tables with --compare) instead of a listing")
          ->option_text("K/N");
  // Only with --compare: a deck sets its level with ALPHA= on an *OP* card, which its listing
  // shows, so a second way would let the listing and the command line disagree.
  auto* alpha_option =
      app.add_option("--alpha", run.alpha,
                     "significance level of the F-tests with --compare (default 0.05, from "
                     "1e-9 to 0.5); a deck sets it with ALPHA=")
          ->option_text("A")
          ->check(plain_range(kSignificanceRange.min, kSignificanceRange.max));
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
          ->check(CLI::IsMember(error_model_names()));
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

  // CLI11 takes argv's shape, and names the program in the help's usage line by argv[0].
  std::vector<const char*> argv;
  for (const std::string& arg : args) argv.push_back(arg.c_str());
  if (argv.empty()) argv.push_back("inertc");
  try {
    app.parse(static_cast<int>(argv.size()), argv.data());
  } catch (const CLI::ParseError& e) {
    return usage_outcome(app, e, "inertc");
  }
  if (deck_path == kStandardStream) deck_path.clear();
  // The one thread count of the run, resolved here and handed down to every pool.
  if (threads_option->count() > 0) {
    request.threads = threads;
  } else {
    const auto omp = env.variables.find("OMP_NUM_THREADS");
    request.threads = available_threads(omp == env.variables.end() ? nullptr : omp->second.c_str(),
                                        env.processors);
  }
  if (!plots.dir.empty() && !timeout_error.empty()) return usage_error(timeout_error + '\n');
  // CLI11's Range lets NaN through (every comparison with it is false).
  if (alpha_option->count() > 0 &&
      !(run.alpha >= kSignificanceRange.min && run.alpha <= kSignificanceRange.max)) {
    std::ostringstream found;
    found << run.alpha;
    return usage_error("--alpha: expected a number from " + plain_number(kSignificanceRange.min) +
                       " to " + plain_number(kSignificanceRange.max) + ", found " + found.str() +
                       kHelpHint);
  }
  CommandLineUse use{!run.tables.empty(),
                     !deck_path.empty(),
                     alpha_option->count() > 0,
                     request.check_only,
                     plan,
                     simulate_option->count() + errors_option->count() + seed_option->count() > 0,
                     shard_option->count() > 0,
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
  if (const auto misuse = command_line_conflict(use)) return usage_error(*misuse + kHelpHint);

  // "-" is standard output, which takes one document: the listing or that one file.
  const char* to_standard_output = nullptr;
  for (const auto& [option, path] : output_options) {
    if (*path != kStandardStream || std::string_view(option) == "--plots") continue;
    if (to_standard_output)
      return usage_error(std::string(to_standard_output) + " - and " + option +
                         " - both ask for standard output, which takes one file: give one a FILE" +
                         kHelpHint);
    to_standard_output = option;
  }

  // Counted, not looked at: an empty K/N is malformed, not a run without --shard.
  if (shard_option->count() > 0) {
    try {
      std::tie(request.shard, request.shards) = parse_shard(shard_text);
    } catch (const std::invalid_argument& e) {
      return usage_error(e.what() + std::string("\n"));
    }
  }
  if (plan) request.plan = PlanRequest{simulations, error_model_by_name(errors), seed};
  try {
    run.when = run_time(variable("SOURCE_DATE_EPOCH"), env.now_utc_seconds);
  } catch (const std::invalid_argument& e) {
    return usage_error(e.what() + std::string("\n"));
  }
  run.mode = run.tables.empty() ? RunMode::Deck : RunMode::Compare;
  // Progress is for a person watching: on by default only where one may be (a terminal).
  run.progress = progress || (!quiet && env.standard_error_is_terminal);
  return run;
}

int run_invocation(const Invocation& invocation, std::istream& in, std::ostream& out,
                   std::ostream& err) {
  const AdjustmentRequest& request = invocation.request;
  const std::string& deck_path = invocation.deck_path;
  // Before anything is read or computed: no output may replace an input or another output.
  std::vector<NamedFile> inputs;
  // Standard input by its device and inode too, so that `inertc --json deck < deck` is caught.
  inputs.push_back(deck_path.empty() ? NamedFile{"standard input", "/dev/stdin"}
                                     : NamedFile{"DECK", deck_path});
  for (const std::string& table : invocation.tables)
    inputs.push_back({"--compare", table == kStandardStream ? "/dev/stdin" : table});
  std::vector<NamedFile> outputs;
  const std::pair<const char*, const std::string*> named_outputs[] = {
      {"--json", &request.json_path},
      {"--bluebook", &request.exports.bluebook_path},
      {"--geojson", &request.exports.geojson_path},
      {"--kml", &request.exports.kml_path},
      {"--csv", &request.exports.csv_path},
      {"--html", &request.exports.html_path}};
  for (const auto& [option, path] : named_outputs)
    if (!path->empty())
      outputs.push_back({option, *path == kStandardStream ? "/dev/stdout" : *path});
  if (const auto clash = file_clash(inputs, outputs)) {
    err << "inertc: " << *clash << '\n';
    return kExitUsage;
  }
  // Every output can be written, so that an unwritable path fails at once, not after the whole
  // adjustment.
  for (const NamedFile& output : outputs) {
    if (output.path == "/dev/stdout") continue;  // "-": checked as the listing is
    if (const auto problem = output_file_problem(output.path)) {
      err << "inertc: cannot write the " << output.option << " file \"" << output.path
          << "\": " << *problem << '\n';
      return kExitUsage;
    }
  }
  if (!request.plots.dir.empty())
    if (const auto problem = output_directory_problem(request.plots.dir)) {
      err << "inertc: cannot write the --plots directory \"" << request.plots.dir
          << "\": " << *problem << '\n';
      return kExitUsage;
    }

  if (invocation.mode == RunMode::Compare)
    return run_compare(invocation.tables, request.json_path, invocation.alpha, invocation.when, out,
                       err);
  // A directory on standard input reads as an empty deck through a stream: ask the file
  // system what /dev/stdin is.
  const std::string source = deck_path.empty() ? "/dev/stdin" : deck_path;
  const std::string shown = deck_path.empty() ? "-" : deck_path;
  std::optional<std::string> text;
  try {
    if (!is_directory(source))
      text = deck_path.empty() ? read_stream(in) : read_text_file(deck_path);
  } catch (const InputTooLarge& e) {
    err << "inertc: the deck \"" << shown << "\" is not read: " << e.what() << '\n';
    return kExitDeckErrors;
  }
  if (!text) {
    err << "inertc: cannot read deck file \"" << shown << "\": " << unreadable_reason(source)
        << '\n';
    return kExitUsage;
  }
  AdjustmentRequest with_progress = request;
  if (invocation.progress) with_progress.progress = progress_printer(err);
  return run_deck(*text, with_progress, invocation.when, out, err);
}

}  // namespace inertc
