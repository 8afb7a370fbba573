#pragma once
/// \file deck_error.hpp
/// Errors found in a deck: each names the line, the columns and the record code, what was
/// expected and what was found (data/DECK-FORMAT.md, "General rules").

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace inertc {

/// One violation of the deck contract.
struct DeckDiagnostic {
  int line = 0;          ///< 1-based line number in the deck; 0 for the deck as a whole
  int first_column = 0;  ///< 1-based first column of the field; 0 when the whole record is meant
  int last_column = 0;   ///< 1-based last column of the field (inclusive)
  std::string record;    ///< record code as on the card, e.g. "*80*"; empty when unknown
  std::string field;     ///< the field's name, e.g. "latitude"
  std::string expected;  ///< what the contract asks for
  std::string found;     ///< what the card holds (quoted in the message)

  /// E.g. `deck line 57, columns 45-55 (*80* latitude): expected 11 digits DDMMSSsssss,
  /// found "3240O739636"`.
  [[nodiscard]] std::string message() const;
};

/// Text read from a file (a deck, a table) or from the environment, as a message quotes it back:
/// in double quotes, at most 40 characters of it (then `... (N characters in all)`), and every
/// byte that is not printable ASCII written `\xHH`, so that control characters, terminal escape
/// sequences, DEL and invalid UTF-8 never reach a terminal. Every message that quotes what it
/// found takes it through here.
[[nodiscard]] std::string quote_input(std::string_view raw);

/// The most diagnostics one run reports before it stops reading.
inline constexpr std::size_t kMaxDeckDiagnostics = 100;

/// Thrown by the deck reader when a deck breaks the contract; carries every diagnostic found
/// (up to kMaxDeckDiagnostics), in line order.
class DeckError : public std::runtime_error {
 public:
  explicit DeckError(std::vector<DeckDiagnostic> diagnostics);
  [[nodiscard]] const std::vector<DeckDiagnostic>& diagnostics() const noexcept {
    return diagnostics_;
  }

 private:
  std::vector<DeckDiagnostic> diagnostics_;
};

}  // namespace inertc
