#pragma once
/// \file deck_reader.hpp
/// The two-pass deck reader (thesis §4.1): the first pass checks every card and counts records,
/// stations, legs and parameters; the second builds the Deck. All errors are collected
/// (up to kMaxDeckDiagnostics) and thrown together as a DeckError.

#include <istream>
#include <string_view>

#include "inertc/deck/deck.hpp"
#include "inertc/deck/deck_error.hpp"

namespace inertc {

/// Reads a deck. Throws DeckError listing every violation of the contract.
[[nodiscard]] Deck read_deck(std::istream& in);
/// Reads a deck held in a string.
[[nodiscard]] Deck read_deck(std::string_view text);

/// The reader takes a `*UP*` or `*MK*` card whose latitude, longitude and elevation are all
/// blank as a planned reading (Reading::has_coordinates false). Only a plan (`inertc --plan`)
/// can use one, and only of a station with `*80*` coordinates, from which the planner makes
/// the reading. Throws DeckError naming every reading that breaks this rule.
void require_reading_coordinates(const Deck& deck, bool plan);

}  // namespace inertc
