#include "inertc/report/network_figure.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "inertc/deck/angle.hpp"
#include "inertc/deck/version.hpp"
#include "inertc/report/ellipse_outline.hpp"
#include "inertc/results/network_map.hpp"

namespace inertc {

namespace {

// A gnuplot single-quoted string: nothing is special inside but the quote, written twice.
std::string gp(std::string_view text) {
  std::string out = "'";
  for (const char c : text) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

std::string factor_text(double factor) {
  return fmt::format("{:.0f}", factor);
}

// The local plane: kilometres east and north of an origin.
struct Plane {
  double latitude0 = 0.0;
  double longitude0 = 0.0;
  double m = 1.0;      // metres per radian of latitude
  double n_cos = 1.0;  // metres per radian of longitude
  [[nodiscard]] std::array<double, 2> km(double latitude, double longitude) const {
    return {longitude_difference(longitude, longitude0) * n_cos / 1000.0,
            (latitude - latitude0) * m / 1000.0};
  }
};

struct Style {
  const char* series;
  const char* title;
  const char* colour;
};

}  // namespace

double nice_magnification(double largest, double target) {
  if (!(largest > 0.0) || !(target > largest)) return 1.0;
  const double raw = target / largest;
  const double decade = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double step : {5.0, 2.0, 1.0})
    if (step * decade <= raw) return step * decade;
  return decade;
}

FigureTable network_figure(const NetworkMap& map) {
  FigureTable f;
  f.stem = "fig01-network";
  f.thesis_figure = 1;
  f.columns = {"series", "label", "x_km", "y_km", "dx_km", "dy_km"};
  f.x_column = 2;
  f.y_column = 3;
  if (map.stations.empty()) return f;

  const AdjustedStation& origin = map.stations.front().adjusted;
  const MetresPerRadian scale = map.ellipsoid.metres_per_radian(origin.latitude);
  Plane plane{origin.latitude, origin.longitude, scale.latitude, scale.longitude};
  std::vector<std::array<double, 2>> at;
  for (const MapStation& s : map.stations)
    at.push_back(plane.km(s.adjusted.latitude, s.adjusted.longitude));
  double west = at.front()[0], east = west, south = at.front()[1], north = south;
  for (const auto& [x, y] : at) {
    west = std::min(west, x);
    east = std::max(east, x);
    south = std::min(south, y);
    north = std::max(north, y);
  }
  const double extent_km = std::max({east - west, north - south, 1.0});

  double largest_ellipse = 0.0;
  double largest_shift = 0.0;
  for (const MapStation& s : map.stations) {
    largest_ellipse = std::max(largest_ellipse, s.quality.confidence.semi_major);
    largest_shift =
        std::max(largest_shift, std::hypot(s.adjusted.shift_north, s.adjusted.shift_east));
  }
  const double ellipse_factor = nice_magnification(largest_ellipse, 0.06 * extent_km * 1000.0);
  const double shift_factor = nice_magnification(largest_shift, 0.08 * extent_km * 1000.0);

  // Legs: one segment per pair of consecutive stations, set apart across the direction of
  // travel (north-going legs to the east, south-going to the west, east-going to the north...).
  const double apart = 0.004 * extent_km;
  std::vector<Style> series;
  for (const auto& [letter, title, colour] :
       std::array<std::array<const char*, 3>, 4>{{{"N", "legs travelling north", "#0072B2"},
                                                  {"S", "legs travelling south", "#56B4E9"},
                                                  {"E", "legs travelling east", "#009E73"},
                                                  {"W", "legs travelling west", "#E69F00"}}}) {
    const std::string name = std::string("legs ") + letter;
    bool any = false;
    for (const MapLeg& leg : map.legs) {
      if (direction_letter(leg.direction) != letter[0]) continue;
      const double ox = leg.direction == Direction::North   ? apart
                        : leg.direction == Direction::South ? -apart
                                                            : 0.0;
      const double oy = leg.direction == Direction::East   ? apart
                        : leg.direction == Direction::West ? -apart
                                                           : 0.0;
      for (std::size_t i = 1; i < leg.stations.size(); ++i) {
        const auto& a = at[leg.stations[i - 1]];
        const auto& b = at[leg.stations[i]];
        f.rows.push_back({name, std::string("leg ") + std::to_string(leg.number), a[0] + ox,
                          a[1] + oy, b[0] - a[0], b[1] - a[1]});
        any = true;
      }
    }
    if (any) series.push_back({letter, title, colour});
  }

  // The weakest line: the smaller of the two minimum ratios, which sets the FGCC class.
  std::string weakest_title;
  if (map.summary) {
    const AccuracySummary& s = *map.summary;
    const bool by_shift = s.from_shift.accuracy < s.propagated.accuracy;
    for (const MapLine& line : map.lines) {
      if (!(by_shift ? line.weakest_shift : line.weakest_propagated)) continue;
      const auto& a = at[line.from];
      const auto& b = at[line.to];
      const std::string label = fmt::format("{}-{}", map.stations[line.from].adjusted.ssn,
                                            map.stations[line.to].adjusted.ssn);
      f.rows.push_back({std::string("weakest line"), label, a[0], a[1], b[0] - a[0], b[1] - a[1]});
      const MinimumAccuracy& m = by_shift ? s.from_shift : s.propagated;
      weakest_title =
          fmt::format("weakest line {}, {} by {} ({})", label, ratio_text(m.accuracy, kPlotRatio),
                      by_shift ? "shift" : "propagation", m.fgcc.words());
    }
  }

  // Ellipses as closed outlines of segments, magnified; shifts as arrows from the station.
  for (std::size_t s = 0; s < map.stations.size(); ++s) {
    const MapStation& station = map.stations[s];
    const auto outline =
        ellipse_outline(map.ellipsoid, {station.adjusted.latitude, station.adjusted.longitude},
                        station.quality.confidence, ellipse_factor, 48);
    for (std::size_t i = 1; i < outline.size(); ++i) {
      const auto a = plane.km(outline[i - 1].latitude, outline[i - 1].longitude);
      const auto b = plane.km(outline[i].latitude, outline[i].longitude);
      f.rows.push_back({std::string("ellipses"), static_cast<long>(station.adjusted.ssn), a[0],
                        a[1], b[0] - a[0], b[1] - a[1]});
    }
  }
  for (std::size_t s = 0; s < map.stations.size(); ++s) {
    const AdjustedStation& a = map.stations[s].adjusted;
    const double dx = a.shift_east * shift_factor / 1000.0;
    const double dy = a.shift_north * shift_factor / 1000.0;
    if (std::hypot(dx, dy) < 1e-4 * extent_km) continue;  // no arrow to draw
    f.rows.push_back({std::string("shifts"), static_cast<long>(a.ssn), at[s][0], at[s][1], dx, dy});
  }
  for (const StationRole role : {StationRole::Held, StationRole::Known, StationRole::New})
    for (std::size_t s = 0; s < map.stations.size(); ++s)
      if (map.stations[s].role == role)
        f.rows.push_back({std::string(role_name(role)),
                          static_cast<long>(map.stations[s].adjusted.ssn), at[s][0], at[s][1], 0.0,
                          0.0});

  f.title = fmt::format("Network of {}, scheme {}", map.title, map.scheme);
  f.caption = fmt::format(
      "The network (the thesis' Figure 1, drawn from the deck): held, known and new stations, "
      "the legs by direction of travel (set slightly apart), the {} error ellipses magnified "
      "{} times and the shifts adjusted minus preliminary magnified {} times{}.",
      level_words(map.ellipses), factor_text(ellipse_factor), factor_text(shift_factor),
      weakest_title.empty() ? std::string() : "; the " + weakest_title);
  f.x_label = fmt::format("east of station {} (km)", origin.ssn);
  f.y_label = fmt::format("north of station {} (km)", origin.ssn);

  // The script: segments and arrows as gnuplot vectors (x, y, dx, dy), stations as points.
  std::string g;
  g += fmt::format("# {} (Challstrom 1982, Figure 1, drawn from the deck)\n", f.title);
  g += fmt::format("# Written by inertc {}. Draw again, in this directory: gnuplot {}.gp\n",
                   INERTC_VERSION, f.stem);
  g += fmt::format("# Data: {}.csv; column 1 the series, x, y in columns 3, 4, dx, dy in 5, 6.\n",
                   f.stem);
  g += "reset\nset encoding utf8\nset datafile separator ','\nset termoption noenhanced\n";
  g += fmt::format("set title {}\n", gp(f.title));
  g += fmt::format("set xlabel {}\nset ylabel {}\n", gp(f.x_label), gp(f.y_label));
  g += "set size ratio -1\nset key outside below center vertical box width 1 spacing 1.1\n";
  g += "set grid back xtics ytics lc rgb '#dcdcdc' lw 1 dt 1\n";
  g += fmt::format("set xrange [{:.3f}:{:.3f}]\nset yrange [{:.3f}:{:.3f}]\n",
                   west - 0.06 * extent_km, east + 0.06 * extent_km, south - 0.06 * extent_km,
                   north + 0.06 * extent_km);
  g += fmt::format("data = {}\n", gp(f.stem + ".csv"));
  g += "is(s) = strcol(1) eq s\n";
  std::vector<std::string> plots;
  const auto rows_of = [&](std::string_view name) {
    return std::any_of(f.rows.begin(), f.rows.end(),
                       [&](const auto& row) { return std::get<std::string>(row[0]) == name; });
  };
  for (const Style& s : series)
    plots.push_back(fmt::format(
        "data skip 1 using 3:(is({}) ? column(4) : NaN):5:6 with vectors nohead lw 2 lc rgb {} "
        "title {}",
        gp(std::string("legs ") + s.series), gp(s.colour), gp(s.title)));
  if (rows_of("weakest line"))
    plots.push_back(fmt::format(
        "data skip 1 using 3:(is('weakest line') ? column(4) : NaN):5:6 with vectors nohead "
        "lw 6 lc rgb '#D55E00' title {}",
        gp(weakest_title)));
  plots.push_back(fmt::format(
      "data skip 1 using 3:(is('ellipses') ? column(4) : NaN):5:6 with vectors nohead lw 1.5 "
      "lc rgb '#CC79A7' title {}",
      gp(level_words(map.ellipses) + " error ellipses x " + factor_text(ellipse_factor))));
  if (rows_of("shifts"))
    plots.push_back(fmt::format(
        "data skip 1 using 3:(is('shifts') ? column(4) : NaN):5:6 with vectors head filled "
        "size screen 0.008,20 lw 1.5 lc rgb '#000000' title {}",
        gp("shifts (adjusted - preliminary) x " + factor_text(shift_factor))));
  for (const auto& [role, title, point] :
       std::array<std::array<const char*, 3>, 3>{{{"held", "held stations (*FX*)", "9"},
                                                  {"known", "known stations (*80*)", "7"},
                                                  {"new", "new points", "5"}}})
    if (rows_of(role))
      plots.push_back(
          fmt::format("data skip 1 using 3:(is({}) ? column(4) : NaN) with points pt {} ps 1.6 "
                      "lc rgb '#000000' title {}",
                      gp(role), point, gp(title)));
  plots.push_back(
      "data skip 1 using 3:(is('held') || is('known') || is('new') ? column(4) : NaN):2 "
      "with labels offset 1.2,0.6 left font ',9' notitle");
  std::string plot = "plot ";
  for (std::size_t i = 0; i < plots.size(); ++i) plot += (i > 0 ? ", \\\n     " : "") + plots[i];
  g += "set terminal svg size 1000,1150 font 'Sans,14' background rgb 'white'\n";
  g += fmt::format("set output {}\n", gp(f.stem + ".svg"));
  g += plot + "\n";
  g += "set terminal pngcairo size 1000,1150 font 'Sans,11' background rgb 'white'\n";
  g += fmt::format("set output {}\n", gp(f.stem + ".png"));
  g += "replot\nunset output\n";
  f.script = std::move(g);
  for (const Style& s : series) f.series.push_back(std::string("legs ") + s.series);
  return f;
}

}  // namespace inertc
