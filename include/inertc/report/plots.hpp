#pragma once
/// \file plots.hpp
/// Graphical analysis (thesis §3.3.2, §5.2, §5.4): the figures of the thesis drawn for a deck.
///
/// - Figures 3-23: system parameters normalised by their standard deviation (value / sd,
///   dimensionless) against the run, all legs and separately forward and reverse (§5.2).
/// - Figures 24-35: coordinate differences adjusted minus known (`*80*`), in metres, against
///   the change in latitude or longitude from the first update station, per traverse axis
///   (south-north, west-east), for several allocations (§5.4).
/// - Figures 36-39 compare with the Gregerson model, which inertc does not implement.
///
/// The figure data are pure functions of the deck and the adjustment, producing tables
/// (figure_data.hpp, testable without a plotting program). Here each figure is written as CSV
/// (its data), a gnuplot script that reads the CSV (a record of the figure that a user can
/// edit and re-run: `cd DIR && gnuplot figNN-....gp`), and the SVG and PNG gnuplot draws from
/// it; an index page shows them all.
///
/// Why gnuplot rather than PLplot: it is driven by plain script files, which stay next to the
/// figures as an editable record of how each was drawn; it needs no link dependency (it is run
/// as a program, found on PATH at run time: gnuplot_process.hpp), so inertc builds and adjusts
/// without it; and its `svg` and `pngcairo` terminals give both formats from one script.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "inertc/deck/deck.hpp"
#include "inertc/report/figure_data.hpp"

namespace inertc {

struct RunResults;  // run_results.hpp

/// The CSV text of a figure (RFC 4180 quoting, LF line ends).
[[nodiscard]] std::string figure_csv(const FigureTable& figure);

/// The gnuplot script that draws `figure` from its CSV as `stem.svg` and `stem.png`, with
/// paths relative to the directory the files are in.
[[nodiscard]] std::string gnuplot_script(const FigureTable& figure);

/// The index page: every figure with a one-line caption and links to its data and script.
/// `skipped`: why the figures were not drawn (the page then links to the data only).
[[nodiscard]] std::string index_html(const std::string& deck_title,
                                     const std::vector<FigureTable>& figures,
                                     const std::optional<std::string>& skipped);

/// What writing the plots came to.
struct PlotsOutcome {
  std::size_t figures = 0;
  bool drawn = false;                   ///< gnuplot drew the SVG and PNG files
  std::optional<std::string> skipped;   ///< why not, when not drawn
  std::optional<std::string> io_error;  ///< the directory or a file could not be written
};

/// How long gnuplot may run before it is killed and the figures are skipped, seconds (README:
/// "Graphical analysis"; `INERTC_GNUPLOT_TIMEOUT` changes it): a gnuplot that never exits
/// (waiting on a terminal, a hung X server) used to hang inertc. The 316 x 316 grid's figures
/// take seconds.
inline constexpr double kGnuplotTimeoutSeconds = 600.0;

/// Writes the figures' CSV and gnuplot scripts into `dir` (created if need be), runs
/// `gnuplot_program` (a name looked up on `path`, or a path) on the scripts in `dir` (by
/// fork and exec with an argument vector: no shell) for at most `timeout_seconds`, and writes
/// `dir/index.html`. Never throws for a missing, failing or hanging gnuplot: the outcome says
/// why the figures were skipped.
[[nodiscard]] PlotsOutcome write_plots(const std::string& dir, const std::string& deck_title,
                                       const std::vector<FigureTable>& figures,
                                       const std::string& gnuplot_program, std::string_view path,
                                       double timeout_seconds = kGnuplotTimeoutSeconds);

/// Everything `inertc --plots DIR` draws from a run's results: figures 3-23 of the main
/// adjustment, figures 24-35 of the study's AAA..FFF schemes (of the main adjustment alone
/// without a study, or when the study has none of them), written by write_plots(). Adjusts
/// nothing: the study kept the schemes' stations.
[[nodiscard]] PlotsOutcome plot_results(const std::string& dir, const Deck& deck,
                                        const RunResults& results,
                                        const std::string& gnuplot_program, std::string_view path,
                                        double timeout_seconds = kGnuplotTimeoutSeconds);

/// The lines for the listing's end (section 16) that say what became of the plots.
[[nodiscard]] std::vector<std::string> plots_notes(const std::string& dir,
                                                   const PlotsOutcome& outcome);

}  // namespace inertc
