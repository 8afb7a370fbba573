#pragma once
/// \file deck_writer.hpp
/// Writes a Deck as 80-column card images in the canonical layout of the contract. Reading a
/// canonical deck and writing it back gives the same cards.

#include <ostream>
#include <string>
#include <vector>

#include "inertc/deck.hpp"

namespace inertc {

void write_deck(const Deck& deck, std::ostream& out);
/// As above, preceded by one `# ` comment line per entry of `comments` (the reader skips them).
void write_deck(const Deck& deck, std::ostream& out, const std::vector<std::string>& comments);
[[nodiscard]] std::string deck_text(const Deck& deck);

}  // namespace inertc
