#pragma once
/// \file deck_records.hpp
/// Pass one of the deck reader (thesis §4.1): the lines of a deck as cards, each card's fields
/// decoded and checked into a typed record, and the counts INERTC's preliminary pass made
/// before it set storage aside. Pass two (deck_reader.hpp) applies the rules that need
/// context. Bad fields are reported to the Diagnostics and left at defaults or empty, so that
/// one bad field does not hide the rest of the deck.

#include <array>
#include <istream>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "inertc/deck/allocation.hpp"
#include "inertc/deck/card.hpp"
#include "inertc/deck/deck.hpp"

namespace inertc {

/// One of the thirteen record codes of the contract (kRecordLayouts).
[[nodiscard]] bool known_record_code(std::string_view code);

/// The deck's cards. Blank lines and `#` comments are skipped; TABs, lines longer than 80
/// columns with text past column 80, bad sequence numbers and unknown record codes are
/// reported (the card is still kept so that the rest of the deck is checked).
[[nodiscard]] std::vector<Card> read_cards(std::istream& in, Diagnostics& diags);

/// Sets one option (a key of option_keys()) from its card spelling; returns what was expected
/// if the value is bad.
[[nodiscard]] std::optional<std::string> set_option(Options& options, std::string_view key,
                                                    std::string_view value);

/// `*AA*`.
struct TitleRecord {
  std::string title;
};
/// `*13*`; no ellipsoid when a field is bad.
struct DatumRecord {
  std::optional<Ellipsoid> ellipsoid;
};
/// One valid `KEY=VALUE` token of an `*OP*` card.
struct OptionSetting {
  std::string key;
  std::string value;
  Token token;
};
/// `*OP*`: every token as written, and the valid settings.
struct OptionRecord {
  std::vector<std::string> tokens;
  std::vector<OptionSetting> settings;  ///< the valid ones
};
/// `*80*`.
struct StationRecord {
  std::optional<Station> station;  ///< none without a valid SSN
};
/// `*86*`: the orthometric height of the station of the `*80*` before it.
struct HeightRecord {
  std::optional<int> ssn;
  std::optional<double> orthometric_height;  ///< metres; none when columns 17-23 are blank
};
/// `*FX*`.
struct HeldRecord {
  std::optional<HeldStation> held;
};
/// `*AS*`: the code as written, and parsed if valid.
struct SchemeRecord {
  std::optional<SchemeCode> scheme;
  std::string text;
};
/// `*AL*`.
struct ControlRecord {
  std::array<std::optional<ControlField>, kCategories> fields;  ///< none: a bad field
};
/// `*PW*`; none when a field is bad.
struct WeightRecord {
  std::optional<ParameterWeight> weight;
};
/// `*ST*`: the tokens as written and the schemes they name, expanded.
struct StudyRecord {
  std::vector<std::string> tokens;
  std::vector<SchemeCode> schemes;
  /// `SEARCH` or `EXHAUSTIVE` (allocation_search.hpp), with the columns of the last such token.
  std::optional<SearchMode> search;
  int search_first = 0;
  int search_last = 0;
};
/// `*LG*`: the leg, and which of its key fields were valid (pass two needs them).
struct LegRecord {
  Leg leg;
  std::optional<int> number;
  std::optional<int> run;
  std::optional<Direction> direction;
};
/// `*UP*` or `*MK*`: the reading, and which of its key fields were valid.
struct ReadingRecord {
  Reading reading;
  std::optional<int> ssn;
  std::optional<double> clock;
  int elevation_decimals = 0;
};

/// A decoded card; monostate for an unknown record code.
using RecordData = std::variant<std::monostate, TitleRecord, DatumRecord, OptionRecord,
                                StationRecord, HeightRecord, HeldRecord, SchemeRecord,
                                ControlRecord, WeightRecord, StudyRecord, LegRecord, ReadingRecord>;

/// A card and what pass one made of it.
struct DeckRecord {
  const Card* card = nullptr;
  RecordData data;
};

/// What pass one counted: enough to set storage aside and to know the allocation source.
struct DeckCounts {
  RecordCounts records;
  std::size_t stations = 0;
  std::size_t legs = 0;
  std::array<int, kCategories> new_parameters{};  ///< `NEW` fields per category
  int first_scheme_line = 0;                      ///< first `*AS*`
  int first_control_line = 0;                     ///< first `*AL*`
  int first_title_line = 0;                       ///< first `*AA*`
};

/// Decodes and checks every field of one card.
[[nodiscard]] RecordData decode_card(const Card& card, Numbering numbering, Diagnostics& diags);

/// The numbering of a deck: Wide when one of its `*OP*` cards says NUMBERS=WIDE (wherever it
/// stands: the cards before it are read under it too).
[[nodiscard]] Numbering numbering_of(const std::vector<Card>& cards);
/// Adds a decoded card to the counts.
void count_record(const DeckRecord& record, DeckCounts& counts);

}  // namespace inertc
