#include "inertc/report/figure_data.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <map>
#include <numbers>
#include <set>

#include "inertc/deck/angle.hpp"
#include "inertc/deck/observation_model.hpp"
#include "inertc/report/format.hpp"
#include "inertc/study/study.hpp"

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
  f.stem = fmt::format("fig{:02}-{}-{}{}", spec.figure,
                       in_lower_case(fmt::format("{}", fmt::join(names, "-"))), group,
                       spec.forward_reverse ? "-fwd-rev" : "");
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
  return degrees(radians) * 60.0;
}

// Indices of the stations the legs of one travel axis read.
std::set<std::size_t> stations_on_axis(const Network& network, bool south_north) {
  std::set<std::size_t> on_axis;
  const StationIndex stations(network);
  for (const Leg& leg : network.legs) {
    if (north_south(leg.direction) != south_north) continue;
    for (const Reading& r : leg.readings)
      if (const auto s = stations.find(r.ssn)) on_axis.insert(*s);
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
                  auxiliary ? "-" + in_lower_case(fmt::format("{}", fmt::join(codes, "-"))) : "");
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
  f.y_label = fmt::format("{} difference, adjusted - known (m{})", in_lower_case(what),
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
  for (const SchemeStations& scheme : schemes) {
    std::vector<std::pair<double, const AdjustedStation*>> points;
    for (const AdjustedStation& s : scheme.stations) {
      const Station& known = network.stations[s.index];
      if (s.is_new || !known.known || !on_axis.contains(s.index)) continue;
      const double change = spec.south_north
                                ? known.latitude - origin.latitude
                                : longitude_difference(known.longitude, origin.longitude);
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

}  // namespace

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

}  // namespace inertc
