#include "inertc/report/station_fields.hpp"

#include "inertc/deck/angle.hpp"
#include "inertc/report/format.hpp"
#include "inertc/results/network_map.hpp"

namespace inertc {

std::vector<StationField> station_fields(const MapStation& m) {
  const AdjustedStation& s = m.adjusted;
  const ErrorEllipse at95 = m.quality.ellipse_at(0.95);
  return {{"ssn", s.ssn},
          {"name", s.name},
          {"role", std::string(role_name(m.role))},
          {"latitude_deg", degrees(s.latitude)},
          {"longitude_deg", degrees(s.longitude)},
          {"latitude_dms", latitude_dms(s.latitude), -1, false},
          {"longitude_dms", longitude_dms(s.longitude), -1, false},
          {"elevation_m", s.elevation, 4},
          {"shift_north_m", s.shift_north, 4},
          {"shift_east_m", s.shift_east, 4},
          {"shift_up_m", s.shift_up, 4},
          {"sd_north_m", s.sd_north, 4},
          {"sd_east_m", s.sd_east, 4},
          {"sd_up_m", s.sd_up, 4},
          {"cov_north_east_m2", m.quality.covariance(1, 0), 6},
          {"ellipse95_semi_major_m", at95.semi_major, 4},
          {"ellipse95_semi_minor_m", at95.semi_minor, 4},
          {"ellipse95_azimuth_deg", at95.azimuth_degrees(), 1}};
}

std::vector<std::string> station_field_names() {
  std::vector<std::string> names;
  for (const StationField& f : station_fields(MapStation{})) names.emplace_back(f.name);
  return names;
}

}  // namespace inertc
