#include "inertc/adjustment/geometry_notes.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "inertc/adjustment/error_ellipse.hpp"
#include "inertc/deck/angle.hpp"

namespace inertc {

namespace {

std::string distance_words(double metres) {
  return metres >= 10000.0  ? fmt::format("{:.0f} km", metres / 1000.0)
         : metres >= 1000.0 ? fmt::format("{:.1f} km", metres / 1000.0)
                            : fmt::format("{:.0f} m", metres);
}

std::string ssn_list(const std::vector<int>& ssns) {
  std::string out;
  for (std::size_t k = 0; k < ssns.size(); ++k) {
    if (k > 0) out += k + 1 == ssns.size() ? " and " : ", ";
    out += std::to_string(ssns[k]);
  }
  return out;
}

}  // namespace

std::vector<CollinearHeldStations> collinear_held_stations(const Deck& deck) {
  const Network& network = deck.network;
  const std::vector<std::size_t> part = connected_parts(network);
  std::map<std::size_t, std::vector<std::size_t>> held_of;  // part root -> station indices
  std::vector<std::size_t> order;
  for (const HeldStation& h : network.held) {
    const auto s = network.find_station(h.ssn);
    if (!s) continue;
    auto& list = held_of[part[*s]];
    if (list.empty()) order.push_back(part[*s]);
    list.push_back(*s);
  }
  std::vector<CollinearHeldStations> notes;
  for (std::size_t root : order) {
    const std::vector<std::size_t>& held = held_of[root];
    if (held.size() < 2) continue;
    // The centroid's longitude as a mean of differences from the first station, so that a
    // group across the antimeridian has its centroid among the stations, not half a world off.
    const double lambda_first = network.stations[held.front()].longitude;
    double phi0 = 0.0, lambda0 = lambda_first;
    for (std::size_t s : held) {
      phi0 += network.stations[s].latitude / static_cast<double>(held.size());
      lambda0 += longitude_difference(network.stations[s].longitude, lambda_first) /
                 static_cast<double>(held.size());
    }
    const MetresPerRadian metres = deck.ellipsoid.metres_per_radian(phi0);
    const double m = metres.latitude;
    const double n = metres.longitude;
    std::vector<double> north, east;
    double nn = 0.0, ne = 0.0, ee = 0.0;
    for (std::size_t s : held) {
      north.push_back((network.stations[s].latitude - phi0) * m);
      east.push_back(longitude_difference(network.stations[s].longitude, lambda0) * n);
      nn += north.back() * north.back();
      ne += north.back() * east.back();
      ee += east.back() * east.back();
    }
    // The best-fitting line through the centroid is the major axis of the stations' scatter
    // (total least squares).
    const double azimuth = error_ellipse(nn, ne, ee).azimuth;
    double offset = 0.0, low = 0.0, high = 0.0;
    for (std::size_t k = 0; k < held.size(); ++k) {
      const double along = north[k] * std::cos(azimuth) + east[k] * std::sin(azimuth);
      const double across = -north[k] * std::sin(azimuth) + east[k] * std::cos(azimuth);
      offset = std::max(offset, std::abs(across));
      low = std::min(low, along);
      high = std::max(high, along);
    }
    const double length = high - low;
    if (held.size() >= 3 && !(offset < kNearlyCollinear * length)) continue;
    CollinearHeldStations note;
    for (std::size_t s : held) note.ssns.push_back(network.stations[s].ssn);
    note.offset = offset;
    note.length = length;
    note.words = held.size() == 2
                     ? fmt::format(
                           "only {} are held in this part of the network: rotation about the "
                           "line joining them, {} long, is weakly fixed",
                           ssn_list(note.ssns), distance_words(length))
                     : fmt::format(
                           "held stations {} lie within {} of a line {} long: rotation "
                           "about that line is weakly fixed",
                           ssn_list(note.ssns), distance_words(offset), distance_words(length));
    notes.push_back(std::move(note));
  }
  return notes;
}

}  // namespace inertc
