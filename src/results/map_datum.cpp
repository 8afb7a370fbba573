// The deck's datum for the maps, through PROJ's C API (map_datum.hpp). Every call owns its own
// PROJ context, so that nothing is shared between threads or runs, and the network is off:
// PROJ uses what is installed (proj-data), the same on every run.

#include "inertc/results/map_datum.hpp"

#include <fmt/format.h>
#include <proj.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <numbers>

#include "inertc/deck/angle.hpp"

namespace inertc {

namespace {

/// The name in capitals with every blank, '-', '_' and '.' removed: "NORTH AMERICAN DATUM-27"
/// and "North_American_Datum_1927" become NORTHAMERICANDATUM27 and NORTHAMERICANDATUM1927.
std::string squeezed(std::string_view name) {
  std::string s;
  for (const char c : name)
    if (std::isalnum(static_cast<unsigned char>(c)))
      s += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

class Context {
 public:
  Context() : ctx_(proj_context_create()) {
    if (ctx_ == nullptr) throw MapDatumError("PROJ: cannot create a context");
    proj_context_set_enable_network(ctx_, 0);
    proj_log_level(ctx_, PJ_LOG_NONE);
  }
  ~Context() { proj_context_destroy(ctx_); }
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;
  [[nodiscard]] PJ_CONTEXT* get() const { return ctx_; }

 private:
  PJ_CONTEXT* ctx_;
};

class Object {
 public:
  explicit Object(PJ* pj) : pj_(pj) {}
  ~Object() {
    if (pj_ != nullptr) proj_destroy(pj_);
  }
  Object(const Object&) = delete;
  Object& operator=(const Object&) = delete;
  [[nodiscard]] PJ* get() const { return pj_; }
  explicit operator bool() const { return pj_ != nullptr; }

 private:
  PJ* pj_;
};

/// From `from` to `to`, with longitude first and degrees in and out (proj_normalize_for_
/// visualization), keeping PROJ's candidate operations so that each point gets the one of its
/// area, as cs2cs does.
PJ* transformation(const Context& ctx, const std::string& from, const std::string& to) {
  Object raw(proj_create_crs_to_crs(ctx.get(), from.c_str(), to.c_str(), nullptr));
  if (!raw)
    throw MapDatumError(fmt::format("PROJ finds no transformation from {} to {}", from, to));
  PJ* normalized = proj_normalize_for_visualization(ctx.get(), raw.get());
  if (normalized == nullptr)
    throw MapDatumError(fmt::format("PROJ cannot normalize {} -> {}", from, to));
  return normalized;
}

/// An operation's name without the axis swaps of proj_normalize_for_visualization: "axis order
/// change (2D) + NAD27 to WGS 84 (6) + axis order change (2D)" is "NAD27 to WGS 84 (6)".
std::string operation_name(const PJ* op) {
  const char* raw = op != nullptr ? proj_get_name(op) : nullptr;
  if (raw == nullptr) return "unnamed";
  const std::string name = raw;
  std::string out;
  std::size_t start = 0;
  while (start <= name.size()) {
    auto end = name.find(" + ", start);
    if (end == std::string::npos) end = name.size();
    const std::string part = name.substr(start, end - start);
    if (!part.starts_with("axis order change")) out += (out.empty() ? "" : " + ") + part;
    start = end + 3;
  }
  return out.empty() ? name : out;
}

PJ_COORD transformed(PJ* p, double latitude, double longitude) {
  const PJ_COORD out =
      proj_trans(p, PJ_FWD, proj_coord(degrees(longitude), degrees(latitude), 0.0, HUGE_VAL));
  if (!std::isfinite(out.xy.x) || !std::isfinite(out.xy.y) || out.xy.x == HUGE_VAL)
    throw MapDatumError(fmt::format("PROJ cannot transform the position {:.8f} {:.8f}",
                                    degrees(latitude), degrees(longitude)));
  return out;
}

}  // namespace

std::string proj_release() {
  return proj_info().version;
}

std::optional<int> epsg_of_datum(std::string_view name) {
  const std::string s = squeezed(name);
  const auto has = [&](std::string_view w) { return s.find(w) != std::string::npos; };
  // "NAD 27" and "NORTH AMERICAN DATUM-27 / 1927", not "NAD 83" spelt the same way.
  const bool north_american = has("NAD") || has("NORTHAMERICANDATUM");
  if (north_american && (has("NAD27") || has("DATUM27") || has("1927"))) return 4267;
  if (north_american && (has("NAD83") || has("DATUM83") || has("1983"))) return 4269;
  if (has("WGS84") || has("WGS1984") || has("WORLDGEODETICSYSTEM1984")) return 4326;
  return std::nullopt;
}

int map_datum_epsg(const Ellipsoid& ellipsoid, bool named) {
  if (!named)
    throw MapDatumError(
        "the deck names no datum (no *13* record): the map outputs need one of NAD 27, NAD 83 "
        "or WGS 84 in *13* columns 11-50 to be placed on WGS 84");
  const auto code = epsg_of_datum(ellipsoid.name());
  if (!code)
    throw MapDatumError(fmt::format(
        "the *13* datum \"{}\" (columns 11-50) is none of NAD 27, NAD 83, WGS 84: the map "
        "outputs cannot place it on WGS 84",
        ellipsoid.name()));
  struct Figure {
    int epsg;
    double a;
    double inverse_flattening;
    const char* name;
  };
  static constexpr Figure kFigures[] = {{4267, 6378206.4, 294.978698214, "Clarke 1866"},
                                        {4269, 6378137.0, 298.257222101, "GRS 80"},
                                        {4326, 6378137.0, 298.257223563, "WGS 84"}};
  for (const Figure& f : kFigures)
    if (f.epsg == *code && (std::abs(ellipsoid.a() - f.a) > 0.001 ||
                            std::abs(ellipsoid.inverse_flattening() - f.inverse_flattening) > 1e-6))
      throw MapDatumError(fmt::format(
          "the *13* datum \"{}\" is EPSG:{}, whose ellipsoid is {} (a = {} m, 1/f = {}), but "
          "the card gives a = {} m, 1/f = {}",
          ellipsoid.name(), f.epsg, f.name, f.a, f.inverse_flattening, ellipsoid.a(),
          ellipsoid.inverse_flattening()));
  return *code;
}

Wgs84Positions to_wgs84(int source_epsg, const std::vector<GeographicPosition>& positions) {
  Wgs84Positions out;
  out.source_epsg = source_epsg;
  if (source_epsg == 4326) {
    out.positions = positions;
    out.identity = true;
    out.operations = {"none (the deck's datum is WGS 84)"};
    out.accuracy_m = 0.0;
    return out;
  }
  const Context ctx;
  const Object p(transformation(ctx, fmt::format("EPSG:{}", source_epsg), "EPSG:4326"));
  bool stated = true;
  double accuracy = 0.0;
  for (const GeographicPosition& g : positions) {
    const PJ_COORD c = transformed(p.get(), g.latitude, g.longitude);
    out.positions.push_back({radians(c.lp.phi), radians(c.lp.lam)});
    const Object used(proj_trans_get_last_used_operation(p.get()));
    const std::string words = operation_name(used.get());
    if (std::find(out.operations.begin(), out.operations.end(), words) == out.operations.end()) {
      out.operations.push_back(words);
      const double a = used ? proj_coordoperation_get_accuracy(ctx.get(), used.get()) : -1.0;
      if (a < 0.0)
        stated = false;
      else
        accuracy = std::max(accuracy, a);
    }
  }
  if (stated && !out.operations.empty()) out.accuracy_m = accuracy;
  return out;
}

ProjectedCoordinates project(int source_epsg, const std::string& crs,
                             const std::vector<GeographicPosition>& positions) {
  const Context ctx;
  const Object target(proj_create(ctx.get(), crs.c_str()));
  if (!target || proj_get_type(target.get()) != PJ_TYPE_PROJECTED_CRS)
    throw MapDatumError(fmt::format(
        "--crs {}: expected a projected CRS PROJ knows, such as EPSG:26912 (NAD83 / UTM zone "
        "12N) or EPSG:2223 (NAD83 / Arizona Central (ft))",
        crs));
  ProjectedCoordinates out;
  out.crs = crs;
  out.name = proj_get_name(target.get());
  {
    const Object cs(proj_crs_get_coordinate_system(ctx.get(), target.get()));
    const char* unit = nullptr;
    if (cs)
      proj_cs_get_axis_info(ctx.get(), cs.get(), 0, nullptr, nullptr, nullptr, nullptr, &unit,
                            nullptr, nullptr);
    out.unit = unit != nullptr ? unit : "";
  }
  const std::string source = fmt::format("EPSG:{}", source_epsg);
  const Object p(transformation(ctx, source, crs));
  // proj_factors wants the longitude and latitude of the projected CRS's own geographic CRS.
  const Object base(proj_crs_get_geodetic_crs(ctx.get(), target.get()));
  const std::string base_name = base && proj_get_id_code(base.get(), 0) != nullptr
                                    ? fmt::format("{}:{}", proj_get_id_auth_name(base.get(), 0),
                                                  proj_get_id_code(base.get(), 0))
                                    : source;
  const Object to_base(transformation(ctx, source, base_name));
  for (const GeographicPosition& g : positions) {
    const PJ_COORD c = transformed(p.get(), g.latitude, g.longitude);
    const PJ_COORD b = transformed(to_base.get(), g.latitude, g.longitude);
    const PJ_FACTORS f =
        proj_factors(target.get(), proj_coord(radians(b.lp.lam), radians(b.lp.phi), 0.0, 0.0));
    if (proj_errno(target.get()) != 0)
      throw MapDatumError(fmt::format("--crs {}: PROJ gives no scale factor at {:.8f} {:.8f}", crs,
                                      degrees(g.latitude), degrees(g.longitude)));
    out.positions.push_back({c.xy.x, c.xy.y, degrees(f.meridian_convergence), f.parallel_scale});
  }
  if (!positions.empty()) {
    (void)transformed(p.get(), positions.front().latitude, positions.front().longitude);
    const Object used(proj_trans_get_last_used_operation(p.get()));
    out.operation = operation_name(used.get());
  }
  return out;
}

}  // namespace inertc
