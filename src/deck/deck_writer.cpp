#include "inertc/deck/deck_writer.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "inertc/deck/angle.hpp"
#include "inertc/deck/card_layout.hpp"

namespace inertc {
namespace {

/// One card image under construction, its text placed in the fields of card_layout.hpp.
class CardImage {
 public:
  CardImage(long long sequence, std::string_view code) {
    // The sequence number is optional: beyond what columns 1-6 hold (a deck of more than
    // 99,999 cards) it is left blank.
    if (sequence <= largest_number(layout::kSequence))
      put(layout::kSequence, std::to_string(sequence));
    put(layout::kCode, code);
  }
  /// Places `text` in field f, on the side the field's alignment says; text longer than the
  /// field is a programming error.
  void put(const Field& f, std::string_view text) {
    const auto width = static_cast<std::size_t>(f.width());
    if (text.size() > width)
      throw std::invalid_argument(
          fmt::format("deck writer: '{}' does not fit columns {}-{}", text, f.first, f.last));
    if (text_.size() < static_cast<std::size_t>(f.last)) text_.resize(f.last, ' ');
    const std::size_t pad = f.align == Align::Right ? width - text.size() : 0;
    text_.replace(static_cast<std::size_t>(f.first - 1) + pad, text.size(), text);
  }
  void put(const Field& f, char letter) { put(f, std::string_view(&letter, 1)); }
  /// The card with trailing blanks removed (the reader pads short lines).
  [[nodiscard]] std::string text() const {
    const auto end = text_.find_last_not_of(' ');
    return text_.substr(0, end == std::string::npos ? 0 : end + 1);
  }

 private:
  std::string text_;
};

/// An angle and its hemisphere letter, rounded once to the card's 1e-5 arc-second (to_dms()).
void put_angle(CardImage& c, const Field& digits, const Field& letter, double radians,
               int degree_digits, char positive, char negative) {
  const Dms angle = to_dms(radians);
  c.put(digits, card_angle_digits(angle, degree_digits));
  c.put(letter, hemisphere(angle, positive, negative));
}

/// A number with an explicit decimal point and as few digits as reproduce the double.
std::string explicit_number(double value) {
  char buffer[64];
  const auto result =
      std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::fixed);
  std::string text(buffer, result.ptr);
  if (text.find('.') == std::string::npos) text += '.';
  return text;
}

/// E-notation with as few digits as reproduce the double (`*PW*` values span 1e-15 .. 1e+2).
std::string e_number(double value) {
  char buffer[64];
  const auto result =
      std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::scientific);
  std::string text(buffer, result.ptr);
  for (char& c : text)
    if (c == 'e') c = 'E';
  return text;
}

/// An elevation with a fixed number of decimals and always a point (`104.`, `95.1`).
std::string elevation_field(double metres, int decimals) {
  std::string text = fmt::format("{:.{}f}", metres, decimals);
  if (decimals == 0) text += '.';
  return text;
}

/// Time of day `HHMMSSss` from seconds after midnight, rounded to the card's centiseconds; a
/// clock that rounds up to midnight is written 00000000, which the reader takes as the next day.
std::string time_field(double clock) {
  const long long cs = std::llround(clock * 100.0) % (24LL * 3600 * 100);
  return fmt::format("{:02}{:02}{:02}{:02}", cs / 360000, cs / 6000 % 60, cs / 100 % 60, cs % 100);
}

std::string control_text(const ControlField& field) {
  switch (field.kind) {
    case ControlField::Kind::NoChange:
      return "";
    case ControlField::Kind::New:
      return "NEW";
    case ControlField::Kind::Reuse:
      return std::to_string(field.reuse);
    case ControlField::Kind::Off:
      return "OFF";
  }
  return "";
}

/// Emits cards with sequence numbers 10, 20, ... (Blue Book habit).
class CardWriter {
 public:
  explicit CardWriter(std::ostream& out) : out_(out) {}
  CardImage card(std::string_view code) { return CardImage(sequence_ += 10, code); }
  void emit(const CardImage& card) { out_ << card.text() << '\n'; }

 private:
  std::ostream& out_;
  long long sequence_ = 0;
};

void write_header(const Deck& deck, CardWriter& w) {
  CardImage aa = w.card("*AA*");
  aa.put(layout::title::kTitle, deck.title);
  w.emit(aa);
  if (deck.ellipsoid_from_deck) {
    namespace f = layout::datum;
    CardImage c = w.card("*13*");
    c.put(f::kName, deck.ellipsoid.name());
    c.put(f::kSemiMajorAxis, std::to_string(std::llround(deck.ellipsoid.a() * 1000.0)));
    c.put(f::kInverseFlattening,
          std::to_string(std::llround(deck.ellipsoid.inverse_flattening() * 1e7)));
    w.emit(c);
  }
  // A deck made in memory (the simulator's) with the wide numbering says so on a card of its
  // own; a deck read from cards has the word among its own.
  bool says_wide = false;
  for (const auto& tokens : deck.option_cards)
    says_wide |= std::find(tokens.begin(), tokens.end(), "NUMBERS=WIDE") != tokens.end();
  if (deck.options.numbering == Numbering::Wide && !says_wide) {
    CardImage c = w.card("*OP*");
    c.put(layout::options::kOptions, "NUMBERS=WIDE");
    w.emit(c);
  }
  for (const auto& tokens : deck.option_cards) {
    CardImage c = w.card("*OP*");
    c.put(layout::options::kOptions, fmt::format("{}", fmt::join(tokens, " ")));
    w.emit(c);
  }
}

template <typename f>
void write_station(const Station& s, CardWriter& w) {
  CardImage c = w.card("*80*");
  c.put(f::kSsn, std::to_string(s.ssn));
  c.put(f::kName, s.name);
  put_angle(c, f::kLatitude, f::kLatitudeHemisphere, s.latitude, 2, 'N', 'S');
  put_angle(c, f::kLongitude, f::kLongitudeHemisphere, s.longitude, 3, 'E', 'W');
  c.put(f::kElevation, elevation_field(s.elevation, s.elevation_decimals));
  c.put(f::kStateCode, s.state_code);
  c.put(f::kOrderType, s.order_type);
  w.emit(c);
}

template <typename station, typename f>
void write_stations(const Network& network, CardWriter& w) {
  for (const Station& s : network.stations)
    if (s.known) write_station<station>(s, w);
  for (const HeldStation& h : network.held) {
    CardImage c = w.card("*FX*");
    c.put(f::kSsn, std::to_string(h.ssn));
    if (h.sd_latitude) c.put(f::kLatitudeSd, explicit_number(*h.sd_latitude));
    if (h.sd_longitude) c.put(f::kLongitudeSd, explicit_number(*h.sd_longitude));
    if (h.sd_elevation) c.put(f::kElevationSd, explicit_number(*h.sd_elevation));
    w.emit(c);
  }
}

void write_control(const AllocationControl& control, CardWriter& w) {
  CardImage c = w.card("*AL*");
  for (int k = 0; k < kCategories; ++k)
    c.put(layout::control::category(k), control_text(control.fields[k]));
  w.emit(c);
}

void write_weight(const ParameterWeight& weight, CardWriter& w) {
  namespace f = layout::weight;
  CardImage c = w.card("*PW*");
  c.put(f::kCategory, std::to_string(weight.category + 1));
  if (weight.number) c.put(f::kNumber, std::to_string(*weight.number));
  c.put(f::kValue, e_number(weight.value));
  c.put(f::kSd, e_number(weight.sd));
  w.emit(c);
}

/// The `*AL*` and then the `*PW*` records that stand before leg `index`.
void write_controls_before(const Deck& deck, std::size_t index, CardWriter& w) {
  if (deck.allocation_source == AllocationSource::Controls)
    for (const auto& control : deck.controls)
      if (control.before_leg == index) write_control(control, w);
  for (const auto& weight : deck.weights)
    if (weight.before_leg == index) write_weight(weight, w);
}

void write_allocation(const Deck& deck, CardWriter& w) {
  if (deck.allocation_source == AllocationSource::Scheme) {
    CardImage c = w.card("*AS*");
    c.put(layout::scheme::kAnyCode, deck.scheme_text);
    w.emit(c);
  }
  write_controls_before(deck, 0, w);
  for (const auto& tokens : deck.study_cards) {
    CardImage c = w.card("*ST*");
    c.put(layout::study::kSchemes, fmt::format("{}", fmt::join(tokens, " ")));
    w.emit(c);
  }
}

template <typename f>
void write_reading(const Reading& r, CardWriter& w) {
  CardImage c = w.card(r.kind == ReadingKind::Update ? "*UP*" : "*MK*");
  c.put(f::kSsn, std::to_string(r.ssn));
  c.put(f::kTime, time_field(r.clock));
  put_angle(c, f::kLatitude, f::kLatitudeHemisphere, r.latitude, 2, 'N', 'S');
  put_angle(c, f::kLongitude, f::kLongitudeHemisphere, r.longitude, 3, 'E', 'W');
  c.put(f::kElevation, elevation_field(r.elevation, 3));
  c.put(f::kRemark, r.remark);
  w.emit(c);
}

template <typename f, typename reading>
void write_leg(const Leg& leg, CardWriter& w) {
  CardImage c = w.card("*LG*");
  c.put(f::kNumber, std::to_string(leg.number));
  c.put(f::kRun, std::to_string(leg.run));
  c.put(f::kDate, fmt::format("{:08}", leg.date.yyyymmdd()));
  c.put(f::kDirection, direction_letter(leg.direction));
  c.put(f::kRemark, leg.remark);
  w.emit(c);
  for (const Reading& r : leg.readings) write_reading<reading>(r, w);
}

}  // namespace

void write_deck(const Deck& deck, std::ostream& out, const std::vector<std::string>& comments) {
  for (const auto& comment : comments) out << "# " << comment << '\n';
  CardWriter w(out);
  write_header(deck, w);
  const bool wide = deck.options.numbering == Numbering::Wide;
  if (wide)
    write_stations<layout::station_wide, layout::held_wide>(deck.network, w);
  else
    write_stations<layout::station, layout::held>(deck.network, w);
  write_allocation(deck, w);
  const auto& legs = deck.network.legs;
  for (std::size_t i = 0; i < legs.size(); ++i) {
    if (i > 0) write_controls_before(deck, i, w);
    if (wide)
      write_leg<layout::leg_wide, layout::reading_wide>(legs[i], w);
    else
      write_leg<layout::leg, layout::reading>(legs[i], w);
  }
  // Records that stood after the last leg (legal for *AL* acting on no leg) keep their place.
  if (!legs.empty()) write_controls_before(deck, legs.size(), w);
}

bool needs_wide_numbering(const Network& network) {
  const auto too_wide = [](int number, const Field& f) { return number > largest_number(f); };
  for (const Station& s : network.stations)
    if (too_wide(s.ssn, layout::station::kSsn)) return true;
  for (const Leg& leg : network.legs)
    if (too_wide(leg.number, layout::leg::kNumber) || too_wide(leg.run, layout::leg::kRun))
      return true;
  return false;
}

void write_station_cards(const std::vector<Station>& stations, std::ostream& out,
                         Numbering numbering) {
  CardWriter w(out);
  for (const Station& s : stations) {
    if (numbering == Numbering::Wide)
      write_station<layout::station_wide>(s, w);
    else
      write_station<layout::station>(s, w);
  }
}

void write_ngs_station_cards(const std::vector<Station>& stations, std::ostream& out) {
  CardWriter w(out);
  using f = layout::station;
  using h = layout::height;
  for (const Station& s : stations) {
    CardImage c = w.card("*80*");
    c.put(f::kSsn, fmt::format("{:04}", s.ssn));  // NGS writes the SSN with its zeros: 0008
    c.put(f::kName, s.name);
    put_angle(c, f::kLatitude, f::kLatitudeHemisphere, s.latitude, 2, 'N', 'S');
    put_angle(c, f::kLongitude, f::kLongitudeHemisphere, s.longitude, 3, 'E', 'W');
    c.put(f::kStateCode, s.state_code);
    c.put(f::kOrderType, s.order_type);
    w.emit(c);
    CardImage height = w.card("*86*");
    height.put(h::kSsn, fmt::format("{:04}", s.ssn));
    const long long mm = std::llround(s.elevation * 1000.0);
    // 7 columns: 9999.999 m at most, -999.999 m at least (the sign takes a column); a height
    // outside (none on Earth) is left blank rather than cut.
    if (mm <= largest_number(h::kOrthometricHeight) && mm >= -999'999)
      height.put(h::kOrthometricHeight, std::to_string(mm));
    w.emit(height);
  }
}

int elevation_decimals_that_fit(double metres) {
  for (int decimals = 3; decimals > 0; --decimals)
    if (elevation_field(metres, decimals).size() <=
        static_cast<std::size_t>(layout::station::kElevation.width()))
      return decimals;
  return 0;
}

void write_deck(const Deck& deck, std::ostream& out) {
  write_deck(deck, out, {});
}

std::string deck_text(const Deck& deck) {
  std::ostringstream out;
  write_deck(deck, out);
  return out.str();
}

}  // namespace inertc
