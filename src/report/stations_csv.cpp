#include "inertc/report/stations_csv.hpp"

#include <fmt/format.h>

#include <string>
#include <type_traits>
#include <variant>

#include "inertc/report/station_fields.hpp"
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
  std::string out;
  for (const std::string& name : station_field_names()) out += (out.empty() ? "" : ",") + name;
  out += '\n';
  for (const MapStation& m : map.stations) {
    std::string row;
    for (const StationField& f : station_fields(m)) {
      if (!row.empty()) row += ',';
      // Every number in its shortest exact form: a spreadsheet rounds as its user asks.
      std::visit(
          [&row](const auto& v) {
            if constexpr (std::is_same_v<std::decay_t<decltype(v)>, std::string>)
              row += quoted(v);
            else
              row += fmt::format("{}", v);
          },
          f.value);
    }
    out += row + '\n';
  }
  return out;
}

}  // namespace inertc
