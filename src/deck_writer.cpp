#include "inertc/deck_writer.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace inertc {
namespace {

/// One card under construction: fields are placed by the contract's 1-based column ranges.
class Card {
 public:
  Card(int sequence, const char* code) {
    put(1, 6, fmt::format("{:>6}", sequence));
    put(7, 10, code);
  }
  /// Places `text` at columns first..last; text longer than the field is a programming error.
  void put(int first, int last, std::string_view text) {
    const auto width = static_cast<std::size_t>(last - first + 1);
    if (text.size() > width)
      throw std::invalid_argument(
          fmt::format("deck writer: '{}' does not fit columns {}-{}", text, first, last));
    if (text_.size() < static_cast<std::size_t>(last)) text_.resize(last, ' ');
    text_.replace(static_cast<std::size_t>(first - 1), text.size(), text);
  }
  void put_right(int first, int last, std::string_view text) {
    put(first, last, fmt::format("{:>{}}", text, last - first + 1));
  }
  /// The card with trailing blanks removed (the reader pads short lines).
  [[nodiscard]] std::string text() const {
    const auto end = text_.find_last_not_of(' ');
    return text_.substr(0, end == std::string::npos ? 0 : end + 1);
  }

 private:
  std::string text_;
};

/// An angle as `DDMMSSsssss` (or `DDDMMSSsssss` with three degree digits) and its hemisphere
/// letter. The radians are rounded once to the card's 1e-5 arc-second unit, so that carries
/// (59.999995" -> next minute) come out right; the sign bit picks the letter, so -0 is S/W.
std::pair<std::string, char> angle_field(double radians, int degree_digits, char positive,
                                         char negative) {
  const double units = std::abs(radians) * 180.0 / std::numbers::pi * 3600.0 * 1e5;
  const long long total = std::llround(units);
  const long long per_degree = 3600LL * 100000LL;
  const long long degrees = total / per_degree;
  const long long minutes = (total % per_degree) / (60LL * 100000LL);
  const long long seconds = total % (60LL * 100000LL);
  return {fmt::format("{:0{}}{:02}{:07}", degrees, degree_digits, minutes, seconds),
          std::signbit(radians) ? negative : positive};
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

/// Columns 70-76 of a `*80*` card.
constexpr std::size_t kElevationColumns = 7;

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

std::string joined(const std::vector<std::string>& tokens) {
  std::string text;
  for (const auto& token : tokens) text += (text.empty() ? "" : " ") + token;
  return text;
}

std::string control_field(const ControlField& field) {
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
  Card card(const char* code) { return Card(sequence_ += 10, code); }
  void emit(const Card& card) { out_ << card.text() << '\n'; }

 private:
  std::ostream& out_;
  int sequence_ = 0;
};

void write_header(const Deck& deck, CardWriter& w) {
  Card aa = w.card("*AA*");
  aa.put(11, 80, deck.title);
  w.emit(aa);
  if (deck.ellipsoid_from_deck) {
    Card c = w.card("*13*");
    c.put(11, 50, deck.ellipsoid.name());
    c.put_right(51, 60, std::to_string(std::llround(deck.ellipsoid.a() * 1000.0)));
    c.put_right(61, 70, std::to_string(std::llround(deck.ellipsoid.inverse_flattening() * 1e7)));
    w.emit(c);
  }
  for (const auto& tokens : deck.option_cards) {
    Card c = w.card("*OP*");
    c.put(11, 80, joined(tokens));
    w.emit(c);
  }
}

void write_station(const Station& s, CardWriter& w) {
  Card c = w.card("*80*");
  c.put_right(11, 14, std::to_string(s.ssn));
  c.put(15, 44, s.name);
  const auto [lat, ns] = angle_field(s.latitude, 2, 'N', 'S');
  const auto [lon, ew] = angle_field(s.longitude, 3, 'E', 'W');
  c.put(45, 55, lat);
  c.put(56, 56, std::string(1, ns));
  c.put(57, 68, lon);
  c.put(69, 69, std::string(1, ew));
  c.put_right(70, 76, elevation_field(s.elevation, s.elevation_decimals));
  c.put(77, 78, s.state_code);
  w.emit(c);
}

void write_stations(const Network& network, CardWriter& w) {
  for (const Station& s : network.stations)
    if (s.known) write_station(s, w);
  for (const HeldStation& h : network.held) {
    Card c = w.card("*FX*");
    c.put_right(11, 14, std::to_string(h.ssn));
    if (h.sd_latitude) c.put_right(15, 24, explicit_number(*h.sd_latitude));
    if (h.sd_longitude) c.put_right(25, 34, explicit_number(*h.sd_longitude));
    if (h.sd_elevation) c.put_right(35, 44, explicit_number(*h.sd_elevation));
    w.emit(c);
  }
}

void write_control(const AllocationControl& control, CardWriter& w) {
  Card c = w.card("*AL*");
  for (int k = 0; k < kCategories; ++k)
    c.put_right(11 + 5 * k, 15 + 5 * k, control_field(control.fields[k]));
  w.emit(c);
}

void write_weight(const ParameterWeight& weight, CardWriter& w) {
  Card c = w.card("*PW*");
  c.put(11, 11, std::to_string(weight.category + 1));
  if (weight.number) c.put_right(12, 16, std::to_string(*weight.number));
  c.put_right(17, 36, e_number(weight.value));
  c.put_right(37, 56, e_number(weight.sd));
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
    Card c = w.card("*AS*");
    c.put(11, 80, deck.scheme_text);
    w.emit(c);
  }
  write_controls_before(deck, 0, w);
  for (const auto& tokens : deck.study_cards) {
    Card c = w.card("*ST*");
    c.put(11, 80, joined(tokens));
    w.emit(c);
  }
}

void write_reading(const Reading& r, CardWriter& w) {
  Card c = w.card(r.kind == ReadingKind::Update ? "*UP*" : "*MK*");
  c.put_right(11, 14, std::to_string(r.ssn));
  c.put(15, 22, time_field(r.clock));
  const auto [lat, ns] = angle_field(r.latitude, 2, 'N', 'S');
  const auto [lon, ew] = angle_field(r.longitude, 3, 'E', 'W');
  c.put(24, 34, lat);
  c.put(35, 35, std::string(1, ns));
  c.put(36, 47, lon);
  c.put(48, 48, std::string(1, ew));
  c.put_right(49, 57, elevation_field(r.elevation, 3));
  c.put(58, 80, r.remark);
  w.emit(c);
}

void write_leg(const Leg& leg, CardWriter& w) {
  Card c = w.card("*LG*");
  c.put_right(11, 14, std::to_string(leg.number));
  c.put_right(15, 18, std::to_string(leg.run));
  c.put(19, 26, fmt::format("{:08}", leg.date.yyyymmdd()));
  c.put(27, 27, std::string(1, direction_letter(leg.direction)));
  c.put(28, 80, leg.remark);
  w.emit(c);
  for (const Reading& r : leg.readings) write_reading(r, w);
}

}  // namespace

void write_deck(const Deck& deck, std::ostream& out, const std::vector<std::string>& comments) {
  for (const auto& comment : comments) out << "# " << comment << '\n';
  CardWriter w(out);
  write_header(deck, w);
  write_stations(deck.network, w);
  write_allocation(deck, w);
  const auto& legs = deck.network.legs;
  for (std::size_t i = 0; i < legs.size(); ++i) {
    if (i > 0) write_controls_before(deck, i, w);
    write_leg(legs[i], w);
  }
  // Records that stood after the last leg (legal for *AL* acting on no leg) keep their place.
  if (!legs.empty()) write_controls_before(deck, legs.size(), w);
}

void write_station_cards(const std::vector<Station>& stations, std::ostream& out) {
  CardWriter w(out);
  for (const Station& s : stations) write_station(s, w);
}

int elevation_decimals_that_fit(double metres) {
  for (int decimals = 3; decimals > 0; --decimals)
    if (elevation_field(metres, decimals).size() <= kElevationColumns) return decimals;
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
