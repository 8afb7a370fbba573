// Pass one of the deck reader (thesis §4.1; ../shared/deck-format.md): lines to cards, every
// field of every card decoded and checked, and the counts INERTC's preliminary pass made.

#include "inertc/deck_records.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <set>

namespace inertc {

namespace {

// ---------------------------------------------------------------------------------------------
// Fields of the contract

constexpr Field kSequence{1, 6, "sequence number"};

constexpr std::array<std::string_view, 12> kRecordCodes{
    "*AA*", "*13*", "*OP*", "*80*", "*FX*", "*AS*", "*AL*", "*PW*", "*ST*", "*LG*", "*UP*", "*MK*"};

}  // namespace

bool known_record_code(std::string_view code) {
  return std::find(kRecordCodes.begin(), kRecordCodes.end(), code) != kRecordCodes.end();
}

namespace {

// ---------------------------------------------------------------------------------------------
// Lines to cards

std::string code_if_known(const std::string& line) {
  if (line.size() < 10) return {};
  const std::string code = line.substr(6, 4);
  return known_record_code(code) ? code : std::string();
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
  if (!known_record_code(card.code())) {
    DeckDiagnostic d = card.error(kCodeField,
                                  "a record code *AA* *13* *OP* *80* *FX* *AS* *AL* "
                                  "*PW* *ST* *LG* *UP* *MK*");
    d.record.clear();
    diags.add(std::move(d));
  }
}

}  // namespace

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

namespace {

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
    // METIS and AUTO extend the contract's list (Debian's CHOLMOD is built with METIS).
    for (OrderingMethod m :
         {OrderingMethod::Banker, OrderingMethod::ReverseCuthillMcKee, OrderingMethod::Amd,
          OrderingMethod::Natural, OrderingMethod::Metis, OrderingMethod::Auto}) {
      if (value == to_string(m)) {
        o.ordering = m;
        return std::nullopt;
      }
    }
    return "ORDER=AUTO, BANKER, RCM, AMD, NATURAL or METIS";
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

}  // namespace

/// Sets one option (a key of option_keys()) from its card spelling; returns what was expected
/// if the value is bad.
std::optional<std::string> set_option(Options& o, std::string_view key, std::string_view value) {
  const bool word = key == "ORDER" || key == "MODEL" || key == "T0" || key == "PRINT";
  return word ? set_word_option(o, key, value) : set_number_option(o, key, value);
}

namespace {

// ---------------------------------------------------------------------------------------------
// Pass one: the records, decoded and checked field by field

void check_blank(const Card& card, const Field& f, Diagnostics& diags) {
  if (auto d = require_blank(card, f)) diags.add(std::move(*d));
}

TitleRecord decode_title(const Card& card, Diagnostics&) {
  return {card.trimmed_right({11, 80, "title"})};
}

DatumRecord decode_datum(const Card& card, Diagnostics& diags) {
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

OptionRecord decode_options(const Card& card, Diagnostics& diags) {
  OptionRecord rec;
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

StationRecord decode_station(const Card& card, Diagnostics& diags) {
  const auto ssn = diags.take(read_integer(card, kSsnField, Justify::Right, 1, 9999));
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

HeldRecord decode_held(const Card& card, Diagnostics& diags) {
  const auto ssn = diags.take(read_integer(card, kSsnField, Justify::Right, 1, 9999));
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

SchemeRecord decode_scheme(const Card& card, Diagnostics& diags) {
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

ControlRecord decode_control(const Card& card, Diagnostics& diags) {
  ControlRecord rec;
  for (int c = 0; c < kCategories; ++c) {
    const Field f = control_field(c);
    rec.fields[static_cast<std::size_t>(c)] = decode_control_field(card, f, diags);
  }
  check_blank(card, {56, 80, "unused"}, diags);
  return rec;
}

WeightRecord decode_weight(const Card& card, Diagnostics& diags) {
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

StudyRecord decode_study(const Card& card, Diagnostics& diags) {
  StudyRecord rec;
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

LegRecord decode_leg(const Card& card, Diagnostics& diags) {
  LegRecord rec;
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

ReadingRecord decode_reading(const Card& card, ReadingKind kind, Diagnostics& diags) {
  ReadingRecord rec;
  rec.ssn = diags.take(read_integer(card, kSsnField, Justify::Right, 1, 9999));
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

}  // namespace

RecordData decode_card(const Card& card, Diagnostics& diags) {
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

void count_record(const DeckRecord& r, DeckCounts& counts) {
  const std::string code(r.card->code());
  if (!known_record_code(code)) return;
  ++counts.records[code];
  const int line = r.card->line();
  if (code == "*80*") ++counts.stations;
  if (code == "*LG*") ++counts.legs;
  if (code == "*AA*" && counts.first_title_line == 0) counts.first_title_line = line;
  if (code == "*AS*" && counts.first_scheme_line == 0) counts.first_scheme_line = line;
  if (code == "*AL*" && counts.first_control_line == 0) counts.first_control_line = line;
  if (const auto* control = std::get_if<ControlRecord>(&r.data)) {
    for (int c = 0; c < kCategories; ++c) {
      const auto& f = control->fields[static_cast<std::size_t>(c)];
      if (f && f->kind == ControlField::Kind::New)
        ++counts.new_parameters[static_cast<std::size_t>(c)];
    }
  }
}

namespace {}  // namespace

Field control_field(int category) {
  static constexpr std::array<std::string_view, kCategories> kNames{"S1", "S2", "S3", "S4", "S5",
                                                                    "S6", "S7", "S8", "S9"};
  return {11 + 5 * category, 15 + 5 * category, kNames[static_cast<std::size_t>(category)]};
}

}  // namespace inertc
