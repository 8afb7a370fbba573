#include "inertc/report/plots.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <set>

#include "inertc/deck/version.hpp"
#include "inertc/report/format.hpp"
#include "inertc/report/gnuplot_process.hpp"
#include "inertc/report/listing.hpp"
#include "inertc/report/network_figure.hpp"
#include "inertc/report/output_file.hpp"
#include "inertc/results/run_results.hpp"

namespace inertc {

namespace {

// ---------------------------------------------------------------------------------------------
// Writing: CSV, gnuplot scripts, the index page

std::string csv_field(const CsvCell& cell) {
  if (const auto* n = std::get_if<long>(&cell)) return std::to_string(*n);
  if (const auto* d = std::get_if<double>(&cell)) return fmt::format("{}", *d);
  const std::string& text = std::get<std::string>(cell);
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string quoted = "\"";
  for (const char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

// A gnuplot single-quoted string: nothing is special inside but the quote, written twice.
std::string gp_string(std::string_view text) {
  std::string out = "'";
  for (const char c : text) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

// Colour-blind-safe colours (Okabe and Ito) with a point type each, so that series differ in
// both; the second series is dashed.
struct SeriesStyle {
  std::string_view colour;
  int point_type;
  int dash_type;
};
constexpr std::array<SeriesStyle, 7> kStyles{{{"#0072B2", 7, 1},
                                              {"#D55E00", 5, 2},
                                              {"#009E73", 9, 3},
                                              {"#CC79A7", 13, 4},
                                              {"#E69F00", 11, 5},
                                              {"#56B4E9", 6, 1},
                                              {"#000000", 4, 2}}};

// Integer ticks at the runs; the range half a run beyond the first and last point.
std::string run_axis_commands(const FigureTable& f) {
  double first = 0.0;
  double last = 0.0;
  for (std::size_t i = 0; i < f.rows.size(); ++i) {
    const double x = std::get<double>(f.rows[i][f.x_column]);
    first = i == 0 ? x : std::min(first, x);
    last = i == 0 ? x : std::max(last, x);
  }
  const long step = std::max(1L, std::lround(std::ceil((last - first + 1.0) / 30.0)));
  return fmt::format("set xrange [{}:{}]\nset xtics {}, {} format '%.0f'\nset mxtics 2\n",
                     first - 0.5, last + 0.5, std::lround(std::floor(first)), step);
}

bool write_text(const std::filesystem::path& file, const std::string& text) {
  return !write_output_file(file.string(), text);
}

std::string first_line(const std::string& text) {
  const std::size_t end = text.find('\n');
  return text.substr(0, end);
}

}  // namespace

std::string figure_csv(const FigureTable& figure) {
  std::string out;
  const auto add_line = [&out](const auto& cells, const auto& field) {
    for (std::size_t i = 0; i < cells.size(); ++i) {
      if (i > 0) out += ',';
      out += field(cells[i]);
    }
    out += '\n';
  };
  add_line(figure.columns, [](const std::string& name) { return csv_field(name); });
  for (const auto& row : figure.rows)
    add_line(row, [](const CsvCell& cell) { return csv_field(cell); });
  return out;
}

std::string gnuplot_script(const FigureTable& f) {
  if (f.script) return *f.script;
  std::string s;
  s += fmt::format("# {}{}\n", f.title,
                   f.thesis_figure ? fmt::format(" (Challstrom 1982, Figure {})", *f.thesis_figure)
                                   : std::string());
  s += fmt::format("# Written by inertc {}. Draw again, in this directory: gnuplot {}.gp\n",
                   INERTC_VERSION, f.stem);
  s += fmt::format("# Data: {}.csv; column 1 the series, x column {}, y column {}.\n", f.stem,
                   f.x_column + 1, f.y_column + 1);
  s += "reset\nset encoding utf8\nset datafile separator ','\n";
  s += fmt::format("set title {} noenhanced\n", gp_string(f.title));
  s += fmt::format("set xlabel {} noenhanced\n", gp_string(f.x_label));
  s += fmt::format("set ylabel {} noenhanced\n", gp_string(f.y_label));
  s += "set key outside right top vertical box opaque noenhanced width 1 spacing 1.2\n";
  s += "set grid back xtics ytics lc rgb '#dcdcdc' lw 1 dt 1\n";
  s += "set xzeroaxis linetype -1 linewidth 1.5\n";
  if (f.run_axis)
    s += "set offsets 0, 0, graph 0.08, graph 0.08\n" + run_axis_commands(f);
  else
    s += "set autoscale xfix\nset offsets graph 0.03, graph 0.03, graph 0.08, graph 0.08\n";
  for (std::size_t i = 0; i < f.series.size(); ++i) {
    const SeriesStyle& style = kStyles[i % kStyles.size()];
    s += fmt::format("set style line {} lc rgb '{}' pt {} ps 1.3 lw 2 dt {}\n", i + 1, style.colour,
                     style.point_type, style.dash_type);
  }
  s += fmt::format("data = {}\n", gp_string(f.stem + ".csv"));
  std::string plot = "plot ";
  for (std::size_t i = 0; i < f.series.size(); ++i) {
    if (i > 0) plot += ", \\\n     ";
    plot += fmt::format(
        "data skip 1 using {}:(strcol(1) eq {} ? column({}) : NaN) "
        "with linespoints ls {} title {}",
        f.x_column + 1, gp_string(f.series[i]), f.y_column + 1, i + 1, gp_string(f.series[i]));
  }
  s += "set terminal svg size 1000,600 font 'Sans,14' background rgb 'white'\n";
  s += fmt::format("set output {}\n", gp_string(f.stem + ".svg"));
  s += plot + "\n";
  s += "set terminal pngcairo size 1000,600 font 'Sans,11' background rgb 'white'\n";
  s += fmt::format("set output {}\n", gp_string(f.stem + ".png"));
  s += "replot\nunset output\n";
  return s;
}

std::string index_html(const std::string& deck_title, const std::vector<FigureTable>& figures,
                       const std::optional<std::string>& skipped) {
  std::string h;
  h += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  h += fmt::format("<title>inertc figures: {}</title>\n", markup_escaped(deck_title));
  h += "<style>body{font-family:sans-serif;max-width:1040px;margin:auto}"
       "figure{margin:2em 0}img{max-width:100%}figcaption{margin-top:.4em}</style>\n";
  h += "</head>\n<body>\n";
  h += fmt::format("<h1>Graphical analysis: {}</h1>\n", markup_escaped(deck_title));
  h += "<p>The figures of Challstrom (1982), NOAA Technical Report NOS 96 NGS 25, drawn by "
       "inertc for this deck: the network (Figure 1, the map of the course, drawn from the deck "
       "and its adjustment), system parameters over their standard deviations against the "
       "run (§5.2, Figures 3-23) and coordinate differences, adjusted minus known, against "
       "the change in latitude or longitude (§5.4, Figures 24-35). Each figure's data is the "
       "CSV file next to it, and its gnuplot script draws it again. The thesis drew Figures 3-23 "
       "from adjustments with one set of parameters per leg (AAA); these are of the deck's own "
       "allocation (adjust the deck with <code>*AS*AAA</code> for the thesis' view).</p>\n";
  if (skipped)
    h += fmt::format(
        "<p><strong>The figures were not drawn: {}.</strong> Their data and "
        "scripts are here; run <code>gnuplot FILE.gp</code> in this directory to "
        "draw one.</p>\n",
        markup_escaped(*skipped));
  std::set<int> drawn;
  for (const FigureTable& f : figures) {
    if (f.thesis_figure) drawn.insert(*f.thesis_figure);
    h += "<figure>\n";
    if (!skipped)
      h += fmt::format("<a href=\"{0}.svg\"><img src=\"{0}.png\" alt=\"{1}\"></a>\n", f.stem,
                       markup_escaped(f.title));
    h += fmt::format(
        "<figcaption>{}{} <a href=\"{}.csv\">data (CSV)</a> · <a href=\"{}.gp\">"
        "gnuplot script</a></figcaption>\n</figure>\n",
        f.thesis_figure ? fmt::format("<b>Figure {}.</b> ", *f.thesis_figure) : std::string(),
        markup_escaped(f.caption), f.stem, f.stem);
  }
  std::vector<std::string> missing;
  for (int n = 3; n <= 35; ++n)
    if (!drawn.contains(n)) missing.push_back(std::to_string(n));
  h += "<h2>Figures not drawn</h2>\n<ul>\n";
  if (!missing.empty())
    h += fmt::format(
        "<li>Figures {}: not for this deck (a category off in its allocation, or "
        "the auxiliary graphs 25-26, 28-29, 31-32 and 34-35, which need more than "
        "three of the schemes AAA-FFF in an <code>*ST*</code> study).</li>\n",
        fmt::join(missing, ", "));
  h += "<li>Figure 2 (the diagram of the allocations) is not a figure of results.</li>\n";
  h += "<li>Figures 36-39 compare the selected model with the Gregerson twelve-parameter "
       "model; inertc implements only the nine-parameter model of eq. 3.2, so they do not "
       "apply.</li>\n</ul>\n</body>\n</html>\n";
  return h;
}

namespace {

// The CSV and script of every figure in `dir`; what could not be written, if anything.
std::optional<std::string> write_figure_files(const std::string& dir,
                                              const std::vector<FigureTable>& figures) {
  namespace fs = std::filesystem;
  std::error_code error;
  fs::create_directories(dir, error);
  if (error) return fmt::format("cannot create the directory \"{}\": {}", dir, error.message());
  for (const FigureTable& f : figures)
    if (!write_text(fs::path(dir) / (f.stem + ".csv"), figure_csv(f)) ||
        !write_text(fs::path(dir) / (f.stem + ".gp"), gnuplot_script(f)))
      return fmt::format("cannot write the files of {} in \"{}\"", f.stem, dir);
  return std::nullopt;
}

// Why gnuplot did not draw the figures' scripts in `dir`; none when it drew them all.
std::optional<std::string> draw_with_gnuplot(const std::string& dir,
                                             const std::vector<FigureTable>& figures,
                                             const std::string& gnuplot_program,
                                             std::string_view path, double timeout_seconds) {
  const std::optional<std::string> program = find_program(gnuplot_program, path);
  if (!program)
    return gnuplot_program.find('/') == std::string::npos
               ? fmt::format("gnuplot not found (no program \"{}\" on PATH)", gnuplot_program)
               : fmt::format("gnuplot not found (no program \"{}\")", gnuplot_program);
  if (figures.empty()) return std::nullopt;
  std::vector<std::string> scripts;
  for (const FigureTable& f : figures) scripts.push_back(f.stem + ".gp");
  const std::optional<ProgramRun> run =
      run_program(*program, scripts, std::filesystem::absolute(dir).string(),
                  std::chrono::milliseconds(static_cast<std::int64_t>(timeout_seconds * 1000.0)));
  if (!run) return fmt::format("{} could not be started", *program);
  if (run->timed_out)
    return fmt::format("{} had not finished after {} s and was killed (INERTC_GNUPLOT_TIMEOUT)",
                       *program, timeout_seconds);
  if (run->exit_status != 0)
    return fmt::format("{} failed (exit status {}): {}", *program, run->exit_status,
                       first_line(run->output));
  return std::nullopt;
}

}  // namespace

PlotsOutcome write_plots(const std::string& dir, const std::string& deck_title,
                         const std::vector<FigureTable>& figures,
                         const std::string& gnuplot_program, std::string_view path,
                         double timeout_seconds) {
  PlotsOutcome outcome;
  outcome.figures = figures.size();
  outcome.io_error = write_figure_files(dir, figures);
  if (outcome.io_error) return outcome;
  outcome.skipped = draw_with_gnuplot(dir, figures, gnuplot_program, path, timeout_seconds);
  outcome.drawn = !outcome.skipped;
  const std::filesystem::path index = std::filesystem::path(dir) / "index.html";
  if (!write_text(index, index_html(deck_title, figures, outcome.skipped)))
    outcome.io_error = fmt::format("cannot write \"{}\"", index.string());
  return outcome;
}

PlotsOutcome plot_results(const std::string& dir, const Deck& deck, const RunResults& results,
                          const std::string& gnuplot_program, std::string_view path,
                          double timeout_seconds) {
  const AdjustmentResult& result = results.adjustment;
  std::vector<FigureTable> figures{network_figure(results.network)};
  for (FigureTable& f : parameter_figures(deck, adjusted_parameters(deck, result)))
    figures.push_back(std::move(f));
  std::vector<SchemeStations> schemes;
  if (results.study.has_value()) schemes = study_comparison_stations(*results.study);
  if (schemes.empty()) schemes.push_back({deck.scheme_code(), adjusted_stations(deck, result)});
  for (FigureTable& f : coordinate_figures(deck, schemes)) figures.push_back(std::move(f));
  return write_plots(dir, deck.title, figures, gnuplot_program, path, timeout_seconds);
}

std::vector<std::string> plots_notes(const std::string& dir, const PlotsOutcome& outcome) {
  if (outcome.io_error) return {"PLOTS NOT WRITTEN: " + *outcome.io_error};
  if (outcome.drawn)
    return {fmt::format("PLOTS: {} FIGURES IN {} (SVG, PNG, CSV DATA, GNUPLOT SCRIPTS; INDEX.HTML)",
                        outcome.figures, dir)};
  return {fmt::format("PLOTS SKIPPED: {}", outcome.skipped.value_or("not drawn")),
          fmt::format("  THE FIGURES' DATA (CSV), GNUPLOT SCRIPTS AND INDEX.HTML ARE IN {}", dir)};
}

}  // namespace inertc