#include "inertc/deck/deck_error.hpp"

#include <fmt/format.h>

#include <string_view>

namespace inertc {

namespace {

// The most characters of raw input a message quotes: a 10 MB line must not become a 10 MB
// message.
constexpr std::size_t kMaxQuotedCharacters = 40;

}  // namespace

std::string quote_input(std::string_view raw) {
  std::string quoted = "\"";
  std::size_t shown = 0;
  for (; shown < raw.size() && shown < kMaxQuotedCharacters; ++shown) {
    const auto c = static_cast<unsigned char>(raw[shown]);
    if (c >= 0x20 && c < 0x7F)
      quoted += static_cast<char>(c);
    else
      quoted += fmt::format("\\x{:02X}", c);
  }
  quoted += '"';
  if (shown < raw.size()) quoted += fmt::format("... ({} characters in all)", raw.size());
  return quoted;
}

std::string DeckDiagnostic::message() const {
  std::string where = line > 0 ? fmt::format("deck line {}", line) : std::string("deck");
  if (first_column > 0) {
    where += first_column == last_column
                 ? fmt::format(", column {}", first_column)
                 : fmt::format(", columns {}-{}", first_column, last_column);
  }
  std::string what;
  if (!record.empty() || !field.empty()) {
    what = " (" + record + (record.empty() || field.empty() ? "" : " ") + field + ")";
  }
  return fmt::format("{}{}: expected {}, found {}", where, what, expected, quote_input(found));
}

namespace {
std::string summary(const std::vector<DeckDiagnostic>& diagnostics) {
  if (diagnostics.empty()) return "deck error";
  return diagnostics.size() == 1
             ? diagnostics.front().message()
             : fmt::format("{} (and {} more deck errors)", diagnostics.front().message(),
                           diagnostics.size() - 1);
}
}  // namespace

DeckError::DeckError(std::vector<DeckDiagnostic> diagnostics)
    : std::runtime_error(summary(diagnostics)), diagnostics_(std::move(diagnostics)) {}

}  // namespace inertc
