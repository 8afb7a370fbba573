#pragma once
/// \file figure_data.hpp
/// What the figures of `--plots` draw (thesis §3.3.2, §5.2, §5.4), as tables: pure functions
/// of the deck and its adjustment, testable without a plotting program. plots.hpp writes
/// them as files and has gnuplot draw them.

#include <cstddef>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "inertc/adjustment/adjustment_report.hpp"
#include "inertc/deck/deck.hpp"
#include "inertc/deck/network.hpp"

namespace inertc {

struct Study;  // study.hpp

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

}  // namespace inertc
