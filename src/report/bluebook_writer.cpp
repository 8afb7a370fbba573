#include "inertc/report/bluebook_writer.hpp"

#include <fmt/format.h>

#include "inertc/deck/deck_writer.hpp"

namespace inertc {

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
                    std::ostream& out) {
  const std::vector<Station> cards = adjusted_station_cards(deck, stations);
  // NGS's SSN has 4 digits: a wide deck's stations keep inertc's wide `*80*` layout.
  if (deck.options.numbering == Numbering::Wide)
    write_station_cards(cards, out, Numbering::Wide);
  else
    write_ngs_station_cards(cards, out);
}

}  // namespace inertc
