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
/// (testable without a plotting program). Each figure is written as CSV (its data), a gnuplot
/// script that reads the CSV (a record of the figure that a user can edit and re-run:
/// `cd DIR && gnuplot figNN-....gp`), and the SVG and PNG gnuplot draws from it; an index page
/// shows them all.
///
/// Why gnuplot rather than PLplot: it is driven by plain script files, which stay next to the
/// figures as an editable record of how each was drawn; it needs no link dependency (it is run
/// as a program, found on PATH at run time: gnuplot_process.hpp), so inertc builds and adjusts
/// without it; and its `svg` and `pngcairo` terminals give both formats from one script.

#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "inertc/adjustment.hpp"
#include "inertc/adjustment_report.hpp"
#include "inertc/deck.hpp"
#include "inertc/run_results.hpp"
#include "inertc/study.hpp"

namespace inertc {

/// One CSV cell: text, an integer or a number (written with the shortest round-trip digits).
using CsvCell = std::variant<std::string, long, double>;

/// One figure and the table behind it. Column 0 of every row is the series the row belongs
/// to; the rows of a series are contiguous and in drawing order.
struct FigureTable {
  std::string stem;                  ///< file name without extension, "fig03-s1-s4-scale"
  std::optional<int> thesis_figure;  ///< the thesis' figure it corresponds to
  std::string title;
  std::string caption;    ///< one line for the index page
  std::string x_label;    ///< with units
  std::string y_label;    ///< with units
  bool run_axis = false;  ///< x is a run number: integer ticks
  std::size_t x_column = 1;
  std::size_t y_column = 2;
  std::vector<std::string> columns;  ///< CSV header, columns[0] == "series"
  std::vector<std::string> series;   ///< the series, in legend order
  std::vector<std::vector<CsvCell>> rows;
  /// A figure that is not series against x (the network figure) brings its own gnuplot
  /// script, which gnuplot_script() then returns as it is.
  std::optional<std::string> script;
};

/// Whether a leg is the forward (first) or a reverse (later) leg of its run (Network::Run:
/// the legs of a double run, forward then reverse).
[[nodiscard]] bool is_forward_leg(const Network& network, std::size_t leg);

/// Figures 3-23 for one adjustment: for each leg and category, the value / sd of the
/// parameter the leg uses, against its run. In the "all legs" figures the forward leg of run r
/// is drawn at r and the reverse at r + 1/2 (so that the saw-tooth between them shows); in the
/// forward/reverse figures both at r, as two series. A figure whose categories no leg uses is
/// left out. `parameters` as adjusted_parameters() gives them.
[[nodiscard]] std::vector<FigureTable> parameter_figures(
    const Deck& deck, const std::vector<AdjustedParameter>& parameters);

/// The adjusted stations of one allocation, labelled by its scheme code.
struct SchemeStations {
  std::string scheme;
  std::vector<AdjustedStation> stations;  ///< as adjusted_stations() gives them
};

/// Figures 24-35: for the known stations on the south-north and on the west-east traverse
/// legs, the shift north or east (adjusted minus `*80*`, metres) against the change in
/// latitude or longitude (arc-minutes) of the `*80*` position from the first leg's update
/// station. Every scheme is a series of the main figure (24, 27, 30, 33); with more than three
/// schemes the first three and the rest are also drawn apart (25-26, 28-29, 31-32, 34-35), as
/// the thesis' auxiliary graphs. Figures without a station are left out.
[[nodiscard]] std::vector<FigureTable> coordinate_figures(
    const Deck& deck, const std::vector<SchemeStations>& schemes);

/// The schemes of the study that the thesis compared in Figures 24-35 (AAA, BBB, CCC, DDD,
/// EEE, FFF), those present and not failed, with the stations the study adjusted
/// (StudyRow::stations).
[[nodiscard]] std::vector<SchemeStations> study_comparison_stations(const Study& study);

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

/// Writes the figures' CSV and gnuplot scripts into `dir` (created if need be), runs
/// `gnuplot_program` (a name looked up on `path`, or a path) on the scripts in `dir` (by
/// fork and exec with an argument vector: no shell), and writes `dir/index.html`. Never
/// throws for a missing or failing gnuplot: the outcome says why the figures were skipped.
[[nodiscard]] PlotsOutcome write_plots(const std::string& dir, const std::string& deck_title,
                                       const std::vector<FigureTable>& figures,
                                       const std::string& gnuplot_program, std::string_view path);

/// Everything `inertc --plots DIR` draws from a run's results: figures 3-23 of the main
/// adjustment, figures 24-35 of the study's AAA..FFF schemes (of the main adjustment alone
/// without a study, or when the study has none of them), written by write_plots(). Adjusts
/// nothing: the study kept the schemes' stations.
[[nodiscard]] PlotsOutcome plot_results(const std::string& dir, const Deck& deck,
                                        const RunResults& results,
                                        const std::string& gnuplot_program, std::string_view path);

/// The lines for the listing's end (section 16) that say what became of the plots.
[[nodiscard]] std::vector<std::string> plots_notes(const std::string& dir,
                                                   const PlotsOutcome& outcome);

}  // namespace inertc
