#include "inertc/program/program.hpp"

#include <fmt/format.h>
#include <malloc.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

#include "inertc/adjustment/adjustment.hpp"
#include "inertc/adjustment/covariance_cliques.hpp"
#include "inertc/deck/deck_checks.hpp"
#include "inertc/deck/deck_error.hpp"
#include "inertc/deck/deck_reader.hpp"
#include "inertc/deck/version.hpp"
#include "inertc/report/bluebook_writer.hpp"
#include "inertc/report/geojson_writer.hpp"
#include "inertc/report/html_report.hpp"
#include "inertc/report/json_search.hpp"
#include "inertc/report/json_writer.hpp"
#include "inertc/report/kml_writer.hpp"
#include "inertc/report/listing.hpp"
#include "inertc/report/listing_adjustment.hpp"
#include "inertc/report/listing_study.hpp"
#include "inertc/report/output_file.hpp"
#include "inertc/report/plots.hpp"
#include "inertc/report/search_report.hpp"
#include "inertc/report/stations_csv.hpp"
#include "inertc/results/map_datum.hpp"
#include "inertc/results/planner.hpp"
#include "inertc/results/run_results.hpp"
#include "inertc/solve/solver.hpp"
#include "inertc/study/allocation_search.hpp"
#include "inertc/study/prior_results.hpp"
#include "inertc/study/study.hpp"

namespace inertc {

namespace {

std::string read_all(std::istream& in, std::size_t limit) {
  std::string text;
  std::array<char, 1 << 16> buffer{};
  while (in) {
    in.read(buffer.data(), buffer.size());
    const auto n = static_cast<std::size_t>(in.gcount());
    if (n > limit - text.size()) throw InputTooLarge(limit);
    text.append(buffer.data(), n);
  }
  return text;
}

std::string size_in_words(std::size_t bytes) {
  return std::to_string(bytes) + " bytes" +
         (bytes % (1 << 20) == 0 ? " (" + std::to_string(bytes >> 20) + " MiB)" : "");
}

// Writes what `write` produces to `path` (output_file.hpp) as it is produced; false (with the
// message naming `what` and the system's reason on `err`) when it cannot.
bool write_file(const std::string& path, const OutputWriter& write, std::string_view what,
                std::ostream& out, std::ostream& err) {
  if (path == kStandardStream) {  // in the listing's place (main allows one such file)
    write(out);
    out.flush();
    if (out) return true;
    err << "inertc: cannot write the " << what << " file to standard output\n";
    return false;
  }
  const std::optional<std::string> failure = write_output_file(path, write);
  if (!failure) return true;
  err << "inertc: cannot write the " << what << " file \"" << path << "\": " << *failure << '\n';
  return false;
}

bool write_text_file(const std::string& path, const std::string& text, std::string_view what,
                     std::ostream& out, std::ostream& err) {
  return write_file(
      path, [&text](std::ostream& o) { o << text; }, what, out, err);
}

// Writes a JSON document to `path`; false (with the message on `err`) when it cannot.
bool write_json_file(const std::string& path, const Json& document, std::string_view what,
                     std::ostream& out, std::ostream& err) {
  return write_file(
      path, [&document](std::ostream& o) { write_json(o, document); }, what, out, err);
}

// --bluebook, --geojson, --kml, --csv: each a pure function of the results. Every file asked
// for is tried, so that one unwritable path does not keep the others from being written.
bool write_exports(const Deck& deck, const RunResults& results, const ExportRequest& exports,
                   const RunTime& /*when*/, std::ostream& out, std::ostream& err) {
  const NetworkMap& map = results.network;
  bool ok = true;
  if (!exports.bluebook_path.empty()) {
    std::vector<AdjustedStation> stations;
    for (const MapStation& s : map.stations) stations.push_back(s.adjusted);
    ok = write_file(
             exports.bluebook_path, [&](std::ostream& o) { write_bluebook(deck, stations, o); },
             "Blue Book", out, err) &&
         ok;
  }
  if (!exports.geojson_path.empty() || !exports.kml_path.empty()) {
    // RFC 7946 and KML mean WGS 84: the map goes there first (run_deck checked the datum).
    const NetworkMap wgs84 =
        on_wgs84(map, map_datum_epsg(deck.ellipsoid, deck.ellipsoid_from_deck));
    if (!exports.geojson_path.empty()) {
      ok =
          write_json_file(exports.geojson_path, geojson_document(wgs84), "GeoJSON", out, err) && ok;
      // One file per kind of feature beside it, for GIS converters; not for standard output,
      // which holds the one document.
      if (exports.geojson_path != "-") {
        for (const MapLayer layer : kMapLayers) {
          ok = write_json_file(geojson_layer_path(exports.geojson_path, layer),
                               geojson_layer(wgs84, layer), "GeoJSON", out, err) &&
               ok;
        }
      }
    }
    if (!exports.kml_path.empty())
      ok = write_text_file(exports.kml_path, kml_document(wgs84), "KML", out, err) && ok;
  }
  if (!exports.csv_path.empty())
    ok = write_text_file(exports.csv_path, stations_csv(map), "CSV", out, err) && ok;
  return ok;
}

// A listing that could not be written (a full disk, a closed standard output) is lost: say so
// rather than exit 0 with nothing to show for it.
bool listing_written(std::ostream& out, std::ostream& err) {
  out.flush();
  if (out) return true;
  err << "inertc: cannot write the listing to standard output (disk full, or output closed?)\n";
  return false;
}

std::optional<double> processor_seconds(const RunTime& when) {
  if (when.reproducible) return std::nullopt;
  return static_cast<double>(std::clock()) / CLOCKS_PER_SEC;
}

int check(const Deck& deck, std::string_view text, const RunTime& when, std::ostream& out,
          std::ostream& err) {
  Listing listing(out, {deck.title, when.utc_seconds});
  write_check_sections(listing, deck, text);
  write_end(listing, 0, processor_seconds(when));
  return listing_written(out, err) ? kExitSuccess : kExitUsage;
}

// The SVG figures gnuplot drew into `dir` (none when it was not asked for or not run), in the
// order of their names: the thesis' figure number first.
std::vector<HtmlFigure> drawn_figures(const std::string& dir) {
  std::vector<HtmlFigure> figures;
  if (dir.empty()) return figures;
  std::error_code ignored;
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ignored))
    if (entry.path().extension() == ".svg" && entry.path().filename().string().rfind("fig", 0) == 0)
      files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  for (const auto& file : files)
    if (auto text = read_text_file(file.string()))
      figures.push_back({file.stem().string(), std::move(*text)});
  return figures;
}

// The plots are made before the listing, whose end says what became of them.
std::vector<std::string> make_plots(const PlotsRequest& plots, const Deck& deck,
                                    const RunResults& results, std::ostream& err, bool& io_error) {
  if (plots.dir.empty()) return {};
  if (!results.adjustment.converged)
    return {"PLOTS SKIPPED: the adjustment did not converge, its results are not a solution"};
  const PlotsOutcome outcome = plot_results(plots.dir, deck, results, plots.gnuplot,
                                            plots.search_path, plots.timeout_seconds);
  if (outcome.io_error) {
    err << "inertc: " << *outcome.io_error << '\n';
    io_error = true;
  } else if (outcome.skipped) {
    err << "inertc: plots skipped: " << *outcome.skipped << '\n';
  }
  return plots_notes(plots.dir, outcome);
}

}  // namespace

// The results are computed once (compute_results); the listing, the JSON and the plots only
// print them. The listing is written only once the adjustment has been made, so that a failed
// one leaves standard output empty. A run that does not converge still prints its listing,
// which says why, and writes its JSON (converged: false), but exits 1: its results are not a
// solution.
int write_outputs(const Deck& given, std::string_view text, const RunResults& results,
                  const AdjustmentRequest& request, const RunTime& when, std::ostream& out,
                  std::ostream& err) {
  // SNOOP=REMOVE: the adjustment printed is that of the deck without the suspects' cards.
  const Deck& deck = results.printed_deck ? *results.printed_deck : given;
  bool plots_io_error = false;
  if (!request.plots.dir.empty()) report_phase(request.progress, "drawing the figures (--plots)");
  const std::vector<std::string> notes =
      make_plots(request.plots, deck, results, err, plots_io_error);
  bool listing_ok = true;
  // The sections the listing leaves out, which the HTML page names too.
  std::map<Section, std::string> skipped;
  if (!file_on_standard_output(request)) {
    report_phase(request.progress, "writing the listing");
    Listing listing(out, {deck.title, when.utc_seconds});
    write_listing(listing, deck, results, {text, !when.reproducible});
    write_end(listing, results.adjustments(), processor_seconds(when), notes);
    listing_ok = listing_written(out, err);
    skipped = listing.skipped();
  } else if (!request.exports.html_path.empty()) {
    // Standard output holds another file: the listing is made only to learn what it leaves
    // out, and its text goes nowhere (a stream without a buffer writes nothing).
    std::ostream unused(nullptr);
    Listing listing(unused, {deck.title, when.utc_seconds});
    write_listing(listing, deck, results, {text, !when.reproducible});
    skipped = listing.skipped();
  }
  if (!request.json_path.empty()) report_phase(request.progress, "writing the JSON (--json)");
  // Written as it is made: the document of a large network is never held whole.
  if (!request.json_path.empty() &&
      !write_file(
          request.json_path,
          [&](std::ostream& o) { write_results_json(o, deck, results, !when.reproducible); },
          "JSON", out, err))
    return kExitUsage;
  bool html_ok = true;
  if (!request.exports.html_path.empty()) {
    report_phase(request.progress, "writing the HTML page (--html)");
    const HtmlContext context{when.utc_seconds, !when.reproducible, skipped, notes,
                              drawn_figures(request.plots.dir)};
    html_ok = write_text_file(request.exports.html_path, html_report(deck, results, context),
                              "HTML", out, err);
  }
  const ExportRequest& e = request.exports;
  if (!e.bluebook_path.empty() || !e.geojson_path.empty() || !e.kml_path.empty() ||
      !e.csv_path.empty())
    report_phase(request.progress, "writing the positions (--bluebook, --geojson, --kml, --csv)");
  if (!write_exports(deck, results, request.exports, when, out, err) || !html_ok) return kExitUsage;
  if (const auto& t = results.without_far_readings; t && t->adopted && !t->kept_out.empty()) {
    const auto named = [](const std::vector<int>& lines) {
      return fmt::format("deck line{} {}", lines.size() == 1 ? "" : "s", fmt::join(lines, ", "));
    };
    err << "inertc: the deck as read did not converge; adjusted without " << named(t->kept_out);
    const std::vector<int> accepted = t->not_put_back();
    if (accepted.empty()) {
      err << ", far from its station and rejected when tested back in (the summary names it)\n";
    } else {
      const std::vector<int> rejected = t->rejected_lines();
      err << ", far from their stations: ";
      if (!rejected.empty()) err << named(rejected) << " rejected when tested back in; ";
      err << named(accepted) << " accepted back in, but " << t->put_back_failed
          << " (the summary names them)\n";
    }
  }
  if (!results.adjustment.converged) {
    err << "inertc: " << convergence_failure(deck, results.adjustment) << "\ninertc: likely cause: "
        << likely_divergence_cause(results.checks, deck.options.far_reading) << '\n';
    return kExitAdjustmentFailed;
  }
  return plots_io_error || !listing_ok ? kExitUsage : kExitSuccess;
}

namespace {

// --shard K/N: the slice's table on `out`, no listing. The deck's adjustment gives the station
// coordinates the screening is linearised at.
int shard(const Deck& deck, const AdjustmentRequest& request, std::ostream& out,
          std::ostream& err) {
  const AdjustmentResult result =
      adjust(deck, {.covariance_cliques = listing_cliques(true), .progress = request.progress});
  if (!result.converged) {
    err << "inertc: " << convergence_failure(deck, result) << '\n';
    return kExitAdjustmentFailed;
  }
  const AllocationScreen screen(deck, result);
  SearchRequest search;
  search.mode = SearchMode::Exhaustive;
  search.slice = shard_slice(request.shard, request.shards);
  search.exact = 0;
  search.threads = request.threads;
  report_phase(request.progress, "screening shard " + std::to_string(request.shard) + " of " +
                                     std::to_string(request.shards));
  out << shard_table(run_allocation_search(deck, screen, search));
  return listing_written(out, err) ? 0 : kExitUsage;
}

// Reads the tables of --compare; false (the message on `err`, `status` set) when one cannot be.
bool read_tables(const std::vector<std::string>& paths, std::vector<TableText>& tables, int& status,
                 std::ostream& err) {
  for (const std::string& path : paths) {
    std::optional<std::string> text;
    try {
      text = read_text_file(path);
    } catch (const InputTooLarge& e) {
      err << "inertc: the table \"" << path << "\" is not read: " << e.what() << '\n';
      status = kExitDeckErrors;
      return false;
    }
    if (!text) {
      err << "inertc: cannot read the table of prior results \"" << path
          << "\": " << unreadable_reason(path) << '\n';
      status = kExitUsage;
      return false;
    }
    tables.push_back({path, std::move(*text)});
  }
  return true;
}

}  // namespace

// There is no deck, hence no network: which schemes are nested is judged by the letters of
// Figure 2.
int compare_prior_results_table(const TableText& table, const std::string& json_path, double alpha,
                                const RunTime& when, std::ostream& out, std::ostream& err) {
  Study study;
  try {
    study = compare_prior_results(read_prior_results(table.text), alpha);
  } catch (const PriorResultsError& e) {
    err << table.name << ": " << e.what() << '\n';
    return kExitDeckErrors;
  }
  bool listing_ok = true;
  if (json_path != kStandardStream) {
    Listing listing(out, {"COMPARISON OF PRIOR RESULTS: " + table.name, when.utc_seconds});
    write_study(listing, study, nullptr);
    write_end(listing, 0, processor_seconds(when));
    listing_ok = listing_written(out, err);
  }
  if (!json_path.empty() && !write_json_file(json_path, compare_json(study), "JSON", out, err))
    return kExitUsage;
  return listing_ok ? kExitSuccess : kExitUsage;
}

int merge_shard_table_files(const std::vector<TableText>& tables, const std::string& json_path,
                            const RunTime& when, std::ostream& out, std::ostream& err) {
  std::vector<std::string> texts;
  std::vector<std::string> names;
  for (const TableText& table : tables) {
    if (!is_shard_table(table.text)) {
      err << "inertc: " << table.name
          << " is not a shard table of inertc --shard (no \"#! search\" line); several "
             "tables are merged only as shards\n";
      return kExitUsage;
    }
    texts.push_back(table.text);
    names.push_back(table.name);
  }
  AllocationSearch search;
  std::size_t current = 0;
  try {
    std::vector<std::string> one(1);
    for (current = 0; current < texts.size(); ++current) {  // each table's errors by its name
      one.front() = texts[current];
      (void)merge_shard_tables(one, 0);
    }
    // Every scheme once: a missing shard (a job that failed) would rank the others alone.
    search = merge_shard_tables(texts, 20, names, true);
  } catch (const PriorResultsError& e) {
    err << names[std::min(current, names.size() - 1)] << ": " << e.what() << '\n';
    return kExitDeckErrors;
  } catch (const std::invalid_argument& e) {
    err << "inertc: " << e.what() << '\n';
    return kExitDeckErrors;
  }
  if (json_path != kStandardStream) {
    Listing listing(out, {"MERGED ALLOCATION SEARCH: " + std::to_string(tables.size()) + " SHARDS",
                          when.utc_seconds});
    listing.section(Section::Study);
    write_allocation_search(listing, search, false);
    write_end(listing, 0, processor_seconds(when));
    if (!listing_written(out, err)) return kExitUsage;
  }
  if (!json_path.empty()) {
    Json document = document_head();
    document["search"] = search_json(search);
    if (!write_json_file(json_path, document, "JSON", out, err)) return kExitUsage;
  }
  return kExitSuccess;
}

int compare_tables(const std::vector<TableText>& tables, const std::string& json_path, double alpha,
                   const RunTime& when, std::ostream& out, std::ostream& err) {
  if (tables.size() == 1 && !is_shard_table(tables.front().text))
    return compare_prior_results_table(tables.front(), json_path, alpha, when, out, err);
  return merge_shard_table_files(tables, json_path, when, out, err);
}

int run_compare(const std::vector<std::string>& paths, const std::string& json_path, double alpha,
                const RunTime& when, std::ostream& out, std::ostream& err) {
  std::vector<TableText> tables;
  int status = kExitSuccess;
  if (!read_tables(paths, tables, status, err)) return status;
  return compare_tables(tables, json_path, alpha, when, out, err);
}

std::optional<std::string> command_line_conflict(const CommandLineUse& use) {
  if (use.compare && use.deck)
    return "--compare reads a table of prior results, not a DECK: give one";
  if (use.alpha && !use.compare)
    return "--alpha applies to --compare only; a deck sets its level with ALPHA= on an *OP* card";
  if (use.progress && use.quiet) return "--progress shows the phases, --quiet hides them: give one";
  if (use.plan && use.check) return "--plan and --check exclude each other: give one";
  if (use.plan && use.compare) return "--plan plans a DECK, --compare reads a table: give one";
  if (use.plan_options && !use.plan) return "--simulate, --errors and --seed go with --plan";
  if (use.shard && (use.compare || use.plan || use.check))
    return "--shard screens a DECK's allocations: not with --compare, --plan or --check";
  // These used to be ignored without a word: a user asking for a file got none, and exit 0.
  for (const std::string& output : use.outputs) {
    if (output == "--crs" && use.plan)
      return "--plan predicts accuracies, not positions: --crs has none to project; give one of "
             "--plan and --crs";
    if (use.check)
      return "--check reads and checks the deck without adjusting it: " + output +
             " has no results to write; give one of --check and " + output;
    if (use.shard)
      return "--shard writes its table to standard output, no adjustment results: " + output +
             " is not written with it; give one of --shard and " + output;
    if (use.compare && output != "--json")
      return "--compare writes its listing and --json only: " + output +
             " is not written with it; give one of --compare and " + output;
  }
  // Ignored before: a user naming a gnuplot got no figures and no word why.
  if (use.gnuplot &&
      std::find(use.outputs.begin(), use.outputs.end(), "--plots") == use.outputs.end())
    return "--gnuplot names the gnuplot that --plots runs: without --plots nothing is drawn; give "
           "--plots DIR too, or leave --gnuplot out";
  return std::nullopt;
}

bool is_directory(const std::string& path) {
  std::error_code ignored;
  return !path.empty() && std::filesystem::is_directory(path, ignored);
}

InputTooLarge::InputTooLarge(std::size_t limit)
    : std::runtime_error("it is longer than " + size_in_words(limit) +
                         ", the most inertc reads (README, \"Exit status\")") {}

std::optional<std::string> read_stream(std::istream& in, std::size_t limit) {
  try {
    std::string text = read_all(in, limit);
    if (in.bad()) return std::nullopt;
    return text;
  } catch (const std::ios_base::failure&) {
    return std::nullopt;  // libstdc++ throws from underflow when read() fails (EISDIR, EIO)
  }
}

std::string unreadable_reason(const std::string& path) {
  if (is_directory(path)) return "it is a directory";
  errno = 0;
  if (std::FILE* file = std::fopen(path.c_str(), "rb")) {
    // Opened now: what failed was the reading (EIO), or the file came into being since.
    const bool failed = std::fgetc(file) == EOF && std::ferror(file);
    const int error = errno;
    std::fclose(file);
    return failed && error != 0 ? system_reason(error) : "it could not be read";
  }
  return system_reason(errno);
}

bool file_on_standard_output(const AdjustmentRequest& request) {
  for (const std::string* path :
       {&request.json_path, &request.exports.bluebook_path, &request.exports.geojson_path,
        &request.exports.kml_path, &request.exports.csv_path})
    if (*path == kStandardStream) return true;
  return false;
}

std::optional<std::string> read_text_file(const std::string& path, std::size_t limit) {
  if (path == kStandardStream) return read_stream(std::cin, limit);
  if (is_directory(path)) return std::nullopt;
  std::error_code ignored;
  if (std::filesystem::is_regular_file(path, ignored)) {
    const std::uintmax_t size = std::filesystem::file_size(path, ignored);
    if (!ignored && size > limit) throw InputTooLarge(limit);
  }
  std::ifstream file(path, std::ios::binary);
  if (!file) return std::nullopt;
  return read_stream(file, limit);
}

PlotsRequest plots_from_environment(const char* path, const char* gnuplot, const char* timeout) {
  PlotsRequest plots;
  if (path && *path) plots.search_path = path;
  if (gnuplot && *gnuplot) plots.gnuplot = gnuplot;
  if (timeout && *timeout) {
    const std::string text(timeout);
    std::size_t used = 0;
    double seconds = 0.0;
    try {
      seconds = std::stod(text, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != text.size() || !(seconds > 0.0 && seconds <= 1e6))
      throw std::invalid_argument(
          "INERTC_GNUPLOT_TIMEOUT: expected the seconds gnuplot may run, "
          "a number > 0 up to 1e6, found " +
          quote_input(text));
    plots.timeout_seconds = seconds;
  }
  return plots;
}

void configure_process() {
  // One OpenMP thread for CHOLMOD and OpenBLAS whatever the thread setting: their kernels' sums
  // run in an order that depends on the team (OpenBLAS's parallel potrf blocks by it), so that
  // V'PV of data/arizona-study.dat changed in its 13th digit, and 15,014 JSON numbers and 53
  // listing lines with it, between 1 and 2 threads. The thread count (AdjustmentRequest::threads)
  // goes to inertc's own pools, whose tasks are independent and gathered in a fixed order.
  // libgomp's idle threads also spin: on a loaded machine that cost 17 times the processor time of
  // a one-thread run of a 32 x 32 grid (README: speed, memory and threads).
  use_one_solver_thread();
  // glibc gives a freed block above its mmap threshold back to the kernel, so every
  // factorisation, selected inverse and block of solves faulted its pages in and had them zeroed
  // again: 15 % of a 32 x 32 grid's run. 32 MiB is the ceiling of glibc's own sliding
  // threshold on 64-bit systems (larger blocks were not measured); the trim threshold keeps
  // the freed top of the heap as well.
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 512 << 20);
  use_huge_pages();
}

namespace {

// run_deck, which reports its end.
int run_deck_reporting(std::string_view text, const AdjustmentRequest& request, const RunTime& when,
                       std::ostream& out, std::ostream& err) {
  // The solver's and the BLAS's sums depend on their team (configure_process): on one thread
  // for this run alone, so that an in-process caller gets the executable's results and keeps
  // its own setting.
  const OneSolverThread one_solver_thread;
  try {
    report_phase(request.progress, "reading the deck (" + size_in_words(text.size()) + ")");
    const Deck read = read_deck(text);
    require_reading_coordinates(read, request.plan.has_value());
    // The maps' datum is checked before the adjustment, not found wanting after it.
    if (!request.check_only && request.shards == 0 &&
        (!request.exports.geojson_path.empty() || !request.exports.kml_path.empty()))
      (void)map_datum_epsg(read.ellipsoid, read.ellipsoid_from_deck);
    if (!request.check_only && request.shards == 0 && !request.crs.empty())
      (void)project(map_datum_epsg(read.ellipsoid, read.ellipsoid_from_deck), request.crs, {});
    if (request.check_only) {
      report_phase(request.progress, "checking the deck (--check)");
      return check(read, text, when, out, err);
    }
    if (request.shards > 0) return shard(read, request, out, err);
    if (request.plan) {
      report_phase(request.progress, "planning the survey (--plan)");
      const PlannedSurvey run = plan_survey(read, *request.plan, request.threads);
      return write_outputs(run.deck, text, run.results, request, when, out, err);
    }
    // The checks see the deck as read; the adjustment leaves out the stations no leg reads
    // (listed as unobserved in section 1), which nothing else would determine.
    report_phase(request.progress, "checking the deck (section 2)");
    DeckChecks checks = check_deck(read, deck_check_options(read));
    const Deck deck = without_unobserved_stations(read);
    RunResults results = compute_results(
        deck, std::move(checks), {.progress = request.progress, .threads = request.threads});
    add_projection(results, results.printed_deck ? *results.printed_deck : deck, request.crs);
    return write_outputs(deck, text, results, request, when, out, err);
  } catch (const DeckError& e) {
    for (const auto& diagnostic : e.diagnostics()) err << diagnostic.message() << '\n';
    return kExitDeckErrors;
  } catch (const AdjustmentError& e) {
    err << "inertc: " << e.what() << '\n';
    return kExitAdjustmentFailed;
  } catch (const MapDatumError& e) {
    err << "inertc: " << e.what() << '\n';
    return kExitDeckErrors;
  }
}

}  // namespace

int run_deck(std::string_view text, const AdjustmentRequest& request, const RunTime& when,
             std::ostream& out, std::ostream& err) {
  const int status = run_deck_reporting(text, request, when, out, err);
  report_phase(request.progress, "done: exit status " + std::to_string(status));
  return status;
}

ProgressSink progress_printer(std::ostream& err, std::function<double()> elapsed) {
  if (!elapsed) {
    const auto start = std::chrono::steady_clock::now();
    elapsed = [start] {
      return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    };
  }
  // Shared by the copies std::function makes of the receiver.
  auto lock = std::make_shared<std::mutex>();
  return [&err, elapsed = std::move(elapsed), lock](const std::string& phase) {
    const std::lock_guard<std::mutex> guard(*lock);
    err << fmt::format("inertc: {:8.1f} s  {}\n", elapsed(), phase) << std::flush;
  };
}

}  // namespace inertc
