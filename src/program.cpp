#include "inertc/program.hpp"

#include <omp.h>

#include <cstdlib>
#include <ctime>
#include <fstream>
#include <iterator>
#include <optional>
#include <sstream>

#include "inertc/adjustment.hpp"
#include "inertc/deck_reader.hpp"
#include "inertc/json_writer.hpp"
#include "inertc/listing.hpp"
#include "inertc/listing_adjustment.hpp"
#include "inertc/listing_study.hpp"
#include "inertc/plots.hpp"
#include "inertc/run_results.hpp"
#include "inertc/study.hpp"

namespace inertc {

namespace {

std::string read_all(std::istream& in) {
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Writes a JSON document to `path`; false (with the message on `err`) when it cannot.
bool write_json_file(const std::string& path, const Json& document, std::ostream& err) {
  std::ofstream file(path, std::ios::binary);
  write_json(file, document);
  if (file) return true;
  err << "inertc: cannot write the JSON file \"" << path << "\"\n";
  return false;
}

std::optional<double> processor_seconds(const RunTime& when) {
  if (when.reproducible) return std::nullopt;
  return static_cast<double>(std::clock()) / CLOCKS_PER_SEC;
}

int check(const Deck& deck, std::string_view text, const RunTime& when, std::ostream& out) {
  Listing listing(out, {deck.title, when.utc_seconds});
  write_check_sections(listing, deck, text);
  write_end(listing, 0, processor_seconds(when));
  return 0;
}

// The plots are made before the listing, whose end says what became of them.
std::vector<std::string> make_plots(const PlotsRequest& plots, const Deck& deck,
                                    const RunResults& results, std::ostream& err, bool& io_error) {
  if (plots.dir.empty()) return {};
  if (!results.adjustment.converged)
    return {"PLOTS SKIPPED: the adjustment did not converge, its results are not a solution"};
  const PlotsOutcome outcome =
      plot_results(plots.dir, deck, results, plots.gnuplot, plots.search_path);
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
int write_outputs(const Deck& deck, std::string_view text, const RunResults& results,
                  const AdjustmentRequest& request, const RunTime& when, std::ostream& out,
                  std::ostream& err) {
  bool plots_io_error = false;
  const std::vector<std::string> notes =
      make_plots(request.plots, deck, results, err, plots_io_error);
  Listing listing(out, {deck.title, when.utc_seconds});
  write_listing(listing, deck, results, {text, !when.reproducible});
  write_end(listing, results.adjustments(), processor_seconds(when), notes);
  out.flush();
  if (!request.json_path.empty() &&
      !write_json_file(request.json_path, results_json(deck, results, !when.reproducible), err))
    return kExitUsage;
  if (!results.adjustment.converged) {
    err << "inertc: " << convergence_failure(deck, results.adjustment) << '\n';
    return kExitAdjustmentFailed;
  }
  return plots_io_error ? kExitUsage : 0;
}

// --compare: the F-test tables of a table of prior results. There is no deck, hence no
// network: which schemes are nested is judged by the letters of Figure 2.
int run_compare(const std::string& path, const std::string& json_path, double alpha,
                const RunTime& when, std::ostream& out, std::ostream& err) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    err << "inertc: cannot read the table of prior results \"" << path << "\"\n";
    return kExitUsage;
  }
  Study study;
  try {
    study = compare_prior_results(read_prior_results(read_all(in)), alpha);
  } catch (const PriorResultsError& e) {
    err << path << ": " << e.what() << '\n';
    return kExitDeckErrors;
  }
  Listing listing(out, {"COMPARISON OF PRIOR RESULTS: " + path, when.utc_seconds});
  write_study(listing, study, nullptr);
  write_end(listing, 0, processor_seconds(when));
  out.flush();
  if (!json_path.empty() && !write_json_file(json_path, compare_json(study), err))
    return kExitUsage;
  return 0;
}

int run_deck(std::string_view text, const AdjustmentRequest& request, const RunTime& when,
             std::ostream& out, std::ostream& err) {
  // One OpenMP thread (CHOLMOD, OpenBLAS) unless OMP_NUM_THREADS asks for more: libgomp's idle
  // threads spin, and on a loaded machine that spinning cost 17 times the processor time of a
  // one-thread run of a 32 x 32 grid (README: speed, memory and threads).
  if (!std::getenv("OMP_NUM_THREADS")) omp_set_num_threads(1);
  try {
    const Deck deck = read_deck(text);
    if (request.check_only) return check(deck, text, when, out);
    return write_outputs(deck, text, compute_results(deck), request, when, out, err);
  } catch (const DeckError& e) {
    for (const auto& diagnostic : e.diagnostics()) err << diagnostic.message() << '\n';
    return kExitDeckErrors;
  } catch (const AdjustmentError& e) {
    err << "inertc: " << e.what() << '\n';
    return kExitAdjustmentFailed;
  }
}

}  // namespace inertc
