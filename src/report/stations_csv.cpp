#include "inertc/report/stations_csv.hpp"

#include <fmt/format.h>

#include <numbers>
#include <vector>

#include "inertc/deck/angle.hpp"
#include "inertc/report/format.hpp"
#include "inertc/results/network_map.hpp"

namespace inertc {

namespace {

std::string quoted(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

}  // namespace

std::string stations_csv(const NetworkMap& map) {
  std::string out =
      "ssn,name,role,latitude_deg,longitude_deg,latitude_dms,longitude_dms,elevation_m,"
      "shift_north_m,shift_east_m,shift_up_m,sd_north_m,sd_east_m,sd_up_m,cov_north_east_m2,"
      "ellipse95_semi_major_m,ellipse95_semi_minor_m,ellipse95_azimuth_deg\n";
  for (const MapStation& m : map.stations) {
    const AdjustedStation& s = m.adjusted;
    // The columns' names promise 95 %, at every CONFIDENCE (the maps draw the level in force).
    const ErrorEllipse e = m.quality.ellipse_at(0.95);
    out += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", s.ssn,
                       quoted(s.name), role_name(m.role), degrees(s.latitude), degrees(s.longitude),
                       latitude_dms(s.latitude), longitude_dms(s.longitude), s.elevation,
                       s.shift_north, s.shift_east, s.shift_up, s.sd_north, s.sd_east, s.sd_up,
                       m.quality.covariance(1, 0), e.semi_major, e.semi_minor, e.azimuth_degrees());
  }
  return out;
}

}  // namespace inertc
