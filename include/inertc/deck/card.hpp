#pragma once
/// \file card.hpp
/// One 80-column card image of a deck and typed access to its fields by 1-based column range
/// (data/DECK-FORMAT.md; the fields themselves are in card_layout.hpp). Every failure to read a
/// field is a DeckDiagnostic naming the line, the columns, the record code, what was expected
/// and what the card holds.

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "inertc/deck/card_layout.hpp"
#include "inertc/deck/deck_error.hpp"
#include "inertc/deck/network.hpp"

namespace inertc {

/// The value of a field, or the diagnostic that says why it could not be read.
template <class T>
class Parsed {
 public:
  Parsed(T value) : content_(std::move(value)) {}               // NOLINT(implicit)
  Parsed(DeckDiagnostic error) : content_(std::move(error)) {}  // NOLINT(implicit)
  [[nodiscard]] bool ok() const { return content_.index() == 0; }
  [[nodiscard]] const T& value() const { return std::get<0>(content_); }
  [[nodiscard]] const DeckDiagnostic& error() const { return std::get<1>(content_); }

 private:
  std::variant<T, DeckDiagnostic> content_;
};

/// Collects the diagnostics of a deck; the reader throws them together at the end.
class Diagnostics {
 public:
  void add(DeckDiagnostic d) { list_.push_back(std::move(d)); }
  /// The value of a field, or nothing after recording why it could not be read.
  template <class T>
  std::optional<T> take(const Parsed<T>& parsed) {
    if (parsed.ok()) return parsed.value();
    add(parsed.error());
    return std::nullopt;
  }
  [[nodiscard]] bool empty() const { return list_.empty(); }
  [[nodiscard]] std::size_t size() const { return list_.size(); }
  /// Sorted by line, then column (stable, so one card's errors keep their order), and cut
  /// to kMaxDeckDiagnostics.
  [[nodiscard]] std::vector<DeckDiagnostic> sorted() const;

 private:
  std::vector<DeckDiagnostic> list_;
};

/// A blank-separated token of a free-format field (`*OP*`, `*ST*`) with its columns.
struct Token {
  std::string text;
  int first = 0;
  int last = 0;
};

/// A number written with an explicit decimal point, and how many digits follow the point
/// (the precision of an `*80*` elevation, thesis Table 1).
struct ExplicitDecimal {
  double value = 0.0;
  int decimals = 0;
};

/// One card image, padded with blanks to 80 columns.
class Card {
 public:
  static constexpr int kWidth = layout::kWidth;

  /// \param image the line, at most 80 characters (the reader checks longer lines)
  /// \param line 1-based line number in the deck
  Card(std::string_view image, int line);

  [[nodiscard]] int line() const { return line_; }
  /// The record code as on the card (e.g. `*80*`).
  [[nodiscard]] std::string_view code() const { return text(layout::kCode); }
  /// The raw text of columns first..last.
  [[nodiscard]] std::string_view text(int first, int last) const;
  [[nodiscard]] std::string_view text(const Field& f) const { return text(f.first, f.last); }
  [[nodiscard]] bool blank(const Field& f) const;
  /// The field with leading and trailing blanks removed.
  [[nodiscard]] std::string trimmed(const Field& f) const;
  /// The field with trailing blanks removed (names, titles, remarks).
  [[nodiscard]] std::string trimmed_right(const Field& f) const;
  /// Blank-separated tokens of a field.
  [[nodiscard]] std::vector<Token> tokens(const Field& f) const;

  /// A diagnostic for field f; `found` is the raw field text unless given.
  [[nodiscard]] DeckDiagnostic error(const Field& f, std::string expected) const;
  [[nodiscard]] DeckDiagnostic error(const Field& f, std::string expected, std::string found) const;

 private:
  std::string image_;
  int line_ = 0;
};

/// Whether blanks may stand on the left only (Blue Book right-justified numbers) or on
/// either side (`*AL*` fields).
enum class Justify { Right, Either };

/// A non-blank field that must be blank (an unused column: its content is most likely a field
/// written one column off).
[[nodiscard]] std::optional<DeckDiagnostic> require_blank(const Card& card, const Field& f);

/// A decimal integer in [min, max]; a blank field is nothing.
[[nodiscard]] Parsed<std::optional<int>> read_optional_integer(const Card& card, const Field& f,
                                                               Justify justify, int min, int max);
/// A decimal integer in [min, max]; a blank field is an error.
[[nodiscard]] Parsed<int> read_integer(const Card& card, const Field& f, Justify justify, int min,
                                       int max);
/// A decimal integer in [min, max] that may exceed int (the `*13*` axis in millimetres).
[[nodiscard]] Parsed<long long> read_long(const Card& card, const Field& f, Justify justify,
                                          long long min, long long max);
/// Exactly f's width in digits, no blanks (implied-decimal fields), as an integer.
[[nodiscard]] Parsed<long long> read_digits(const Card& card, const Field& f,
                                            std::string_view layout);
/// One character among `allowed` (hemisphere letters, directions).
[[nodiscard]] Parsed<char> read_letter(const Card& card, const Field& f, std::string_view allowed);
/// An angle `DDMMSSsssss` (degree_digits = 2) or `DDDMMSSsssss` (3): degrees, minutes below
/// 60, seconds with 5 implied decimals below 60, at most max_degrees in all. Radians, >= 0,
/// computed from the exact count of 1e-5 arc-seconds so that nothing is lost but the final
/// rounding.
[[nodiscard]] Parsed<double> read_angle(const Card& card, const Field& f, int degree_digits,
                                        int max_degrees);
/// A time of day `HHMMSSss`: seconds after midnight, 0 <= t < 86400.
[[nodiscard]] Parsed<double> read_clock(const Card& card, const Field& f);
/// A date `YYYYMMDD` that exists in the calendar.
[[nodiscard]] Parsed<CivilDate> read_date(const Card& card, const Field& f);
/// A number with an explicit decimal point (`104.`, `-12.345`); signed if allow_sign.
[[nodiscard]] Parsed<ExplicitDecimal> read_explicit(const Card& card, const Field& f,
                                                    bool allow_sign);
/// A number with an explicit decimal point or in E-notation (`1.5E-9`, `2E-3`), signed.
[[nodiscard]] Parsed<double> read_real(const Card& card, const Field& f);

/// Parses a whole string as a decimal number (used for `*OP*` values too); nothing if the text
/// is not entirely a finite number.
[[nodiscard]] std::optional<double> parse_number(std::string_view text);

}  // namespace inertc
