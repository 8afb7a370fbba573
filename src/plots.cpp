#include "inertc/plots.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <set>

#include "inertc/format.hpp"
#include "inertc/gnuplot_process.hpp"
#include "inertc/listing.hpp"
#include "inertc/network_figure.hpp"
#include "inertc/version.hpp"

namespace inertc {

namespace {

// ---------------------------------------------------------------------------------------------
// Figures 3-23: system parameters / sd against the run (§5.2)

struct ParameterFigureSpec {
  int figure;
  std::vector<int> categories;  // 0..8
  bool forward_reverse;         // two series per category, both at the run
};

// The thesis' order: per group the combined figure, then per category all legs and
// forward/reverse (Figure 5 and 7 are the forward/reverse ones of S1 and S4, §5.2.1).
std::vector<ParameterFigureSpec> parameter_figure_specs() {
  return {{3, {0, 3}, false}, {4, {0}, false},          {5, {0}, true},         {6, {3}, false},
          {7, {3}, true},     {8, {1, 4, 6, 7}, false}, {9, {1}, false},        {10, {1}, true},
          {11, {4}, false},   {12, {4}, true},          {13, {6}, false},       {14, {6}, true},
          {15, {7}, false},   {16, {7}, true},          {17, {2, 5, 8}, false}, {18, {2}, false},
          {19, {2}, true},    {20, {5}, false},         {21, {5}, true},        {22, {8}, false},
          {23, {8}, true}};
}

std::string category_name(int category) {
  return std::string(system_parameter_name(category));
}

std::string lower(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

// Position of a leg within its run (0: the forward leg) and the run's number of legs.
std::pair<std::size_t, std::size_t> place_in_run(const Network& network, std::size_t leg) {
  const Run& run = network.run_of(network.legs[leg]);
  const auto at = std::find(run.legs.begin(), run.legs.end(), leg);
  return {static_cast<std::size_t>(at - run.legs.begin()), run.legs.size()};
}

struct ParameterPoint {
  double x;
  std::size_t leg;
  const AdjustedParameter* parameter;
};

// The points of one series: every leg that uses a parameter of `category` with a defined
// value / sd, optionally only forward or only reverse legs; sorted by x (stable: deck order).
std::vector<ParameterPoint> parameter_points(
    const Deck& deck, const std::map<std::pair<int, int>, const AdjustedParameter*>& by_number,
    int category, std::optional<bool> forward) {
  const Network& network = deck.network;
  std::vector<ParameterPoint> points;
  for (std::size_t leg = 0; leg < network.legs.size(); ++leg) {
    const std::optional<int> number = deck.allocation.parameter(leg, category);
    if (!number) continue;
    const auto found = by_number.find({category, *number});
    if (found == by_number.end() || !found->second->normalized()) continue;
    const bool is_forward = is_forward_leg(network, leg);
    if (forward && *forward != is_forward) continue;
    const auto [position, legs_in_run] = place_in_run(network, leg);
    double x = network.run_of(network.legs[leg]).number;
    if (!forward) x += static_cast<double>(position) / static_cast<double>(legs_in_run);
    points.push_back({x, leg, found->second});
  }
  std::stable_sort(points.begin(), points.end(),
                   [](const ParameterPoint& a, const ParameterPoint& b) { return a.x < b.x; });
  return points;
}

FigureTable parameter_figure(
    const Deck& deck, const std::map<std::pair<int, int>, const AdjustedParameter*>& by_number,
    const ParameterFigureSpec& spec) {
  std::vector<std::string> names;
  for (const int c : spec.categories) names.push_back(category_name(c));
  const std::string_view group = kGroupNames[kGroupOfCategory[spec.categories.front()]];
  FigureTable f;
  f.stem =
      fmt::format("fig{:02}-{}-{}{}", spec.figure, lower(fmt::format("{}", fmt::join(names, "-"))),
                  group, spec.forward_reverse ? "-fwd-rev" : "");
  f.thesis_figure = spec.figure;
  f.title = fmt::format(
      "{}, {} parameters / standard deviation, {}, scheme {}", fmt::join(names, ", "), group,
      spec.forward_reverse ? "forward and reverse legs" : "all legs", deck.scheme_code());
  f.caption = fmt::format(
      "{} {} parameters normalised by their standard deviation against the run{}; scheme {}.",
      fmt::join(names, ", "), group,
      spec.forward_reverse ? ", forward and reverse legs apart"
                           : ", all legs, a reverse leg half a run after its forward leg",
      deck.scheme_code());
  f.x_label = "run";
  f.y_label = "parameter / standard deviation (dimensionless)";
  f.run_axis = true;
  f.columns = {"series",   "run",       "x",     "leg", "leg_direction", "travel",
               "category", "parameter", "value", "sd",  "value_over_sd", "unit"};
  f.x_column = 2;
  f.y_column = 10;
  const Network& network = deck.network;
  for (const int category : spec.categories) {
    const std::string unit(observation_model(deck.options.model).term(category).unit);
    std::vector<std::pair<std::string, std::optional<bool>>> series;
    if (spec.forward_reverse)
      series = {{category_name(category) + " forward", true},
                {category_name(category) + " reverse", false}};
    else
      series = {{category_name(category), std::nullopt}};
    for (const auto& [label, forward] : series) {
      const std::vector<ParameterPoint> points =
          parameter_points(deck, by_number, category, forward);
      if (points.empty()) continue;
      f.series.push_back(label);
      for (const ParameterPoint& p : points) {
        const Leg& leg = network.legs[p.leg];
        f.rows.push_back({label, static_cast<long>(network.run_of(leg).number), p.x,
                          static_cast<long>(leg.number),
                          std::string(1, direction_letter(leg.direction)),
                          std::string(is_forward_leg(network, p.leg) ? "forward" : "reverse"),
                          category_name(category), static_cast<long>(p.parameter->number),
                          p.parameter->value, p.parameter->sd, *p.parameter->normalized(), unit});
      }
    }
  }
  return f;
}

// ---------------------------------------------------------------------------------------------
// Figures 24-35: coordinate differences against the change in latitude or longitude (§5.4)

struct CoordinateFigureSpec {
  int figure;
  bool latitude_difference;  // y: shift north (else east)
  bool south_north;          // stations of the south-north legs, x: change in latitude
};

constexpr std::array<CoordinateFigureSpec, 4> kCoordinateSpecs{
    {{24, true, true}, {27, false, false}, {30, true, false}, {33, false, true}}};

double arc_minutes(double radians) {
  return radians * 180.0 / std::numbers::pi * 60.0;
}

// Indices of the stations the legs of one travel axis read.
std::set<std::size_t> stations_on_axis(const Network& network, bool south_north) {
  std::set<std::size_t> on_axis;
  for (const Leg& leg : network.legs) {
    if (north_south(leg.direction) != south_north) continue;
    for (const Reading& r : leg.readings)
      if (const auto s = network.find_station(r.ssn)) on_axis.insert(*s);
  }
  return on_axis;
}

FigureTable coordinate_figure(const Deck& deck, const std::vector<SchemeStations>& schemes,
                              const CoordinateFigureSpec& spec, int figure, bool auxiliary) {
  const Network& network = deck.network;
  const Station& origin =
      network.stations[*network.find_station(network.legs.front().readings.front().ssn)];
  const std::string axis = spec.south_north ? "south-north" : "west-east";
  const std::string what = spec.latitude_difference ? "Latitude" : "Longitude";
  const std::string along = spec.south_north ? "latitude" : "longitude";
  std::vector<std::string> codes;
  for (const SchemeStations& s : schemes) codes.push_back(s.scheme);
  FigureTable f;
  f.stem =
      fmt::format("fig{:02}-{}-diff-{}{}", figure, spec.latitude_difference ? "lat" : "lon", axis,
                  auxiliary ? "-" + lower(fmt::format("{}", fmt::join(codes, "-"))) : "");
  f.thesis_figure = figure;
  f.title = fmt::format("{} differences adjusted - known, {} legs, {}{}", what, axis,
                        codes.size() == 1 ? "scheme " : "schemes ", fmt::join(codes, ", "));
  f.caption = fmt::format(
      "{} differences, adjusted minus known (*80*), of the stations of the {} legs against the "
      "change in {} from {} ({}).",
      what, axis, along, origin.ssn,
      (schemes.size() == 1 ? "scheme " : "schemes ") + fmt::format("{}", fmt::join(codes, ", ")));
  f.x_label = fmt::format("change in {} from {} (arc-minutes{})", along, origin.ssn,
                          spec.south_north ? ", north" : ", east");
  f.y_label = fmt::format("{} difference, adjusted - known (m{})", lower(what),
                          spec.latitude_difference ? ", north" : ", east");
  f.columns = {"series",
               "ssn",
               "x",
               "difference_m",
               "known_latitude_deg",
               "known_longitude_deg",
               "adjusted_latitude_deg",
               "adjusted_longitude_deg",
               "held"};
  f.x_column = 2;
  f.y_column = 3;
  const std::set<std::size_t> on_axis = stations_on_axis(network, spec.south_north);
  const auto degrees = [](double radians) { return radians * 180.0 / std::numbers::pi; };
  for (const SchemeStations& scheme : schemes) {
    std::vector<std::pair<double, const AdjustedStation*>> points;
    for (const AdjustedStation& s : scheme.stations) {
      const Station& known = network.stations[s.index];
      if (s.is_new || !known.known || !on_axis.contains(s.index)) continue;
      const double change =
          spec.south_north ? known.latitude - origin.latitude : known.longitude - origin.longitude;
      points.emplace_back(arc_minutes(change), &s);
    }
    if (points.empty()) continue;
    std::stable_sort(points.begin(), points.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    f.series.push_back(scheme.scheme);
    for (const auto& [x, s] : points) {
      const Station& known = network.stations[s->index];
      f.rows.push_back({scheme.scheme, static_cast<long>(s->ssn), x,
                        spec.latitude_difference ? s->shift_north : s->shift_east,
                        degrees(known.latitude), degrees(known.longitude), degrees(s->latitude),
                        degrees(s->longitude), std::string(s->held ? "yes" : "no")});
    }
  }
  return f;
}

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

}  // namespace

bool is_forward_leg(const Network& network, std::size_t leg) {
  return place_in_run(network, leg).first == 0;
}

std::vector<FigureTable> parameter_figures(const Deck& deck,
                                           const std::vector<AdjustedParameter>& parameters) {
  std::map<std::pair<int, int>, const AdjustedParameter*> by_number;
  for (const AdjustedParameter& p : parameters) by_number[{p.category, p.number}] = &p;
  std::vector<FigureTable> figures;
  for (const ParameterFigureSpec& spec : parameter_figure_specs()) {
    FigureTable f = parameter_figure(deck, by_number, spec);
    if (!f.rows.empty()) figures.push_back(std::move(f));
  }
  return figures;
}

std::vector<FigureTable> coordinate_figures(const Deck& deck,
                                            const std::vector<SchemeStations>& schemes) {
  std::vector<FigureTable> figures;
  if (deck.network.legs.empty() || deck.network.legs.front().readings.empty() || schemes.empty())
    return figures;
  for (const CoordinateFigureSpec& spec : kCoordinateSpecs) {
    std::vector<FigureTable> set{coordinate_figure(deck, schemes, spec, spec.figure, false)};
    if (schemes.size() > 3) {
      const auto middle = schemes.begin() + 3;
      set.push_back(
          coordinate_figure(deck, {schemes.begin(), middle}, spec, spec.figure + 1, true));
      set.push_back(coordinate_figure(deck, {middle, schemes.end()}, spec, spec.figure + 2, true));
    }
    for (FigureTable& f : set)
      if (!f.rows.empty()) figures.push_back(std::move(f));
  }
  return figures;
}

std::vector<SchemeStations> study_comparison_stations(const Study& study) {
  std::vector<SchemeStations> out;
  for (const char letter : std::string_view("ABCDEF")) {
    const SchemeCode scheme = *SchemeCode::parse(std::string(3, letter));
    const auto row = std::find_if(study.rows.begin(), study.rows.end(),
                                  [&](const StudyRow& r) { return r.scheme == scheme; });
    if (row == study.rows.end() || row->failed || row->stations.empty()) continue;
    out.push_back({row->code, row->stations});
  }
  return out;
}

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

bool write_text(const std::filesystem::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary);
  out << text;
  return static_cast<bool>(out.flush());
}

std::string first_line(const std::string& text) {
  const std::size_t end = text.find('\n');
  return text.substr(0, end);
}

}  // namespace

PlotsOutcome write_plots(const std::string& dir, const std::string& deck_title,
                         const std::vector<FigureTable>& figures,
                         const std::string& gnuplot_program, std::string_view path) {
  namespace fs = std::filesystem;
  PlotsOutcome outcome;
  outcome.figures = figures.size();
  std::error_code error;
  fs::create_directories(dir, error);
  if (error) {
    outcome.io_error = fmt::format("cannot create the directory \"{}\": {}", dir, error.message());
    return outcome;
  }
  std::vector<std::string> scripts;
  for (const FigureTable& f : figures) {
    scripts.push_back(f.stem + ".gp");
    if (!write_text(fs::path(dir) / (f.stem + ".csv"), figure_csv(f)) ||
        !write_text(fs::path(dir) / scripts.back(), gnuplot_script(f))) {
      outcome.io_error = fmt::format("cannot write the files of {} in \"{}\"", f.stem, dir);
      return outcome;
    }
  }
  const std::optional<std::string> program = find_program(gnuplot_program, path);
  if (!program) {
    outcome.skipped =
        gnuplot_program.find('/') == std::string::npos
            ? fmt::format("gnuplot not found (no program \"{}\" on PATH)", gnuplot_program)
            : fmt::format("gnuplot not found (no program \"{}\")", gnuplot_program);
  } else if (!scripts.empty()) {
    const std::optional<ProgramRun> run =
        run_program(*program, scripts, fs::absolute(dir).string());
    if (!run)
      outcome.skipped = fmt::format("{} could not be started", *program);
    else if (run->exit_status != 0)
      outcome.skipped = fmt::format("{} failed (exit status {}): {}", *program, run->exit_status,
                                    first_line(run->output));
    else
      outcome.drawn = true;
  } else {
    outcome.drawn = true;
  }
  if (!write_text(fs::path(dir) / "index.html", index_html(deck_title, figures, outcome.skipped)))
    outcome.io_error = fmt::format("cannot write \"{}\"", (fs::path(dir) / "index.html").string());
  return outcome;
}

PlotsOutcome plot_results(const std::string& dir, const Deck& deck, const RunResults& results,
                          const std::string& gnuplot_program, std::string_view path) {
  const AdjustmentResult& result = results.adjustment;
  std::vector<FigureTable> figures{network_figure(results.network)};
  for (FigureTable& f : parameter_figures(deck, adjusted_parameters(deck, result)))
    figures.push_back(std::move(f));
  std::vector<SchemeStations> schemes;
  if (results.study.has_value()) schemes = study_comparison_stations(*results.study);
  if (schemes.empty()) schemes.push_back({deck.scheme_code(), adjusted_stations(deck, result)});
  for (FigureTable& f : coordinate_figures(deck, schemes)) figures.push_back(std::move(f));
  return write_plots(dir, deck.title, figures, gnuplot_program, path);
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
