#pragma once
/// \file bluebook_writer.hpp
/// `inertc --bluebook FILE`: the adjusted positions in the NGS Blue Book's current layout
/// (Volume I; data/DECK-FORMAT.md): per station an `*80*` record (SSN, name, latitude,
/// longitude, columns 70-76 blank, state code 77-78, order and type 79-80 as the deck had them)
/// and an `*86*` record with the adjusted elevation as orthometric height in columns 17-23 (3
/// implied decimals, 1 mm). Nothing else: no comment lines, which NGS tools do not know. Every
/// station of the adjustment is written, the new points (no `*80*` record in the deck, so no
/// name) too, in Network::stations order. inertc reads the pairs back as stations.
///
/// A card holds latitude and longitude to 1e-5 arc-second (0.3 mm on the ground). Three
/// decimals on the height make a held elevation's default standard error 0.01 m (thesis Table 1).
/// A deck under NUMBERS=WIDE (station numbers beyond NGS's 4 digits) gets inertc's wide `*80*`
/// cards with the elevation in 70-76 instead.

#include <ostream>
#include <string>
#include <vector>

#include "inertc/adjustment/adjustment_report.hpp"
#include "inertc/deck/deck.hpp"

namespace inertc {

/// The adjusted stations as `Station` values ready for write_station_cards(): the adjusted
/// position, the deck's name and state code (blank for a new point), the elevation with as
/// many decimals (up to 3) as the field holds.
[[nodiscard]] std::vector<Station> adjusted_station_cards(
    const Deck& deck, const std::vector<AdjustedStation>& stations);

/// Writes the `*80*` and `*86*` cards of `stations` (adjusted_stations()).
void write_bluebook(const Deck& deck, const std::vector<AdjustedStation>& stations,
                    std::ostream& out);

}  // namespace inertc
