#pragma once
/// \file deck_writer.hpp
/// Writes a Deck as 80-column card images in the canonical layout of the contract. Reading a
/// canonical deck and writing it back gives the same cards.

#include <ostream>
#include <string>

#include "inertc/deck.hpp"

namespace inertc {

void write_deck(const Deck& deck, std::ostream& out);
[[nodiscard]] std::string deck_text(const Deck& deck);

}  // namespace inertc
