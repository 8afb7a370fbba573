#pragma once
/// \file bluebook_writer.hpp
/// `inertc --bluebook FILE`: the adjusted positions as `*80*` records in the deck's own card
/// layout (deck_writer.hpp writes the cards), so that inertc and Blue Book tools read them back.
/// Every station of the adjustment is written, the new points (no `*80*` record in the deck)
/// too, in Network::stations order, after `#` comment lines (which the reader skips) saying
/// which deck, scheme and run produced them.
///
/// A card holds latitude and longitude to 1e-5 arc-second (0.3 mm on the ground) and the
/// elevation in columns 70-76: 3 decimals (1 mm) up to 999.999 m, 2 above. The number of
/// decimals on a `*80*` card also sets the standard error of a held elevation (0.01 m for two or
/// more): a deck that takes these cards as its stations therefore holds its `*FX*` elevations
/// at 0.01 m unless its `*FX*` cards say otherwise.

#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "inertc/adjustment/adjustment_report.hpp"
#include "inertc/deck/deck.hpp"

namespace inertc {

/// What the header comment says besides the deck's title.
struct BluebookSource {
  std::string scheme;            ///< the allocation adjusted ("DCA", "*AL*")
  std::int64_t utc_seconds = 0;  ///< when (run_time.hpp: SOURCE_DATE_EPOCH honoured)
  int iterations = 0;
  bool converged = true;
};

/// The adjusted stations as `Station` values ready for write_station_cards(): the adjusted
/// position, the deck's name and state code (blank for a new point), the elevation with as
/// many decimals (up to 3) as the field holds.
[[nodiscard]] std::vector<Station> adjusted_station_cards(
    const Deck& deck, const std::vector<AdjustedStation>& stations);

/// Writes the header comment and the `*80*` cards of `stations` (adjusted_stations()).
void write_bluebook(const Deck& deck, const std::vector<AdjustedStation>& stations,
                    const BluebookSource& source, std::ostream& out);

}  // namespace inertc
