#pragma once
/// \file deck_writer.hpp
/// Writes a Deck as 80-column card images in the canonical layout of the contract. Reading a
/// canonical deck and writing it back gives the same cards.

#include <ostream>
#include <string>
#include <vector>

#include "inertc/deck/deck.hpp"

namespace inertc {

void write_deck(const Deck& deck, std::ostream& out);
/// As above, preceded by one `# ` comment line per entry of `comments` (the reader skips them).
void write_deck(const Deck& deck, std::ostream& out, const std::vector<std::string>& comments);
[[nodiscard]] std::string deck_text(const Deck& deck);

/// Whether the numbers of `network` need the wide numbering (NUMBERS=WIDE): a station number
/// above 9,999, or a leg or run number above 9,999. A Deck with them is written wide.
[[nodiscard]] bool needs_wide_numbering(const Network& network);

/// `*80*` cards of `stations`, every one (known or not) in the given order, numbered 10, 20, ...:
/// the station card as write_deck() writes it, for outputs made of station records alone
/// (bluebook_writer.hpp); with Numbering::Wide in the wide layout (station numbers in columns
/// 11-17).
void write_station_cards(const std::vector<Station>& stations, std::ostream& out,
                         Numbering numbering = Numbering::Standard);

/// The NGS Blue Book's current layout (data/DECK-FORMAT.md): per station an `*80*` card with
/// columns 70-76 blank, the state code in 77-78 and the order and type in 79-80, then an `*86*`
/// card with the elevation as orthometric height in 17-23 (3 implied decimals), numbered 10, 20,
/// ... Standard numbering only: NGS's SSN has 4 digits.
void write_ngs_station_cards(const std::vector<Station>& stations, std::ostream& out);

/// The most decimals (3 at most) with which `metres` fits the elevation field of a `*80*` card
/// (columns 70-76, the point and sign included): 3 up to 999.999 m, 2 up to 9999.99 m.
[[nodiscard]] int elevation_decimals_that_fit(double metres);

}  // namespace inertc
