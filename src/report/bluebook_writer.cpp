#include "inertc/report/bluebook_writer.hpp"

#include <fmt/format.h>

#include "inertc/deck/deck_writer.hpp"
#include "inertc/deck/version.hpp"
#include "inertc/report/format.hpp"

namespace inertc {

namespace {

std::string ssn_list(const std::vector<int>& ssns) {
  if (ssns.empty()) return "none";
  std::string text;
  for (const int ssn : ssns) {
    if (!text.empty()) text += ' ';
    text += std::to_string(ssn);
  }
  return text;
}

}  // namespace

std::vector<Station> adjusted_station_cards(const Deck& deck,
                                            const std::vector<AdjustedStation>& stations) {
  std::vector<Station> cards;
  cards.reserve(stations.size());
  for (const AdjustedStation& a : stations) {
    Station s = deck.network.stations.at(a.index);
    s.latitude = a.latitude;
    s.longitude = a.longitude;
    s.elevation = a.elevation;
    s.elevation_decimals = elevation_decimals_that_fit(a.elevation);
    s.known = true;
    cards.push_back(std::move(s));
  }
  return cards;
}

void write_bluebook(const Deck& deck, const std::vector<AdjustedStation>& stations,
                    const BluebookSource& source, std::ostream& out) {
  std::vector<int> new_points;
  std::vector<int> held;
  bool coarse_elevation = false;
  for (const AdjustedStation& s : stations) {
    if (s.is_new) new_points.push_back(s.ssn);
    if (s.held) held.push_back(s.ssn);
    coarse_elevation = coarse_elevation || elevation_decimals_that_fit(s.elevation) < 3;
  }
  out << fmt::format("# inertc {}: adjusted positions of the deck \"{}\"\n", INERTC_VERSION,
                     deck.title);
  out << fmt::format("# scheme {}, adjusted {}, {} after {} iterations\n", source.scheme,
                     utc_date_time(source.utc_seconds),
                     source.converged ? "converged" : "NOT CONVERGED", source.iterations);
  out << fmt::format("# datum {} (a = {} m, 1/f = {}), as in the deck\n", deck.ellipsoid.name(),
                     deck.ellipsoid.a(), deck.ellipsoid.inverse_flattening());
  out << fmt::format("# {} stations; held (*FX*): {}\n", stations.size(), ssn_list(held));
  out << fmt::format("# new points (no *80* record in the deck, written without a name): {}\n",
                     ssn_list(new_points));
  out << (coarse_elevation
              ? "# elevations to 0.001 m, 0.01 m where 3 decimals do not fit columns 70-76\n"
              : "# elevations to 0.001 m\n");
  if (deck.options.numbering == Numbering::Wide)
    out << "# station numbers in columns 11-17 (NUMBERS=WIDE)\n";
  write_station_cards(adjusted_station_cards(deck, stations), out, deck.options.numbering);
}

}  // namespace inertc
