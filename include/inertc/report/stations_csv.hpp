#pragma once
/// \file stations_csv.hpp
/// `inertc --csv FILE`: the adjusted stations as CSV for spreadsheets (RFC 4180 quoting, LF line
/// ends), one row per station in Network::stations order: SSN, name, role (held, known, new),
/// the adjusted latitude and longitude in decimal degrees (longitude positive east) and as
/// printed in the listing, the elevation, the shifts and standard deviations north, east and up
/// in metres, and the 95 % error ellipse (at 95 % whatever CONFIDENCE is, as its columns'
/// names say; with the variance of ELLIPSES=). Numbers with full precision.

#include <string>

namespace inertc {

struct NetworkMap;  // network_map.hpp

[[nodiscard]] std::string stations_csv(const NetworkMap& map);

}  // namespace inertc
