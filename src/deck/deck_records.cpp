// Pass one of the deck reader (thesis §4.1; data/DECK-FORMAT.md): lines to cards, every field of
// every card decoded and checked, and the counts INERTC's preliminary pass made. The fields
// are those of card_layout.hpp.

#include "inertc/deck/deck_records.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <set>

#include "inertc/deck/option_ranges.hpp"

namespace inertc {

namespace {

constexpr std::string_view kUtf8ByteOrderMark = "\xEF\xBB\xBF";

}  // namespace

bool known_record_code(std::string_view code) {
  return record_layout(code) != nullptr;
}

namespace {

// ---------------------------------------------------------------------------------------------
// Lines to cards

std::string code_if_known(const std::string& line) {
  if (line.size() < static_cast<std::size_t>(layout::kCode.last)) return {};
  const std::string code = line.substr(static_cast<std::size_t>(layout::kCode.first - 1),
                                       static_cast<std::size_t>(layout::kCode.width()));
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

/// A byte as it can be shown in a message: `\x1B (ESC)`, `\x00 (NUL)`, `\x7F (DEL)`.
std::string control_name(unsigned char c) {
  static constexpr std::array<std::string_view, 32> kNames{
      "NUL", "SOH", "STX", "ETX", "EOT", "ENQ", "ACK", "BEL", "BS",  "TAB", "LF",
      "VT",  "FF",  "CR",  "SO",  "SI",  "DLE", "DC1", "DC2", "DC3", "DC4", "NAK",
      "SYN", "ETB", "CAN", "EM",  "SUB", "ESC", "FS",  "GS",  "RS",  "US"};
  return fmt::format("\\x{:02X} ({})", c, c < 32 ? kNames[c] : std::string_view("DEL"));
}

/// Cards are ASCII (data/DECK-FORMAT.md): one byte, one column. A non-ASCII character (a
/// UTF-8 letter in a name, say) would shift every later field by its extra bytes, so it is
/// reported at the column it appears in, as the user counts columns (one per character), and
/// replaced by one `?` so that the rest of the card is still read in the right columns. A
/// control character is reported and read as a blank. One error of each kind per line.
void check_characters(std::string& line, int number, Diagnostics& diags) {
  const auto outside = [](unsigned char c) { return c < 0x20 || c >= 0x7F; };
  if (std::none_of(line.begin(), line.end(),
                   [&](char c) { return outside(static_cast<unsigned char>(c)); }))
    return;
  std::string cleaned;
  cleaned.reserve(line.size());
  bool control_reported = false;
  bool non_ascii_reported = false;
  std::vector<DeckDiagnostic> found;
  for (std::size_t i = 0; i < line.size();) {
    const auto c = static_cast<unsigned char>(line[i]);
    const int column = static_cast<int>(cleaned.size()) + 1;
    if (!outside(c)) {
      cleaned += line[i++];
    } else if (c < 0x80) {
      if (!control_reported)
        found.push_back({number, column, column, "", "control character",
                         "printable ASCII characters (a control character has no column of "
                         "its own)",
                         control_name(c)});
      control_reported = true;
      cleaned += ' ';
      ++i;
    } else {
      // One character: a UTF-8 lead byte and its continuation bytes (or one stray byte).
      std::size_t end = i + 1;
      if (c >= 0xC0)
        while (end < line.size() && end - i < 4 &&
               (static_cast<unsigned char>(line[end]) & 0xC0) == 0x80)
          ++end;
      // The message escapes the bytes (quote_input): "\xC3\xA9".
      if (!non_ascii_reported)
        found.push_back({number, column, column, "", "non-ASCII character",
                         "ASCII characters only (cards are 80 ASCII columns)",
                         line.substr(i, end - i)});
      non_ascii_reported = true;
      cleaned += '?';
      i = end;
    }
  }
  line = std::move(cleaned);
  for (auto& d : found) {
    d.record = code_if_known(line);
    diags.add(std::move(d));
  }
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
  const std::string_view seq = card.text(layout::kSequence);
  const auto first = seq.find_first_not_of(' ');
  const bool seq_ok = first == std::string_view::npos ||
                      std::all_of(seq.begin() + static_cast<long>(first), seq.end(),
                                  [](char c) { return c >= '0' && c <= '9'; });
  if (!seq_ok) diags.add(card.error(layout::kSequence, "blank or digits, right-justified"));
  if (!known_record_code(card.code())) {
    std::string codes = "a record code";
    for (const RecordLayout& r : kRecordLayouts) codes += fmt::format(" {}", r.code);
    DeckDiagnostic d = card.error(layout::kCode, codes);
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
    if (number == 1 && line.starts_with(kUtf8ByteOrderMark)) {
      // Some editors put one before the first card; say so, then read the deck without it.
      diags.add({1, 1, 1, "", "UTF-8 byte-order mark",
                 "ASCII cards (save the deck without a byte-order mark)",
                 std::string(kUtf8ByteOrderMark)});
      line.erase(0, kUtf8ByteOrderMark.size());
    }
    if (!line.empty() && line.back() == '\r') line.pop_back();  // a deck saved with CR LF
    if (line.find_first_not_of(' ') == std::string::npos || line.front() == '#') continue;
    check_tabs(line, number, diags);
    check_characters(line, number, diags);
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

std::optional<std::set<PrintSection>> parse_print(std::string_view value) {
  std::set<PrintSection> sections;
  if (value == "NONE") return sections;  // every optional section off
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
  if (key == "ALPHA") return read_option_in_range(key, value, kSignificanceRange, o.alpha);
  // The w-test's level: beyond 0.5 it would reject most clean readings, below 1e-9 no blunder
  // of a sensible size would be found.
  if (key == "ALPHA0") return read_option_in_range(key, value, kSignificanceRange, o.alpha0);
  if (key == "BETA0") return read_option_in_range(key, value, kPowerRange, o.beta0);
  if (key == "ALPHAF") return read_option_in_range(key, value, kSignificanceRange, o.alpha_family);
  if (key == "SIMULATIONS") {
    const auto v = parse_number(value);
    const bool digits = !value.empty() && std::all_of(value.begin(), value.end(),
                                                      [](char c) { return c >= '0' && c <= '9'; });
    if (!digits || !v || *v < 100.0 || *v > 1e6) return "SIMULATIONS=an integer 100-1000000";
    o.simulations = static_cast<int>(*v);
    return std::nullopt;
  }
  if (key == "SNOOPMAX") {
    if (value == "AUTO") {
      o.max_suspects = 0;
      return std::nullopt;
    }
    const auto v = parse_number(value);
    const bool digits = !value.empty() && std::all_of(value.begin(), value.end(),
                                                      [](char c) { return c >= '0' && c <= '9'; });
    if (!digits || !v || *v < 1.0 || *v > 1e6) return "SNOOPMAX=AUTO or an integer 1-1000000";
    o.max_suspects = static_cast<int>(*v);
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
  if (key == "VARIANCE") return read_option_in_range(key, value, kVarianceRange, o.variance);
  if (key == "CONVERGE") return read_option_in_range(key, value, kConvergeRange, o.converge);
  if (key == "FARREADING") return read_option_in_range(key, value, kFarReadingRange, o.far_reading);
  if (key == "CONFIDENCE") return read_option_in_range(key, value, kConfidenceRange, o.confidence);
  double& target = key == "SDLAT" ? o.sd_latitude : key == "SDLON" ? o.sd_longitude : o.sd_height;
  return read_option_in_range(key, value, kCoordinateDifferenceSdRange, target);
}

/// The options that take a word or a list of words.
std::optional<std::string> set_word_option(Options& o, std::string_view key,
                                           std::string_view value) {
  if (key == "ORDER") {
    // METIS and AUTO extend the contract's list (Debian's CHOLMOD is built with METIS).
    const auto method = ordering_method_named(value);
    if (!method) return "ORDER=AUTO, BANKER, RCM, AMD, NATURAL or METIS";
    o.ordering = *method;
    return std::nullopt;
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
  if (key == "SNOOP") {
    const auto mode = snoop_mode_named(value);
    if (!mode) return "SNOOP=REPORT, REMOVE or OFF";
    o.snoop = *mode;
    return std::nullopt;
  }
  if (key == "SNOOPLEVEL") {
    const auto level = snoop_level_named(value);
    if (!level) return "SNOOPLEVEL=FAMILY, READING or SIMULATED";
    o.snoop_level = *level;
    return std::nullopt;
  }
  if (key == "ESTIMATOR") {
    const auto estimator = estimator_named(value);
    if (!estimator) return "ESTIMATOR=LSQ, HUBER or DANISH";
    o.estimator = *estimator;
    return std::nullopt;
  }
  if (key == "EXTERNAL") {
    const auto method = external_method_named(value);
    if (!method) return "EXTERNAL=AUTO, EXACT or BOUND";
    o.external = *method;
    return std::nullopt;
  }
  if (key == "NUMBERS") {
    if (value != "STANDARD" && value != "WIDE") return "NUMBERS=STANDARD or WIDE";
    o.numbering = value == "WIDE" ? Numbering::Wide : Numbering::Standard;
    return std::nullopt;
  }
  if (key == "VCE") {
    const auto grouping = variance_grouping_named(value);
    if (!grouping) return "VCE=OFF, COMPONENT, DIRECTION, DAY or RUN";
    o.vce = *grouping;
    return std::nullopt;
  }
  if (key == "ELLIPSES") {
    const auto variance = ellipse_variance_named(value);
    if (!variance) return "ELLIPSES=APRIORI or APOSTERIORI";
    o.ellipses = *variance;
    return std::nullopt;
  }
  const auto sections = parse_print(value);
  if (!sections) return "PRINT=NONE or a comma list of RESIDUALS, CORRELATIONS, ACCURACY, ECHO";
  o.print = *sections;
  return std::nullopt;
}

}  // namespace

/// Sets one option (a key of option_keys()) from its card spelling; returns what was expected
/// if the value is bad.
std::optional<std::string> set_option(Options& o, std::string_view key, std::string_view value) {
  const bool word = key == "ORDER" || key == "MODEL" || key == "T0" || key == "PRINT" ||
                    key == "SNOOP" || key == "SNOOPLEVEL" || key == "EXTERNAL" || key == "VCE" ||
                    key == "NUMBERS" || key == "ESTIMATOR" || key == "ELLIPSES";
  return word ? set_word_option(o, key, value) : set_number_option(o, key, value);
}

namespace {

// ---------------------------------------------------------------------------------------------
// Pass one: the records, decoded and checked field by field

void check_blank(const Card& card, const Field& f, Diagnostics& diags) {
  if (auto d = require_blank(card, f)) diags.add(std::move(*d));
}

TitleRecord decode_title(const Card& card, Diagnostics&) {
  return {card.trimmed_right(layout::title::kTitle)};
}

DatumRecord decode_datum(const Card& card, Diagnostics& diags) {
  const Field& name = layout::datum::kName;
  const Field& a_field = layout::datum::kSemiMajorAxis;
  const Field& f_field = layout::datum::kInverseFlattening;
  check_blank(card, layout::datum::kUnused, diags);
  const auto a_mm =
      diags.take(read_long(card, a_field, Justify::Right, 1, largest_number(a_field)));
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
  for (const Token& token : card.tokens(layout::options::kOptions)) {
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
      // The list is option_keys() itself, so that a new option cannot be left out of it.
      std::string expected = "an option key ";
      for (std::size_t k = 0; k < keys.size(); ++k)
        expected += (k == 0 ? "" : k + 1 == keys.size() ? " or " : ", ") + keys[k];
      diags.add(card.error(where, expected, token.text));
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

/// A station number (SSN) in its field.
std::optional<int> read_ssn(const Card& card, const Field& f, Diagnostics& diags) {
  return diags.take(read_integer(card, f, Justify::Right, 1, static_cast<int>(largest_number(f))));
}

/// An NGS number with implied decimals: digits right-justified in the field, blanks on the
/// left, a '-' just left of the first digit when negative (Blue Book Volume I).
std::optional<double> read_implied(const Card& card, const Field& f, int decimals,
                                   std::string_view shape, Diagnostics& diags) {
  const std::string_view raw = card.text(f);
  const std::string core = card.trimmed(f);
  std::string_view digits = core;
  const bool negative = !digits.empty() && digits.front() == '-';
  if (negative) digits.remove_prefix(1);
  const bool ok =
      !digits.empty() && raw.back() != ' ' &&
      std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; });
  if (!ok) {
    diags.add(card.error(
        f,
        fmt::format("{} right-justified, {} implied decimals, '-' before the first digit if "
                    "negative",
                    shape, decimals),
        std::string(raw)));
    return std::nullopt;
  }
  double value = static_cast<double>(std::stoll(std::string(digits)));
  for (int k = 0; k < decimals; ++k) value /= 10.0;
  return negative ? -value : value;
}

/// The three layouts of the `*80*` elevation (card_layout.hpp): a decimal point anywhere in
/// 70-76 is inertc's; 70-76 blank is NGS's current layout (the height comes on `*86*`); else
/// the 1987 layout, `EEEEee` in 70-75 and a code in 76.
template <typename f>
void decode_station_elevation(const Card& card, Station& s, Diagnostics& diags) {
  if (card.blank(f::kElevation)) {
    s.elevation_source = Station::ElevationSource::NgsCurrent;
    return;
  }
  if (card.text(f::kElevation).find('.') != std::string_view::npos) {
    if (const auto elev = diags.take(read_explicit(card, f::kElevation, true))) {
      s.elevation = elev->value;
      s.elevation_decimals = elev->decimals;
    }
    return;
  }
  s.elevation_source = Station::ElevationSource::Ngs1987;
  const char code = card.text(f::kElevationCode1987).front();
  if (code >= '0' && code <= '9') {
    // A digit in 76: an inertc elevation without its decimal point, not an NGS code.
    diags.add(card.error(f::kElevation,
                         "an elevation with a decimal point in 70-76 (inertc), EEEEee in 70-75 "
                         "and a letter code or blank in 76 (NGS 1987), or blank (NGS, *86*)",
                         card.trimmed(f::kElevation)));
    return;
  }
  if (const auto elev = read_implied(card, f::kElevation1987, 2, "EEEEee", diags)) {
    s.elevation = *elev;
    s.elevation_decimals = 2;
  }
}

template <typename f>
StationRecord decode_station(const Card& card, Diagnostics& diags) {
  const auto ssn = read_ssn(card, f::kSsn, diags);
  const auto lat = signed_angle(card, f::kLatitude, f::kLatitudeHemisphere, 2, 90, "NS", diags);
  const auto lon = signed_angle(card, f::kLongitude, f::kLongitudeHemisphere, 3, 180, "EW", diags);
  Station s;
  decode_station_elevation<f>(card, s, diags);
  if (!ssn) return {};
  s.ssn = *ssn;
  s.name = card.trimmed_right(f::kName);
  s.latitude = lat.value_or(0.0);
  s.longitude = lon.value_or(0.0);
  s.state_code = card.trimmed(f::kStateCode);
  s.order_type = card.trimmed(f::kOrderType);
  s.line = card.line();
  s.sequence = card.trimmed(layout::kSequence);
  return {s};
}

std::optional<double> read_sd(const Card& card, const Field& f, Diagnostics& diags) {
  if (card.blank(f)) return std::nullopt;
  const auto v = diags.take(read_explicit(card, f, false));
  if (v && !kHeldStationSdRange.contains(v->value)) {
    diags.add(card.error(
        f, "a standard error in metres with a decimal point, " + describe(kHeldStationSdRange),
        card.trimmed(f)));
    return std::nullopt;
  }
  return v ? std::optional<double>(v->value) : std::nullopt;
}

HeightRecord decode_height(const Card& card, Numbering numbering, Diagnostics& diags) {
  using f = layout::height;
  if (numbering == Numbering::Wide) {
    diags.add(card.error(f::kSsn,
                         "no *86* record under NUMBERS=WIDE (NGS's *86* holds a 4-digit SSN in "
                         "columns 11-14)",
                         card.trimmed(f::kSsn)));
    return {};
  }
  HeightRecord rec;
  rec.ssn = read_ssn(card, f::kSsn, diags);
  check_blank(card, f::kBlank, diags);
  if (!card.blank(f::kOrthometricHeight))
    rec.orthometric_height = read_implied(card, f::kOrthometricHeight, 3, "MMMMmmm", diags);
  return rec;
}

template <typename f>
HeldRecord decode_held(const Card& card, Diagnostics& diags) {
  const auto ssn = read_ssn(card, f::kSsn, diags);
  HeldStation h;
  h.sd_latitude = read_sd(card, f::kLatitudeSd, diags);
  h.sd_longitude = read_sd(card, f::kLongitudeSd, diags);
  h.sd_elevation = read_sd(card, f::kElevationSd, diags);
  check_blank(card, f::kUnused, diags);
  if (!ssn) return {};
  h.ssn = *ssn;
  h.line = card.line();
  return {h};
}

SchemeRecord decode_scheme(const Card& card, Diagnostics& diags) {
  namespace fields = layout::scheme;
  const bool three = card.blank(layout::rest_of_card(fields::kGroupCode.last + 1, ""));
  const bool nine = card.blank(layout::rest_of_card(fields::kNineLetterCode.last + 1, ""));
  if (!three && !nine) {
    diags.add(card.error(
        fields::kAnyCode,
        fmt::format("a three-letter group code in columns {}-{} or a nine-letter code in "
                    "columns {}-{}",
                    fields::kGroupCode.first, fields::kGroupCode.last,
                    fields::kNineLetterCode.first, fields::kNineLetterCode.last),
        card.trimmed(fields::kAnyCode)));
    return {};
  }
  const Field f = three ? fields::kGroupCode : fields::kNineLetterCode;
  if (card.blank({f.first, f.first, ""})) {
    diags.add(card.error(f, fmt::format("a scheme code starting in column {}", f.first)));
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
    rec.fields[static_cast<std::size_t>(c)] =
        decode_control_field(card, layout::control::category(c), diags);
  }
  check_blank(card, layout::control::kUnused, diags);
  return rec;
}

WeightRecord decode_weight(const Card& card, Diagnostics& diags) {
  namespace f = layout::weight;
  const auto category =
      diags.take(read_integer(card, f::kCategory, Justify::Right, 1, kCategories));
  const auto number = diags.take(read_optional_integer(
      card, f::kNumber, Justify::Either, 1, static_cast<int>(largest_number(f::kNumber))));
  const auto value = diags.take(read_real(card, f::kValue));
  const Field& sd_field = f::kSd;
  auto sd = diags.take(read_real(card, sd_field));
  if (sd && *sd <= 0.0) {
    diags.add(card.error(sd_field, "a standard error > 0", card.trimmed(sd_field)));
    sd.reset();
  }
  check_blank(card, f::kUnused, diags);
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
  const Field& all = layout::study::kSchemes;
  const auto tokens = card.tokens(all);
  if (tokens.empty())
    diags.add(card.error(all, "scheme codes, ALL96, ALL216, SEARCH or EXHAUSTIVE", ""));
  for (const Token& t : tokens) {
    rec.tokens.push_back(t.text);
    if (t.text == "SEARCH" || t.text == "EXHAUSTIVE") {
      const SearchMode mode = t.text == "SEARCH" ? SearchMode::Search : SearchMode::Exhaustive;
      if (rec.search && *rec.search != mode)
        diags.add(card.error({t.first, t.last, "search mode"},
                             "one allocation search mode (SEARCH or EXHAUSTIVE) per deck", t.text));
      rec.search = mode;
      rec.search_first = t.first;
      rec.search_last = t.last;
    } else if (t.text == "ALL96") {
      const auto schemes = appendix1_schemes();
      rec.schemes.insert(rec.schemes.end(), schemes.begin(), schemes.end());
    } else if (t.text == "ALL216") {
      const auto schemes = all_group_schemes();
      rec.schemes.insert(rec.schemes.end(), schemes.begin(), schemes.end());
    } else if (auto s = (t.text.size() == 3 || t.text.size() == 9) ? SchemeCode::parse(t.text)
                                                                   : std::nullopt) {
      rec.schemes.push_back(*s);
    } else {
      diags.add(card.error(
          {t.first, t.last, "scheme code"},
          "a three- or nine-letter scheme code, ALL96, ALL216, SEARCH or EXHAUSTIVE", t.text));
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

template <typename f>
LegRecord decode_leg(const Card& card, Diagnostics& diags) {
  LegRecord rec;
  rec.number = diags.take(read_integer(card, f::kNumber, Justify::Right, 1,
                                       static_cast<int>(largest_number(f::kNumber))));
  rec.run = diags.take(
      read_integer(card, f::kRun, Justify::Right, 1, static_cast<int>(largest_number(f::kRun))));
  const auto date = diags.take(read_date(card, f::kDate));
  const auto letter = diags.take(read_letter(card, f::kDirection, "NSEW"));
  if (letter) rec.direction = direction_of(*letter);
  rec.leg.number = rec.number.value_or(0);
  rec.leg.run = rec.run.value_or(0);
  rec.leg.date = date.value_or(CivilDate{1970, 1, 1});
  rec.leg.direction = rec.direction.value_or(Direction::North);
  rec.leg.remark = card.trimmed_right(f::kRemark);
  rec.leg.line = card.line();
  return rec;
}

template <typename f>
ReadingRecord decode_reading(const Card& card, ReadingKind kind, Diagnostics& diags) {
  ReadingRecord rec;
  rec.ssn = read_ssn(card, f::kSsn, diags);
  rec.clock = diags.take(read_clock(card, f::kTime));
  check_blank(card, f::kUnused, diags);
  Reading& r = rec.reading;
  // A planned reading (inertc --plan) leaves the whole position blank; whether that is allowed
  // is the run's to say (require_reading_coordinates), not the card's.
  r.has_coordinates = !(card.blank(f::kLatitude) && card.blank(f::kLatitudeHemisphere) &&
                        card.blank(f::kLongitude) && card.blank(f::kLongitudeHemisphere) &&
                        card.blank(f::kElevation));
  std::optional<double> lat, lon;
  std::optional<ExplicitDecimal> elev;
  if (r.has_coordinates) {
    lat = signed_angle(card, f::kLatitude, f::kLatitudeHemisphere, 2, 90, "NS", diags);
    lon = signed_angle(card, f::kLongitude, f::kLongitudeHemisphere, 3, 180, "EW", diags);
    elev = diags.take(read_explicit(card, f::kElevation, true));
  }
  r.kind = kind;
  r.ssn = rec.ssn.value_or(0);
  r.clock = rec.clock.value_or(0.0);
  r.latitude = lat.value_or(0.0);
  r.longitude = lon.value_or(0.0);
  r.elevation = elev ? elev->value : 0.0;
  rec.elevation_decimals = elev ? elev->decimals : 0;
  r.remark = card.trimmed_right(f::kRemark);
  r.line = card.line();
  r.sequence = card.trimmed(layout::kSequence);
  return rec;
}

}  // namespace

RecordData decode_card(const Card& card, Numbering numbering, Diagnostics& diags) {
  const std::string_view code = card.code();
  const bool wide = numbering == Numbering::Wide;
  if (code == "*AA*") return decode_title(card, diags);
  if (code == "*13*") return decode_datum(card, diags);
  if (code == "*OP*") return decode_options(card, diags);
  if (code == "*80*")
    return wide ? decode_station<layout::station_wide>(card, diags)
                : decode_station<layout::station>(card, diags);
  if (code == "*86*") return decode_height(card, numbering, diags);
  if (code == "*FX*")
    return wide ? decode_held<layout::held_wide>(card, diags)
                : decode_held<layout::held>(card, diags);
  if (code == "*AS*") return decode_scheme(card, diags);
  if (code == "*AL*") return decode_control(card, diags);
  if (code == "*PW*") return decode_weight(card, diags);
  if (code == "*ST*") return decode_study(card, diags);
  if (code == "*LG*")
    return wide ? decode_leg<layout::leg_wide>(card, diags) : decode_leg<layout::leg>(card, diags);
  if (code == "*UP*" || code == "*MK*") {
    const ReadingKind kind = code == "*UP*" ? ReadingKind::Update : ReadingKind::Mark;
    return wide ? decode_reading<layout::reading_wide>(card, kind, diags)
                : decode_reading<layout::reading>(card, kind, diags);
  }
  return std::monostate{};
}

Numbering numbering_of(const std::vector<Card>& cards) {
  for (const Card& card : cards) {
    if (card.code() != "*OP*") continue;
    for (const Token& token : card.tokens(layout::options::kOptions))
      if (token.text == "NUMBERS=WIDE") return Numbering::Wide;
  }
  return Numbering::Standard;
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

}  // namespace inertc
