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

#include "inertc/adjustment.hpp"
#include "inertc/deck_reader.hpp"
#include "inertc/json_writer.hpp"
#include "inertc/listing.hpp"
#include "inertc/listing_accuracy.hpp"
#include "inertc/listing_adjustment.hpp"
#include "inertc/listing_ordering.hpp"
#include "inertc/listing_study.hpp"
#include "inertc/plots.hpp"
#include "inertc/run_time.hpp"
#include "inertc/study.hpp"
#include "inertc/study_json.hpp"

namespace {

constexpr int kAdjustmentFailed = 1;
constexpr int kDeckErrors = 2;
constexpr int kUsage = 64;

std::string read_all(std::istream& in) {
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::int64_t now_utc_seconds() {
  using namespace std::chrono;
  return duration_cast<seconds>(system_clock::now().time_since_epoch()).count();
}

std::optional<double> processor_seconds(const inertc::RunTime& when) {
  if (when.reproducible) return std::nullopt;
  return static_cast<double>(std::clock()) / CLOCKS_PER_SEC;
}

int check(const inertc::Deck& deck, const std::string& text, const inertc::RunTime& when) {
  inertc::Listing listing(std::cout, {deck.title, when.utc_seconds});
  inertc::write_check_sections(listing, deck, text);
  inertc::write_end(listing, 0, processor_seconds(when));
  return 0;
}

// The listing is written only once the adjustment has been made, so that a failed one leaves
// standard output empty. A run that does not converge still prints its listing, which says
// why, and writes its JSON (converged: false), but exits 1: its results are not a solution.
// The study's schemes (`*ST*`) are adjusted after the main adjustment, and only when it
// converged: section 11 compares them.
// Where --plots draws and with what program; no directory: no plots.
struct PlotsRequest {
  std::string dir;
  std::string gnuplot = "gnuplot";
};

// The plots are made before the listing, whose end says what became of them.
std::vector<std::string> make_plots(const PlotsRequest& plots, const inertc::Deck& deck,
                                    const inertc::AdjustmentResult& result,
                                    const inertc::Study* study, bool& io_error) {
  if (plots.dir.empty()) return {};
  if (!result.converged)
    return {"PLOTS SKIPPED: the adjustment did not converge, its results are not a solution"};
  const char* path = std::getenv("PATH");
  const inertc::PlotsOutcome outcome = inertc::plot_adjustment(
      plots.dir, deck, result, study, plots.gnuplot, path ? path : "/usr/bin:/bin");
  if (outcome.io_error) {
    std::cerr << "inertc: " << *outcome.io_error << '\n';
    io_error = true;
  } else if (outcome.skipped) {
    std::cerr << "inertc: plots skipped: " << *outcome.skipped << '\n';
  }
  return inertc::plots_notes(plots.dir, outcome);
}

int adjust(const inertc::Deck& deck, const std::string& text, const inertc::RunTime& when,
           const std::string& json_path, const PlotsRequest& plots) {
  const inertc::AdjustmentResult result = inertc::adjust(deck);
  std::optional<inertc::Study> study;
  if (!deck.study.empty() && result.converged) study = inertc::run_study(deck);
  bool plots_io_error = false;
  const std::vector<std::string> notes =
      make_plots(plots, deck, result, study ? &*study : nullptr, plots_io_error);
  inertc::Listing listing(std::cout, {deck.title, when.utc_seconds});
  inertc::write_adjustment_listing(listing, deck, result, text, !when.reproducible,
                                   study ? &*study : nullptr);
  const int adjustments = 1 + (study ? static_cast<int>(study->rows.size()) : 0);
  inertc::write_end(listing, adjustments, processor_seconds(when), notes);
  std::cout.flush();
  if (!json_path.empty()) {
    std::ofstream file(json_path, std::ios::binary);
    inertc::Json adjustment = inertc::adjustment_json(deck, result);
    inertc::add_accuracy_json(adjustment, deck, result);
    adjustment["ordering"] = inertc::ordering_json(result.ordering_report, !when.reproducible);
    inertc::Json document = inertc::json_document(deck, {std::move(adjustment)});
    if (study) document["study"] = inertc::study_json(*study);
    inertc::write_json(file, document);
    if (!file) {
      std::cerr << "inertc: cannot write the JSON file \"" << json_path << "\"\n";
      return kUsage;
    }
  }
  if (!result.converged) {
    std::cerr << "inertc: " << inertc::convergence_failure(deck, result) << '\n';
    return kAdjustmentFailed;
  }
  return plots_io_error ? kUsage : 0;
}

// --compare: the F-test tables of a table of prior results. There is no deck, hence no
// network: which schemes are nested is judged by the letters of Figure 2.
int compare(const std::string& path, const std::string& json_path, double alpha,
            const inertc::RunTime& when) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    std::cerr << "inertc: cannot read the table of prior results \"" << path << "\"\n";
    return kUsage;
  }
  inertc::Study study;
  try {
    study = inertc::compare_prior_results(inertc::read_prior_results(read_all(in)), alpha);
  } catch (const inertc::PriorResultsError& e) {
    std::cerr << path << ": " << e.what() << '\n';
    return kDeckErrors;
  }
  inertc::Listing listing(std::cout, {"COMPARISON OF PRIOR RESULTS: " + path, when.utc_seconds});
  inertc::write_study(listing, study, nullptr);
  inertc::write_end(listing, 0, processor_seconds(when));
  std::cout.flush();
  if (!json_path.empty()) {
    std::ofstream file(json_path, std::ios::binary);
    inertc::Json document;
    document["program"] = "inertc";
    document["version"] = INERTC_VERSION;
    document["study"] = inertc::study_json(study);
    inertc::write_json(file, document);
    if (!file) {
      std::cerr << "inertc: cannot write the JSON file \"" << json_path << "\"\n";
      return kUsage;
    }
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"inertc: least squares adjustment of inertial surveying system data"};
  std::string deck_path;
  bool check_only = false;
  std::string json_path;
  auto* deck_option =
      app.add_option("DECK", deck_path, "deck file (80-column cards); standard input when omitted");
  app.add_flag("--check", check_only, "read and check the deck, print sections 1, 2 and the end");
  app.add_option("--json", json_path, "also write the results as JSON to FILE")
      ->option_text("FILE");
  PlotsRequest plots;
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
  app.set_version_flag("--version", "inertc " INERTC_VERSION);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : kUsage;
  }

  if (!compare_path.empty()) {
    inertc::RunTime when;
    try {
      when = inertc::run_time(std::getenv("SOURCE_DATE_EPOCH"), now_utc_seconds());
    } catch (const std::invalid_argument& e) {
      std::cerr << "inertc: " << e.what() << '\n';
      return kUsage;
    }
    return compare(compare_path, json_path, alpha, when);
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
    return check_only ? check(deck, text, when) : adjust(deck, text, when, json_path, plots);
  } catch (const inertc::DeckError& e) {
    for (const auto& diagnostic : e.diagnostics()) std::cerr << diagnostic.message() << '\n';
    return kDeckErrors;
  } catch (const inertc::AdjustmentError& e) {
    std::cerr << "inertc: " << e.what() << '\n';
    return kAdjustmentFailed;
  }
}
