// The two-pass deck reader (thesis §4.1; ../shared/deck-format.md).
//
// Pass one turns every line into a card, checks every field of every card and counts what
// the deck holds (records by code, stations, legs, parameters the `*AL*` records create), as
// INERTC's preliminary pass did before it set storage aside. Pass two walks the decoded records
// in deck order, applies the rules that need context (record order, references, leg blocks,
// times, runs, allocation) and builds the Deck. Every diagnostic of both passes is collected
// and thrown together, sorted by line.

#include "inertc/deck_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <variant>

#include "inertc/card.hpp"

namespace inertc {

namespace {

// ---------------------------------------------------------------------------------------------
// Fields of the contract

constexpr Field kSequence{1, 6, "sequence number"};
constexpr Field kCode{7, 10, "record code"};
constexpr Field kSsn{11, 14, "SSN"};

constexpr std::array<std::string_view, 12> kRecordCodes{
    "*AA*", "*13*", "*OP*", "*80*", "*FX*", "*AS*", "*AL*", "*PW*", "*ST*", "*LG*", "*UP*", "*MK*"};

bool known_code(std::string_view code) {
  return std::find(kRecordCodes.begin(), kRecordCodes.end(), code) != kRecordCodes.end();
}

/// The interval across midnight below which an earlier time reads as the next day.
constexpr double kMidnightWindow = 6.0 * 3600.0;
constexpr double kDay = 86400.0;

std::string category_name(int category) {
  return fmt::format("S{}", category + 1);
}

// ---------------------------------------------------------------------------------------------
// Lines to cards

std::string code_if_known(const std::string& line) {
  if (line.size() < 10) return {};
  const std::string code = line.substr(6, 4);
  return known_code(code) ? code : std::string();
}

/// A TAB makes the columns ambiguous: report its column, then read the card with the TAB as a
/// blank so that the errors further down the deck are still found.
void check_tabs(std::string& line, int number, Diagnostics& diags) {
  const auto tab = line.find('\t');
  if (tab == std::string::npos) return;
  const int column = static_cast<int>(tab) + 1;
  std::replace(line.begin(), line.end(), '\t', ' ');
  diags.add({number, column, column, code_if_known(line), "TAB",
             "blanks only (a TAB makes the columns ambiguous)", "TAB"});
}

void check_length(std::string& line, int number, Diagnostics& diags) {
  if (line.size() <= static_cast<std::size_t>(Card::kWidth)) return;
  const std::string rest = line.substr(Card::kWidth);
  line.resize(Card::kWidth);
  if (rest.find_first_not_of(' ') == std::string::npos) return;
  diags.add({number, Card::kWidth + 1, Card::kWidth + static_cast<int>(rest.size()),
             code_if_known(line), "past column 80", "at most 80 columns", rest});
}

void check_card_frame(const Card& card, Diagnostics& diags) {
  const std::string_view seq = card.text(kSequence);
  const auto first = seq.find_first_not_of(' ');
  const bool seq_ok = first == std::string_view::npos ||
                      std::all_of(seq.begin() + static_cast<long>(first), seq.end(),
                                  [](char c) { return c >= '0' && c <= '9'; });
  if (!seq_ok) diags.add(card.error(kSequence, "blank or digits, right-justified"));
  if (!known_code(card.code())) {
    DeckDiagnostic d = card.error(kCode,
                                  "a record code *AA* *13* *OP* *80* *FX* *AS* *AL* "
                                  "*PW* *ST* *LG* *UP* *MK*");
    d.record.clear();
    diags.add(std::move(d));
  }
}

/// Splits the deck into cards. Blank lines and `#` comments are not cards, so their columns
/// (and a TAB in a comment) do not matter.
std::vector<Card> read_cards(std::istream& in, Diagnostics& diags) {
  std::vector<Card> cards;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();  // a deck saved with CR LF
    if (line.find_first_not_of(' ') == std::string::npos || line.front() == '#') continue;
    check_tabs(line, number, diags);
    if (line.find_first_not_of(' ') == std::string::npos) continue;  // only blanks and TABs
    check_length(line, number, diags);
    cards.emplace_back(line, number);
    check_card_frame(cards.back(), diags);
  }
  return cards;
}

// ---------------------------------------------------------------------------------------------
// Options

bool positive(std::string_view value, double& out) {
  const auto v = parse_number(value);
  if (!v || *v <= 0.0) return false;
  out = *v;
  return true;
}

std::optional<std::set<PrintSection>> parse_print(std::string_view value) {
  std::set<PrintSection> sections;
  std::size_t start = 0;
  while (start <= value.size()) {
    const auto comma = std::min(value.find(',', start), value.size());
    const std::string_view item = value.substr(start, comma - start);
    bool found = false;
    for (PrintSection s : {PrintSection::Residuals, PrintSection::Correlations,
                           PrintSection::Accuracy, PrintSection::Echo}) {
      if (item == to_string(s)) {
        sections.insert(s);
        found = true;
      }
    }
    if (!found) return std::nullopt;
    start = comma + 1;
  }
  return sections;
}

/// The numeric options; returns what was expected if the value is bad.
std::optional<std::string> set_number_option(Options& o, std::string_view key,
                                             std::string_view value) {
  if (key == "ALPHA") {
    const auto v = parse_number(value);
    if (!v || *v <= 0.0 || *v >= 1.0) return "ALPHA=a number between 0 and 1";
    o.alpha = *v;
    return std::nullopt;
  }
  if (key == "MAXITER") {
    const auto v = parse_number(value);
    const bool digits = !value.empty() && std::all_of(value.begin(), value.end(),
                                                      [](char c) { return c >= '0' && c <= '9'; });
    if (!digits || !v || *v < 1.0 || *v > 10000.0) return "MAXITER=an integer 1-10000";
    o.max_iterations = static_cast<int>(*v);
    return std::nullopt;
  }
  double& target = key == "SDLAT"      ? o.sd_latitude
                   : key == "SDLON"    ? o.sd_longitude
                   : key == "SDHGT"    ? o.sd_height
                   : key == "VARIANCE" ? o.variance
                                       : o.converge;
  if (!positive(value, target)) return fmt::format("{}=a number > 0", key);
  return std::nullopt;
}

/// The options that take a word or a list of words.
std::optional<std::string> set_word_option(Options& o, std::string_view key,
                                           std::string_view value) {
  if (key == "ORDER") {
    for (OrderingMethod m : {OrderingMethod::Banker, OrderingMethod::ReverseCuthillMcKee,
                             OrderingMethod::Amd, OrderingMethod::Natural}) {
      if (value == to_string(m)) {
        o.ordering = m;
        return std::nullopt;
      }
    }
    return "ORDER=BANKER, RCM, AMD or NATURAL";
  }
  if (key == "MODEL") {
    if (value != to_string(ObservationModelKind::Challstrom)) return "MODEL=CHALLSTROM";
    o.model = ObservationModelKind::Challstrom;
    return std::nullopt;
  }
  if (key == "T0") {
    if (value != "LEG" && value != "RUN") return "T0=LEG or RUN";
    o.t0 = value == "LEG" ? TimeOrigin::Leg : TimeOrigin::Run;
    return std::nullopt;
  }
  const auto sections = parse_print(value);
  if (!sections) return "PRINT=a comma list of RESIDUALS, CORRELATIONS, ACCURACY, ECHO";
  o.print = *sections;
  return std::nullopt;
}

/// Sets one option (a key of option_keys()) from its card spelling; returns what was expected
/// if the value is bad.
std::optional<std::string> set_option(Options& o, std::string_view key, std::string_view value) {
  const bool word = key == "ORDER" || key == "MODEL" || key == "T0" || key == "PRINT";
  return word ? set_word_option(o, key, value) : set_number_option(o, key, value);
}

// ---------------------------------------------------------------------------------------------
// Pass one: the records, decoded and checked field by field

struct TitleRec {
  std::string title;
};
struct DatumRec {
  std::optional<Ellipsoid> ellipsoid;
};
struct OptionSetting {
  std::string key;
  std::string value;
  Token token;
};
struct OptionRec {
  std::vector<std::string> tokens;
  std::vector<OptionSetting> settings;  ///< the valid ones
};
struct StationRec {
  std::optional<Station> station;  ///< none without a valid SSN
};
struct HeldRec {
  std::optional<HeldStation> held;
};
struct SchemeRec {
  std::optional<SchemeCode> scheme;
  std::string text;
};
struct ControlRec {
  std::array<std::optional<ControlField>, kCategories> fields;  ///< none: a bad field
};
struct WeightRec {
  std::optional<ParameterWeight> weight;
};
struct StudyRec {
  std::vector<std::string> tokens;
  std::vector<SchemeCode> schemes;
};
struct LegRec {
  Leg leg;
  std::optional<int> number;
  std::optional<int> run;
  std::optional<Direction> direction;
};
struct ReadingRec {
  Reading reading;
  std::optional<int> ssn;
  std::optional<double> clock;
  int elevation_decimals = 0;
};

using RecordData = std::variant<std::monostate, TitleRec, DatumRec, OptionRec, StationRec, HeldRec,
                                SchemeRec, ControlRec, WeightRec, StudyRec, LegRec, ReadingRec>;

struct Record {
  const Card* card = nullptr;
  RecordData data;
};

/// What pass one counted: enough to set storage aside and to know the allocation source.
struct Counts {
  RecordCounts records;
  std::size_t stations = 0;
  std::size_t legs = 0;
  std::array<int, kCategories> new_parameters{};  ///< `NEW` fields per category
  int first_scheme_line = 0;                      ///< first `*AS*`
  int first_control_line = 0;                     ///< first `*AL*`
  int first_title_line = 0;                       ///< first `*AA*`
};

void check_blank(const Card& card, const Field& f, Diagnostics& diags) {
  if (auto d = require_blank(card, f)) diags.add(std::move(*d));
}

TitleRec decode_title(const Card& card, Diagnostics&) {
  return {card.trimmed_right({11, 80, "title"})};
}

DatumRec decode_datum(const Card& card, Diagnostics& diags) {
  const Field name{11, 50, "datum name"};
  const Field a_field{51, 60, "semi-major axis"};
  const Field f_field{61, 70, "inverse flattening"};
  check_blank(card, {71, 80, "unused"}, diags);
  const auto a_mm = diags.take(read_long(card, a_field, Justify::Right, 1, 9'999'999'999));
  auto inv_f = diags.take(read_digits(card, f_field, "with 7 implied decimals"));
  if (inv_f && *inv_f <= 10'000'000) {  // 1/f must exceed 1 for an oblate ellipsoid
    diags.add(card.error(f_field, "an inverse flattening > 1 with 7 implied decimals"));
    inv_f.reset();
  }
  if (!a_mm || !inv_f) return {};
  return {Ellipsoid(card.trimmed_right(name), static_cast<double>(*a_mm) / 1000.0,
                    static_cast<double>(*inv_f) / 1e7)};
}

OptionRec decode_options(const Card& card, Diagnostics& diags) {
  OptionRec rec;
  Options scratch;  // validates the values; pass two applies them in deck order
  for (const Token& token : card.tokens({11, 80, "option"})) {
    rec.tokens.push_back(token.text);
    const Field where{token.first, token.last, "option"};
    const auto eq = token.text.find('=');
    if (eq == std::string::npos) {
      diags.add(card.error(where, "KEY=VALUE", token.text));
      continue;
    }
    const std::string key = token.text.substr(0, eq);
    const std::string value = token.text.substr(eq + 1);
    const auto& keys = option_keys();
    if (std::find(keys.begin(), keys.end(), key) == keys.end()) {
      diags.add(card.error(where,
                           "an option key SDLAT, SDLON, SDHGT, VARIANCE, MAXITER, CONVERGE, "
                           "ALPHA, ORDER, MODEL, T0 or PRINT",
                           token.text));
      continue;
    }
    if (auto expected = set_option(scratch, key, value)) {
      diags.add(card.error(where, *expected, token.text));
      continue;
    }
    rec.settings.push_back({key, value, token});
  }
  return rec;
}

/// An angle and its hemisphere letter; the second letter of `letters` makes it negative.
std::optional<double> signed_angle(const Card& card, const Field& digits, const Field& letter,
                                   int degree_digits, int max_degrees, std::string_view letters,
                                   Diagnostics& diags) {
  const auto magnitude = diags.take(read_angle(card, digits, degree_digits, max_degrees));
  const auto hemisphere = diags.take(read_letter(card, letter, letters));
  if (!magnitude || !hemisphere) return std::nullopt;
  return *hemisphere == letters[1] ? -*magnitude : *magnitude;
}

StationRec decode_station(const Card& card, Diagnostics& diags) {
  const auto ssn = diags.take(read_integer(card, kSsn, Justify::Right, 1, 9999));
  const auto lat =
      signed_angle(card, {45, 55, "latitude"}, {56, 56, "latitude hemisphere"}, 2, 90, "NS", diags);
  const auto lon = signed_angle(card, {57, 68, "longitude"}, {69, 69, "longitude hemisphere"}, 3,
                                180, "EW", diags);
  const auto elev = diags.take(read_explicit(card, {70, 76, "elevation"}, true));
  check_blank(card, {79, 80, "unused"}, diags);
  if (!ssn) return {};
  Station s;
  s.ssn = *ssn;
  s.name = card.trimmed_right({15, 44, "station name"});
  s.latitude = lat.value_or(0.0);
  s.longitude = lon.value_or(0.0);
  s.elevation = elev ? elev->value : 0.0;
  s.elevation_decimals = elev ? elev->decimals : 0;
  s.state_code = card.trimmed({77, 78, "state code"});
  s.line = card.line();
  return {s};
}

std::optional<double> read_sd(const Card& card, const Field& f, Diagnostics& diags) {
  if (card.blank(f)) return std::nullopt;
  const auto v = diags.take(read_explicit(card, f, false));
  if (v && v->value <= 0.0) {
    diags.add(card.error(f, "a standard error > 0 with a decimal point", card.trimmed(f)));
    return std::nullopt;
  }
  return v ? std::optional<double>(v->value) : std::nullopt;
}

HeldRec decode_held(const Card& card, Diagnostics& diags) {
  const auto ssn = diags.take(read_integer(card, kSsn, Justify::Right, 1, 9999));
  HeldStation h;
  h.sd_latitude = read_sd(card, {15, 24, "latitude standard error"}, diags);
  h.sd_longitude = read_sd(card, {25, 34, "longitude standard error"}, diags);
  h.sd_elevation = read_sd(card, {35, 44, "elevation standard error"}, diags);
  check_blank(card, {45, 80, "unused"}, diags);
  if (!ssn) return {};
  h.ssn = *ssn;
  h.line = card.line();
  return {h};
}

SchemeRec decode_scheme(const Card& card, Diagnostics& diags) {
  const bool three = card.blank({14, 80, ""});
  const bool nine = card.blank({20, 80, ""});
  if (!three && !nine) {
    diags.add(card.error({11, 80, "scheme code"},
                         "a three-letter group code in columns 11-13 or a nine-letter code in "
                         "columns 11-19",
                         card.trimmed({11, 80, ""})));
    return {};
  }
  const Field f = three ? Field{11, 13, "group code"} : Field{11, 19, "scheme code"};
  if (card.blank({11, 11, ""})) {
    diags.add(card.error(f, "a scheme code starting in column 11"));
    return {};
  }
  const std::string text(card.text(f));
  auto scheme = SchemeCode::parse(text);
  if (!scheme) {
    diags.add(card.error(f, three ? "a three-letter group code of letters A-F"
                                  : "a nine-letter code of letters A-F and '-'"));
  }
  return {scheme, text};
}

std::optional<ControlField> decode_control_field(const Card& card, const Field& f,
                                                 Diagnostics& diags) {
  const std::string text = card.trimmed(f);
  if (text.empty()) return ControlField{};
  if (text == "NEW") return ControlField{ControlField::Kind::New, 0};
  if (text == "OFF") return ControlField{ControlField::Kind::Off, 0};
  const auto k = read_optional_integer(card, f, Justify::Either, 1, 99999);
  if (k.ok() && k.value()) return ControlField{ControlField::Kind::Reuse, *k.value()};
  diags.add(card.error(f, "blank, NEW, OFF or a parameter number", text));
  return std::nullopt;
}

constexpr std::array<std::string_view, kCategories> kControlFieldNames{"S1", "S2", "S3", "S4", "S5",
                                                                       "S6", "S7", "S8", "S9"};

ControlRec decode_control(const Card& card, Diagnostics& diags) {
  ControlRec rec;
  for (int c = 0; c < kCategories; ++c) {
    const Field f{11 + 5 * c, 15 + 5 * c, kControlFieldNames[static_cast<std::size_t>(c)]};
    rec.fields[static_cast<std::size_t>(c)] = decode_control_field(card, f, diags);
  }
  check_blank(card, {56, 80, "unused"}, diags);
  return rec;
}

WeightRec decode_weight(const Card& card, Diagnostics& diags) {
  const auto category =
      diags.take(read_integer(card, {11, 11, "category"}, Justify::Right, 1, kCategories));
  const auto number = diags.take(
      read_optional_integer(card, {12, 16, "parameter number"}, Justify::Either, 1, 99999));
  const auto value = diags.take(read_real(card, {17, 36, "a-priori value"}));
  const Field sd_field{37, 56, "standard error"};
  auto sd = diags.take(read_real(card, sd_field));
  if (sd && *sd <= 0.0) {
    diags.add(card.error(sd_field, "a standard error > 0", card.trimmed(sd_field)));
    sd.reset();
  }
  check_blank(card, {57, 80, "unused"}, diags);
  if (!category || !number || !value || !sd) return {};
  ParameterWeight w;
  w.category = *category - 1;
  w.number = *number;
  w.value = *value;
  w.sd = *sd;
  w.line = card.line();
  return {w};
}

StudyRec decode_study(const Card& card, Diagnostics& diags) {
  StudyRec rec;
  const Field all{11, 80, "study"};
  const auto tokens = card.tokens(all);
  if (tokens.empty()) diags.add(card.error(all, "scheme codes, ALL96 or ALL216", ""));
  for (const Token& t : tokens) {
    rec.tokens.push_back(t.text);
    if (t.text == "ALL96") {
      const auto schemes = appendix1_schemes();
      rec.schemes.insert(rec.schemes.end(), schemes.begin(), schemes.end());
    } else if (t.text == "ALL216") {
      const auto schemes = all_group_schemes();
      rec.schemes.insert(rec.schemes.end(), schemes.begin(), schemes.end());
    } else if (auto s = (t.text.size() == 3 || t.text.size() == 9) ? SchemeCode::parse(t.text)
                                                                   : std::nullopt) {
      rec.schemes.push_back(*s);
    } else {
      diags.add(card.error({t.first, t.last, "scheme code"},
                           "a three- or nine-letter scheme code, ALL96 or ALL216", t.text));
    }
  }
  return rec;
}

Direction direction_of(char c) {
  switch (c) {
    case 'N':
      return Direction::North;
    case 'S':
      return Direction::South;
    case 'E':
      return Direction::East;
    default:
      return Direction::West;
  }
}

LegRec decode_leg(const Card& card, Diagnostics& diags) {
  LegRec rec;
  rec.number = diags.take(read_integer(card, {11, 14, "leg number"}, Justify::Right, 1, 9999));
  rec.run = diags.take(read_integer(card, {15, 18, "run number"}, Justify::Right, 1, 9999));
  const auto date = diags.take(read_date(card, {19, 26, "date"}));
  const auto letter = diags.take(read_letter(card, {27, 27, "direction"}, "NSEW"));
  if (letter) rec.direction = direction_of(*letter);
  rec.leg.number = rec.number.value_or(0);
  rec.leg.run = rec.run.value_or(0);
  rec.leg.date = date.value_or(CivilDate{1970, 1, 1});
  rec.leg.direction = rec.direction.value_or(Direction::North);
  rec.leg.remark = card.trimmed_right({28, 80, "remark"});
  rec.leg.line = card.line();
  return rec;
}

ReadingRec decode_reading(const Card& card, ReadingKind kind, Diagnostics& diags) {
  ReadingRec rec;
  rec.ssn = diags.take(read_integer(card, kSsn, Justify::Right, 1, 9999));
  rec.clock = diags.take(read_clock(card, {15, 22, "time"}));
  check_blank(card, {23, 23, "unused"}, diags);
  const auto lat =
      signed_angle(card, {24, 34, "latitude"}, {35, 35, "latitude hemisphere"}, 2, 90, "NS", diags);
  const auto lon = signed_angle(card, {36, 47, "longitude"}, {48, 48, "longitude hemisphere"}, 3,
                                180, "EW", diags);
  const auto elev = diags.take(read_explicit(card, {49, 57, "elevation"}, true));
  Reading& r = rec.reading;
  r.kind = kind;
  r.ssn = rec.ssn.value_or(0);
  r.clock = rec.clock.value_or(0.0);
  r.latitude = lat.value_or(0.0);
  r.longitude = lon.value_or(0.0);
  r.elevation = elev ? elev->value : 0.0;
  rec.elevation_decimals = elev ? elev->decimals : 0;
  r.remark = card.trimmed_right({58, 80, "remark"});
  r.line = card.line();
  return rec;
}

RecordData decode(const Card& card, Diagnostics& diags) {
  const std::string_view code = card.code();
  if (code == "*AA*") return decode_title(card, diags);
  if (code == "*13*") return decode_datum(card, diags);
  if (code == "*OP*") return decode_options(card, diags);
  if (code == "*80*") return decode_station(card, diags);
  if (code == "*FX*") return decode_held(card, diags);
  if (code == "*AS*") return decode_scheme(card, diags);
  if (code == "*AL*") return decode_control(card, diags);
  if (code == "*PW*") return decode_weight(card, diags);
  if (code == "*ST*") return decode_study(card, diags);
  if (code == "*LG*") return decode_leg(card, diags);
  if (code == "*UP*") return decode_reading(card, ReadingKind::Update, diags);
  if (code == "*MK*") return decode_reading(card, ReadingKind::Mark, diags);
  return std::monostate{};
}

void count(const Record& r, Counts& counts) {
  const std::string code(r.card->code());
  if (!known_code(code)) return;
  ++counts.records[code];
  const int line = r.card->line();
  if (code == "*80*") ++counts.stations;
  if (code == "*LG*") ++counts.legs;
  if (code == "*AA*" && counts.first_title_line == 0) counts.first_title_line = line;
  if (code == "*AS*" && counts.first_scheme_line == 0) counts.first_scheme_line = line;
  if (code == "*AL*" && counts.first_control_line == 0) counts.first_control_line = line;
  if (const auto* control = std::get_if<ControlRec>(&r.data)) {
    for (int c = 0; c < kCategories; ++c) {
      const auto& f = control->fields[static_cast<std::size_t>(c)];
      if (f && f->kind == ControlField::Kind::New)
        ++counts.new_parameters[static_cast<std::size_t>(c)];
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Pass two: the rules that need context, and the Deck

/// Number of parameters an `*AS*` letter gives a category (thesis §4.3.1), counted from the
/// runs the reader built, so that a `*PW*` can be checked even when other errors stop the
/// allocation itself from being built.
int scheme_parameter_count(AllocationLetter letter, const Network& net) {
  std::set<CivilDate> days;
  std::set<std::pair<CivilDate, Direction>> direction_days;
  std::set<Direction> directions;
  for (const Run& run : net.runs) {
    days.insert(run.day);
    for (std::size_t leg : run.legs) {
      direction_days.insert({run.day, net.legs[leg].direction});
      directions.insert(net.legs[leg].direction);
    }
  }
  switch (letter) {
    case AllocationLetter::A:
      return static_cast<int>(net.legs.size());
    case AllocationLetter::B:
      return static_cast<int>(net.runs.size());
    case AllocationLetter::C:
      return static_cast<int>(direction_days.size());
    case AllocationLetter::D:
      return static_cast<int>(days.size());
    case AllocationLetter::E:
      return static_cast<int>(directions.size());
    case AllocationLetter::F:
      return net.legs.empty() ? 0 : 1;
    case AllocationLetter::Off:
      return 0;
  }
  return 0;
}

class DeckBuilder {
 public:
  DeckBuilder(const Counts& counts, Diagnostics& diags) : counts_(counts), diags_(diags) {
    deck_.record_counts = counts.records;
    deck_.network.stations.reserve(counts.stations);
    deck_.network.legs.reserve(counts.legs);
    if (counts.first_control_line != 0 &&
        (counts.first_scheme_line == 0 || counts.first_control_line < counts.first_scheme_line))
      deck_.allocation_source = AllocationSource::Controls;
    else if (counts.first_scheme_line != 0)
      deck_.allocation_source = AllocationSource::Scheme;
  }

  void add(const Record& r) {
    const Card& card = *r.card;
    if (records_seen_++ == 0 && card.code() != "*AA*" && counts_.first_title_line == 0)
      error(card, kCode, "an *AA* title record as the first record");
    std::visit([&](const auto& data) { on(card, data); }, r.data);
  }

  Deck finish();

 private:
  void on(const Card&, const std::monostate&) {}
  void on(const Card& card, const TitleRec& rec);
  void on(const Card& card, const DatumRec& rec);
  void on(const Card& card, const OptionRec& rec);
  void on(const Card& card, const StationRec& rec);
  void on(const Card& card, const HeldRec& rec);
  void on(const Card& card, const SchemeRec& rec);
  void on(const Card& card, const ControlRec& rec);
  void on(const Card& card, const WeightRec& rec);
  void on(const Card& card, const StudyRec& rec);
  void on(const Card& card, const LegRec& rec);
  void on(const Card& card, const ReadingRec& rec);

  void error(const Card& card, const Field& f, std::string expected) {
    diags_.add(card.error(f, std::move(expected)));
  }
  void error(const Card& card, const Field& f, std::string expected, std::string found) {
    diags_.add(card.error(f, std::move(expected), std::move(found)));
  }
  bool before_first_leg(const Card& card);
  bool between_legs(const Card& card);
  void close_leg();
  void check_control_field(const Card& card, int category, const ControlField& f, bool first);
  void check_scheme_weights();
  void check_held();
  void add_to_run(const Card& card, int number, Direction direction, std::size_t index);
  void check_control_weights();
  void take_reading_time(const Card& card, const ReadingRec& rec, Reading& reading);
  void take_reading_station(const Card& card, const ReadingRec& rec);

  const Counts& counts_;
  Diagnostics& diags_;
  Deck deck_;
  int records_seen_ = 0;
  int title_line_ = 0;
  int datum_line_ = 0;
  int scheme_line_ = 0;
  int first_leg_line_ = 0;
  std::map<int, int> station_lines_;         ///< SSN -> line of its `*80*`
  std::map<int, int> held_lines_;            ///< SSN -> line of its `*FX*`
  std::map<int, int> leg_lines_;             ///< leg number -> line of its `*LG*`
  std::map<std::string, int> option_lines_;  ///< key -> line that set it
  std::vector<Station> new_points_;          ///< in order of first appearance
  std::set<int> new_ssns_;
  std::vector<std::pair<const Card*, ParameterWeight>> scheme_weights_;
  std::array<int, kCategories> allocated_{};  ///< parameters the `*AL*` records created so far

  // The leg block being read.
  bool leg_open_ = false;
  const Card* leg_card_ = nullptr;
  const Card* closing_update_ = nullptr;  ///< an `*UP*` after the first reading
  std::optional<double> last_clock_;      ///< clock and time of the last well-timed reading
  double last_time_ = 0.0;
  int last_clock_line_ = 0;
};

bool DeckBuilder::before_first_leg(const Card& card) {
  if (first_leg_line_ == 0) return true;
  error(card, kCode,
        fmt::format("{} before the first *LG* (line {})", card.code(), first_leg_line_));
  return false;
}

/// `*AL*` and `*PW*` may stand between leg blocks: they close the leg being read, but not one
/// whose `*LG*` has no reading yet.
bool DeckBuilder::between_legs(const Card& card) {
  if (!leg_open_) return true;
  if (deck_.network.legs.back().readings.empty()) {
    error(card, kCode,
          fmt::format("{} between leg blocks, not between the *LG* on line {} and its readings",
                      card.code(), leg_card_->line()));
    return false;
  }
  close_leg();
  return true;
}

void DeckBuilder::close_leg() {
  if (!leg_open_) return;
  leg_open_ = false;
  const Leg& leg = deck_.network.legs.back();
  if (leg.readings.size() < 2) {
    error(*leg_card_, {11, 14, "leg number"}, "a leg of at least two readings (*UP* then *MK* ...)",
          fmt::format("leg {} with {} reading{}", leg.number, leg.readings.size(),
                      leg.readings.size() == 1 ? "" : "s"));
  }
}

void DeckBuilder::on(const Card& card, const TitleRec& rec) {
  if (title_line_ != 0) {
    error(card, kCode,
          fmt::format("exactly one *AA* record (the first is on line {})", title_line_));
    return;
  }
  title_line_ = card.line();
  if (records_seen_ != 1) error(card, kCode, "the *AA* title record as the first record");
  deck_.title = rec.title;
}

void DeckBuilder::on(const Card& card, const DatumRec& rec) {
  if (!before_first_leg(card)) return;
  if (datum_line_ != 0) {
    error(card, kCode,
          fmt::format("at most one *13* record (the first is on line {})", datum_line_));
    return;
  }
  datum_line_ = card.line();
  if (rec.ellipsoid) {
    deck_.ellipsoid = *rec.ellipsoid;
    deck_.ellipsoid_from_deck = true;
  }
}

// A key given twice is an error that names both lines: with cards shuffled or merged from
// two jobs, silently letting the later one win would hide a conflict the user must resolve.
void DeckBuilder::on(const Card& card, const OptionRec& rec) {
  if (!before_first_leg(card)) return;
  deck_.option_cards.push_back(rec.tokens);
  for (const OptionSetting& s : rec.settings) {
    const auto [it, inserted] = option_lines_.emplace(s.key, card.line());
    if (!inserted) {
      error(card, {s.token.first, s.token.last, "option"},
            fmt::format("each option at most once ({} is set on line {})", s.key, it->second),
            s.token.text);
      continue;
    }
    set_option(deck_.options, s.key, s.value);
    deck_.options.explicit_keys.insert(s.key);
  }
}

void DeckBuilder::on(const Card& card, const StationRec& rec) {
  if (!before_first_leg(card) || !rec.station) return;
  const auto [it, inserted] = station_lines_.emplace(rec.station->ssn, card.line());
  if (!inserted) {
    error(
        card, kSsn,
        fmt::format("an SSN not used before (SSN {} is on line {})", rec.station->ssn, it->second));
    return;
  }
  deck_.network.stations.push_back(*rec.station);
}

void DeckBuilder::on(const Card& card, const HeldRec& rec) {
  if (!before_first_leg(card) || !rec.held) return;
  const auto [it, inserted] = held_lines_.emplace(rec.held->ssn, card.line());
  if (!inserted) {
    error(card, kSsn,
          fmt::format("one *FX* record per station (SSN {} is held on line {})", rec.held->ssn,
                      it->second));
    return;
  }
  deck_.network.held.push_back(*rec.held);
}

void DeckBuilder::on(const Card& card, const SchemeRec& rec) {
  if (!before_first_leg(card)) return;
  if (scheme_line_ != 0) {
    error(card, kCode,
          fmt::format("at most one *AS* record (the first is on line {})", scheme_line_));
    return;
  }
  scheme_line_ = card.line();
  if (deck_.allocation_source == AllocationSource::Controls) {
    error(card, kCode,
          fmt::format("*AS* or *AL* records, not both (*AL* on line {})",
                      counts_.first_control_line));
    return;
  }
  if (rec.scheme) deck_.scheme = *rec.scheme;
  deck_.scheme_text = rec.text;
}

void DeckBuilder::check_control_field(const Card& card, int category, const ControlField& f,
                                      bool first) {
  const auto c = static_cast<std::size_t>(category);
  const Field where{11 + 5 * category, 15 + 5 * category, kControlFieldNames[c]};
  switch (f.kind) {
    case ControlField::Kind::NoChange:
      if (first)
        error(card, where,
              fmt::format("NEW or OFF in the first *AL* record ({} never allocated)",
                          category_name(category)));
      break;
    case ControlField::Kind::New:
      ++allocated_[c];
      break;
    case ControlField::Kind::Reuse:
      if (f.reuse > allocated_[c]) {
        error(card, where,
              allocated_[c] == 0 ? fmt::format("NEW or OFF (no {} parameter allocated yet)",
                                               category_name(category))
                                 : fmt::format("a {} parameter allocated earlier, 1-{}",
                                               category_name(category), allocated_[c]),
              card.trimmed(where));
      }
      break;
    case ControlField::Kind::Off:
      break;
  }
}

void DeckBuilder::on(const Card& card, const ControlRec& rec) {
  if (deck_.allocation_source != AllocationSource::Controls) {
    if (card.line() == counts_.first_control_line)
      error(card, kCode,
            fmt::format("*AS* or *AL* records, not both (*AS* on line {})",
                        counts_.first_scheme_line));
    return;
  }
  if (!between_legs(card)) return;
  const bool first = deck_.controls.empty();
  if (first && !deck_.network.legs.empty())
    error(card, kCode,
          fmt::format("the first *AL* record before the first *LG* (line {})", first_leg_line_));
  AllocationControl control;
  for (int c = 0; c < kCategories; ++c) {
    const auto& f = rec.fields[static_cast<std::size_t>(c)];
    if (!f) continue;
    check_control_field(card, c, *f, first);
    control.fields[static_cast<std::size_t>(c)] = *f;
  }
  control.before_leg = deck_.network.legs.size();
  control.line = card.line();
  deck_.controls.push_back(control);
}

void DeckBuilder::on(const Card& card, const WeightRec& rec) {
  const bool controls = deck_.allocation_source == AllocationSource::Controls;
  if (controls ? !between_legs(card) : !before_first_leg(card)) return;
  if (!rec.weight) return;
  ParameterWeight w = *rec.weight;
  w.before_leg = deck_.network.legs.size();
  if (!controls) {
    scheme_weights_.emplace_back(&card, w);  // the scheme's numbers are known at the end
  } else {
    const int have = allocated_[static_cast<std::size_t>(w.category)];
    if (have == 0) {
      error(card, {11, 11, "category"},
            fmt::format("a category with a parameter allocated by an earlier *AL* (no {} yet)",
                        category_name(w.category)));
    } else if (w.number && *w.number > have) {
      error(card, {12, 16, "parameter number"},
            fmt::format("a {} parameter allocated by an earlier *AL*, 1-{}",
                        category_name(w.category), have),
            card.trimmed({12, 16, ""}));
    }
  }
  deck_.weights.push_back(w);
}

void DeckBuilder::on(const Card& card, const StudyRec& rec) {
  if (!before_first_leg(card)) return;
  deck_.study_cards.push_back(rec.tokens);
  for (const SchemeCode& s : rec.schemes)
    if (std::find(deck_.study.begin(), deck_.study.end(), s) == deck_.study.end())
      deck_.study.push_back(s);
}

void DeckBuilder::on(const Card& card, const LegRec& rec) {
  close_leg();
  if (first_leg_line_ == 0) first_leg_line_ = card.line();
  if (rec.number) {
    const auto [it, inserted] = leg_lines_.emplace(*rec.number, card.line());
    if (!inserted)
      error(card, {11, 14, "leg number"},
            fmt::format("a leg number not used before (leg {} is on line {})", *rec.number,
                        it->second));
  }
  Network& net = deck_.network;
  const std::size_t index = net.legs.size();
  net.legs.push_back(rec.leg);
  leg_open_ = true;
  leg_card_ = &card;
  closing_update_ = nullptr;
  last_clock_.reset();
  if (rec.run && rec.direction) add_to_run(card, *rec.run, *rec.direction, index);
}

/// The legs of one run share one travel axis (deck-format.md, `*AS*`); its day is the date of
/// its first leg, so that every run lies within one day (§4.3.1, schemes C and D).
void DeckBuilder::add_to_run(const Card& card, int number, Direction direction, std::size_t index) {
  Network& net = deck_.network;
  const bool ns = north_south(direction);
  const auto run = net.find_run(number);
  if (!run) {
    net.runs.push_back(Run{number, {index}, net.legs[index].date, ns});
    return;
  }
  Run& r = net.runs[*run];
  if (r.north_south != ns) {
    const Leg& first = net.legs[r.legs.front()];
    error(card, {27, 27, "direction"},
          fmt::format("{} like the other legs of run {} (leg {} on line {} goes {})",
                      r.north_south ? "N or S" : "E or W", r.number, first.number, first.line,
                      direction_letter(first.direction)));
  }
  r.legs.push_back(index);
}

std::string clock_text(double clock) {
  const auto cs = static_cast<long>(clock * 100.0 + 0.5);
  return fmt::format("{:02}:{:02}:{:02}.{:02}", cs / 360000, cs / 6000 % 60, cs / 100 % 60,
                     cs % 100);
}

/// Reading::time from the clock, with the midnight rule: an earlier clock is the next day only
/// if the interval is then shorter than 6 hours.
void DeckBuilder::take_reading_time(const Card& card, const ReadingRec& rec, Reading& reading) {
  if (!rec.clock) {
    reading.time = last_time_;
    return;
  }
  if (!last_clock_) {
    reading.time = deck_.network.legs.back().readings.empty() ? 0.0 : last_time_;
  } else {
    double dt = *rec.clock - *last_clock_;
    if (dt < 0.0 && dt + kDay < kMidnightWindow) dt += kDay;
    if (dt <= 0.0) {
      error(card, {15, 22, "time"},
            fmt::format("a time later than {} on line {} (an earlier time is the next day only "
                        "if the interval is shorter than 6 hours)",
                        clock_text(*last_clock_), last_clock_line_));
      reading.time = last_time_;
      return;
    }
    reading.time = last_time_ + dt;
  }
  last_clock_ = rec.clock;
  last_time_ = reading.time;
  last_clock_line_ = card.line();
}

/// An `*UP*` is made at a point of known coordinates; an `*MK*` at a station without an `*80*`
/// record makes it a new point, positioned from this first reading.
void DeckBuilder::take_reading_station(const Card& card, const ReadingRec& rec) {
  if (!rec.ssn || station_lines_.count(*rec.ssn) != 0) return;
  if (rec.reading.kind == ReadingKind::Update) {
    error(card, kSsn, "the SSN of a station with an *80* record (an *UP* is at a known point)");
    return;
  }
  if (!new_ssns_.insert(*rec.ssn).second) return;  // positioned by an earlier reading
  Station s;
  s.ssn = *rec.ssn;
  s.latitude = rec.reading.latitude;
  s.longitude = rec.reading.longitude;
  s.elevation = rec.reading.elevation;
  s.elevation_decimals = rec.elevation_decimals;
  s.known = false;
  s.line = card.line();
  new_points_.push_back(s);
}

void DeckBuilder::on(const Card& card, const ReadingRec& rec) {
  if (!leg_open_) {
    error(card, kCode, "a *LG* record before the readings of a leg");
    return;
  }
  Leg& leg = deck_.network.legs.back();
  if (leg.readings.empty() && rec.reading.kind == ReadingKind::Mark)
    error(card, kCode, "a leg starting with *UP*");
  if (closing_update_ != nullptr) {
    error(*closing_update_, kCode,
          "*UP* only first or last in a leg (start a new leg at an update)",
          fmt::format("*UP* followed by {} on line {}", card.code(), card.line()));
    closing_update_ = nullptr;
  }
  if (rec.reading.kind == ReadingKind::Update && !leg.readings.empty()) closing_update_ = &card;
  take_reading_station(card, rec);
  Reading reading = rec.reading;
  take_reading_time(card, rec, reading);
  leg.readings.push_back(reading);
}

void DeckBuilder::check_held() {
  for (const HeldStation& h : deck_.network.held) {
    if (station_lines_.count(h.ssn) != 0) continue;
    diags_.add({h.line, kSsn.first, kSsn.last, "*FX*", std::string(kSsn.name),
                "the SSN of a station with an *80* record", std::to_string(h.ssn)});
  }
}

/// With `*AS*` (or the default AAA) a `*PW*` names a parameter of the scheme, numbered in the
/// order of the legs; the count is known once every leg has been read.
void DeckBuilder::check_scheme_weights() {
  for (const auto& [card, w] : scheme_weights_) {
    const AllocationLetter letter = deck_.scheme.letters[static_cast<std::size_t>(w.category)];
    const int have = scheme_parameter_count(letter, deck_.network);
    const std::string code = deck_.allocation_source == AllocationSource::Scheme
                                 ? deck_.scheme_text
                                 : std::string("AAA");
    if (have == 0) {
      error(*card, {11, 11, "category"},
            fmt::format("a category the scheme {} allocates ({} is off)", code,
                        category_name(w.category)));
    } else if (w.number && *w.number > have) {
      error(*card, {12, 16, "parameter number"},
            fmt::format("a {} parameter of scheme {}, 1-{}", category_name(w.category), code, have),
            card->trimmed({12, 16, ""}));
    }
  }
}

/// A parameter that an `*AL*` after the last leg starts acts on no leg and is not part of the
/// model (allocate()), so a `*PW*` that names it names nothing.
void DeckBuilder::check_control_weights() {
  for (const ParameterWeight& w : deck_.weights) {
    const int have = deck_.allocation.count(w.category);
    if (have > 0 && (!w.number || *w.number <= have)) continue;
    diags_.add(
        {w.line, w.number ? 12 : 11, w.number ? 16 : 11, "*PW*",
         w.number ? "parameter number" : "category",
         fmt::format("a {} parameter used by some leg (1-{})", category_name(w.category), have),
         w.number ? std::to_string(*w.number) : std::string()});
  }
}

Deck DeckBuilder::finish() {
  close_leg();
  if (deck_.network.legs.empty())
    diags_.add({0, 0, 0, "", "", "at least one *LG* leg block", "no legs"});
  check_held();
  auto& stations = deck_.network.stations;
  stations.insert(stations.end(), new_points_.begin(), new_points_.end());
  if (deck_.allocation_source == AllocationSource::Default)
    deck_.scheme.letters.fill(AllocationLetter::A);
  check_scheme_weights();
  if (!diags_.empty()) return std::move(deck_);
  if (deck_.allocation_source == AllocationSource::Controls) {
    // Pass one counted the parameters to set aside; pass two must have created as many.
    if (allocated_ != counts_.new_parameters)
      throw std::logic_error("deck reader: *AL* parameter counts of the two passes differ");
    deck_.allocation = allocate(deck_.controls, deck_.network.legs.size());
    check_control_weights();
  } else {
    deck_.allocation = allocate(deck_.scheme, deck_.network);
  }
  return std::move(deck_);
}

}  // namespace

Deck read_deck(std::istream& in) {
  Diagnostics diags;
  const std::vector<Card> cards = read_cards(in, diags);
  if (cards.empty() && diags.empty()) {
    diags.add({0, 0, 0, "", "", "a deck of 80-column cards beginning with *AA*", "no cards"});
    throw DeckError(diags.sorted());
  }
  // Pass one: every card, field by field, and the counts.
  std::vector<Record> records;
  records.reserve(cards.size());
  Counts counts;
  for (const Card& card : cards) {
    records.push_back({&card, decode(card, diags)});
    count(records.back(), counts);
  }
  // Pass two: context, and the Deck.
  DeckBuilder builder(counts, diags);
  for (const Record& r : records) builder.add(r);
  Deck deck = builder.finish();
  if (!diags.empty()) throw DeckError(diags.sorted());
  return deck;
}

Deck read_deck(std::string_view text) {
  std::istringstream in{std::string(text)};
  return read_deck(in);
}

}  // namespace inertc
