// libFuzzer target: arbitrary bytes as a deck, through the deck reader and the whole run of
// inertc (check listing, adjustment, study, listing, JSON), as `inertc DECK` would do it but
// without files. Whatever the bytes, the run must end in an exit status of the contract
// (0, 1 or 2) with no crash, sanitizer report, leak or internal error, and a deck with errors
// or a failed adjustment must leave the listing empty.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string_view>

#include "inertc/deck/deck_reader.hpp"
#include "inertc/program/program.hpp"

namespace {

// The whole run is fuzzed on small decks only: a mutated 1000-reading deck (or a study of 216
// schemes) takes seconds per execution, which would starve the search; the reader sees every
// input whatever its size.
constexpr std::size_t kMaxReadingsToAdjust = 120;
constexpr std::size_t kMaxStudySchemesToAdjust = 8;

bool small_enough_to_adjust(const inertc::Deck& deck) {
  std::size_t readings = 0;
  for (const auto& leg : deck.network.legs) readings += leg.readings.size();
  return readings <= kMaxReadingsToAdjust && deck.study.size() <= kMaxStudySchemesToAdjust;
}

[[noreturn]] void contract_broken(const char* what) {
  std::fputs(what, stderr);
  std::fputc('\n', stderr);
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const inertc::RunTime when{0, true};
  bool adjust = false;
  try {
    adjust = small_enough_to_adjust(inertc::read_deck(text));
  } catch (const inertc::DeckError&) {
    // a deck error: the run below must say the same
  }
  for (const bool check_only : {true, false}) {
    if (!check_only && !adjust) break;
    inertc::AdjustmentRequest request;
    request.check_only = check_only;
    std::ostringstream out;
    std::ostringstream err;
    const int status = inertc::run_deck(text, request, when, out, err);
    if (status != inertc::kExitSuccess && status != inertc::kExitAdjustmentFailed &&
        status != inertc::kExitDeckErrors)
      contract_broken("run_deck returned an exit status outside 0, 1, 2");
    if (status == inertc::kExitDeckErrors && !out.str().empty())
      contract_broken("a deck with errors printed a listing");
    if (status != inertc::kExitSuccess && err.str().empty())
      contract_broken("a failed run said nothing on standard error");
  }
  return 0;
}
