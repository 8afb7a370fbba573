// Pass two of the deck reader (thesis §4.1; data/DECK-FORMAT.md).
//
// Pass one (deck_records.hpp) turns every line into a card, checks every field of every card
// and counts what the deck holds (records by code, stations, legs, parameters the `*AL*`
// records create), as INERTC's preliminary pass did before it set storage aside. Pass two walks
// the decoded records in deck order, applies the rules that need context (record order,
// references, leg blocks, times, runs, allocation) and builds the Deck. Every diagnostic of
// both passes is collected and thrown together, sorted by line.

#include "inertc/deck/deck_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "inertc/deck/card.hpp"
#include "inertc/deck/deck_records.hpp"
#include "inertc/deck/weight_span.hpp"

namespace inertc {

namespace {

/// The interval across midnight below which an earlier time reads as the next day.
constexpr double kMidnightWindow = 6.0 * 3600.0;
constexpr double kDay = 86400.0;

std::string category_name(int category) {
  return std::string(system_parameter_name(category));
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
  DeckBuilder(const DeckCounts& counts, Numbering numbering, Diagnostics& diags)
      : counts_(counts), diags_(diags), fields_(numbered_fields(numbering == Numbering::Wide)) {
    deck_.record_counts = counts.records;
    deck_.network.stations.reserve(counts.stations);
    deck_.network.legs.reserve(counts.legs);
    if (counts.first_control_line != 0 &&
        (counts.first_scheme_line == 0 || counts.first_control_line < counts.first_scheme_line))
      deck_.allocation_source = AllocationSource::Controls;
    else if (counts.first_scheme_line != 0)
      deck_.allocation_source = AllocationSource::Scheme;
  }

  void add(const DeckRecord& r) {
    const Card& card = *r.card;
    if (records_seen_++ == 0 && card.code() != "*AA*" && counts_.first_title_line == 0)
      error(card, layout::kCode, "an *AA* title record as the first record");
    std::visit([&](const auto& data) { on(card, data); }, r.data);
    previous_record_line_ = card.line();
  }

  Deck finish();

 private:
  void on(const Card&, const std::monostate&) {}
  void on(const Card& card, const TitleRecord& rec);
  void on(const Card& card, const DatumRecord& rec);
  void on(const Card& card, const OptionRecord& rec);
  void on(const Card& card, const StationRecord& rec);
  void on(const Card& card, const HeightRecord& rec);
  void on(const Card& card, const HeldRecord& rec);
  void on(const Card& card, const SchemeRecord& rec);
  void on(const Card& card, const ControlRecord& rec);
  void on(const Card& card, const WeightRecord& rec);
  void on(const Card& card, const StudyRecord& rec);
  void on(const Card& card, const LegRecord& rec);
  void on(const Card& card, const ReadingRecord& rec);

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
  void check_weights_against_allocation();
  void take_reading_time(const Card& card, const ReadingRecord& rec, Reading& reading);
  void take_reading_station(const Card& card, const ReadingRecord& rec);

  const DeckCounts& counts_;
  Diagnostics& diags_;
  NumberedFields fields_;  // the columns messages cite, under the deck's numbering
  Deck deck_;
  int records_seen_ = 0;
  int title_line_ = 0;
  int datum_line_ = 0;
  int scheme_line_ = 0;
  int first_leg_line_ = 0;
  std::map<int, int> station_lines_;         ///< SSN -> line of its `*80*`
  int previous_record_line_ = 0;             ///< the card before this one (the `*86*` rule)
  int last_station_line_ = 0;                ///< the last `*80*` taken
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
  error(card, layout::kCode,
        fmt::format("{} before the first *LG* (line {})", card.code(), first_leg_line_));
  return false;
}

/// `*AL*` and `*PW*` may stand between leg blocks: they close the leg being read, but not one
/// whose `*LG*` has no reading yet.
bool DeckBuilder::between_legs(const Card& card) {
  if (!leg_open_) return true;
  if (deck_.network.legs.back().readings.empty()) {
    error(card, layout::kCode,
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
    error(*leg_card_, fields_.leg_number, "a leg of at least two readings (*UP* then *MK* ...)",
          fmt::format("leg {} with {} reading{}", leg.number, leg.readings.size(),
                      leg.readings.size() == 1 ? "" : "s"));
  }
}

void DeckBuilder::on(const Card& card, const TitleRecord& rec) {
  if (title_line_ != 0) {
    error(card, layout::kCode,
          fmt::format("exactly one *AA* record (the first is on line {})", title_line_));
    return;
  }
  title_line_ = card.line();
  if (records_seen_ != 1) error(card, layout::kCode, "the *AA* title record as the first record");
  deck_.title = rec.title;
}

void DeckBuilder::on(const Card& card, const DatumRecord& rec) {
  if (!before_first_leg(card)) return;
  if (datum_line_ != 0) {
    error(card, layout::kCode,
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
void DeckBuilder::on(const Card& card, const OptionRecord& rec) {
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
    (void)set_option(deck_.options, s.key, s.value);  // valid: pass one checked it
    deck_.options.explicit_keys.insert(s.key);
  }
}

void DeckBuilder::on(const Card& card, const StationRecord& rec) {
  if (!before_first_leg(card) || !rec.station) return;
  const auto [it, inserted] = station_lines_.emplace(rec.station->ssn, card.line());
  if (!inserted) {
    error(
        card, fields_.station_ssn,
        fmt::format("an SSN not used before (SSN {} is on line {})", rec.station->ssn, it->second));
    return;
  }
  deck_.network.stations.push_back(*rec.station);
  last_station_line_ = card.line();
}

// NGS writes each `*86*` right after the `*80*` it belongs to (Blue Book Volume I); its
// orthometric height is the station's elevation, to the millimetre of its three decimals.
void DeckBuilder::on(const Card& card, const HeightRecord& rec) {
  if (!before_first_leg(card) || !rec.ssn) return;
  Station* station = deck_.network.stations.empty() ? nullptr : &deck_.network.stations.back();
  if (station == nullptr || last_station_line_ != previous_record_line_ ||
      station->ssn != *rec.ssn) {
    error(card, layout::height::kSsn,
          station == nullptr || last_station_line_ != previous_record_line_
              ? "an *86* record right after the *80* record of its station"
              : fmt::format("the SSN of the *80* record just before it ({})", station->ssn));
    return;
  }
  if (station->elevation_source == Station::ElevationSource::Ngs86) {
    error(card, layout::kCode, "one *86* record per station");
    return;
  }
  if (station->elevation_source != Station::ElevationSource::NgsCurrent) {
    error(card, layout::height::kOrthometricHeight,
          fmt::format("columns 70-76 of the *80* record on line {} blank when an *86* record "
                      "gives the height",
                      station->line));
    return;
  }
  if (!rec.orthometric_height) return;  // no height: the *80* stays without one
  station->elevation = *rec.orthometric_height;
  station->elevation_decimals = 3;
  station->elevation_source = Station::ElevationSource::Ngs86;
}

void DeckBuilder::on(const Card& card, const HeldRecord& rec) {
  if (!before_first_leg(card) || !rec.held) return;
  const auto [it, inserted] = held_lines_.emplace(rec.held->ssn, card.line());
  if (!inserted) {
    error(card, fields_.held_ssn,
          fmt::format("one *FX* record per station (SSN {} is held on line {})", rec.held->ssn,
                      it->second));
    return;
  }
  deck_.network.held.push_back(*rec.held);
}

void DeckBuilder::on(const Card& card, const SchemeRecord& rec) {
  if (!before_first_leg(card)) return;
  if (scheme_line_ != 0) {
    error(card, layout::kCode,
          fmt::format("at most one *AS* record (the first is on line {})", scheme_line_));
    return;
  }
  scheme_line_ = card.line();
  if (deck_.allocation_source == AllocationSource::Controls) {
    error(card, layout::kCode,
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
  const Field where = layout::control::category(category);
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

void DeckBuilder::on(const Card& card, const ControlRecord& rec) {
  if (deck_.allocation_source != AllocationSource::Controls) {
    if (card.line() == counts_.first_control_line)
      error(card, layout::kCode,
            fmt::format("*AS* or *AL* records, not both (*AS* on line {})",
                        counts_.first_scheme_line));
    return;
  }
  if (!between_legs(card)) return;
  const bool first = deck_.controls.empty();
  if (first && !deck_.network.legs.empty())
    error(card, layout::kCode,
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

void DeckBuilder::on(const Card& card, const WeightRecord& rec) {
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
      error(card, layout::weight::kCategory,
            fmt::format("a category with a parameter allocated by an earlier *AL* (no {} yet)",
                        category_name(w.category)));
    } else if (w.number && *w.number > have) {
      error(card, layout::weight::kNumber,
            fmt::format("a {} parameter allocated by an earlier *AL*, 1-{}",
                        category_name(w.category), have),
            card.trimmed(layout::weight::kNumber));
    }
  }
  deck_.weights.push_back(w);
}

void DeckBuilder::on(const Card& card, const StudyRecord& rec) {
  if (!before_first_leg(card)) return;
  deck_.study_cards.push_back(rec.tokens);
  if (rec.search) {
    if (deck_.search && *deck_.search != *rec.search)
      error(card, {rec.search_first, rec.search_last, "search mode"},
            "one allocation search mode (SEARCH or EXHAUSTIVE) per deck",
            *rec.search == SearchMode::Search ? "SEARCH" : "EXHAUSTIVE");
    deck_.search = rec.search;
  }
  for (const SchemeCode& s : rec.schemes)
    if (std::find(deck_.study.begin(), deck_.study.end(), s) == deck_.study.end())
      deck_.study.push_back(s);
}

void DeckBuilder::on(const Card& card, const LegRecord& rec) {
  close_leg();
  if (first_leg_line_ == 0) first_leg_line_ = card.line();
  if (rec.number) {
    const auto [it, inserted] = leg_lines_.emplace(*rec.number, card.line());
    if (!inserted)
      error(card, fields_.leg_number,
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

/// The legs of one run share one travel axis (data/DECK-FORMAT.md, `*AS*`); its day is the date of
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
    error(card, fields_.leg_direction,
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
void DeckBuilder::take_reading_time(const Card& card, const ReadingRecord& rec, Reading& reading) {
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
      error(card, fields_.reading_time,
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
void DeckBuilder::take_reading_station(const Card& card, const ReadingRecord& rec) {
  if (!rec.ssn || station_lines_.count(*rec.ssn) != 0) return;
  if (rec.reading.kind == ReadingKind::Update) {
    error(card, fields_.reading_ssn,
          "the SSN of a station with an *80* record (an *UP* is at a known point)");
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
  s.sequence = rec.reading.sequence;
  new_points_.push_back(s);
}

void DeckBuilder::on(const Card& card, const ReadingRecord& rec) {
  if (!leg_open_) {
    error(card, layout::kCode, "a *LG* record before the readings of a leg");
    return;
  }
  Leg& leg = deck_.network.legs.back();
  if (leg.readings.empty() && rec.reading.kind == ReadingKind::Mark)
    error(card, layout::kCode, "a leg starting with *UP*");
  if (closing_update_ != nullptr) {
    error(*closing_update_, layout::kCode,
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
    const Field& ssn = fields_.held_ssn;
    diags_.add({h.line, ssn.first, ssn.last, "*FX*", std::string(ssn.name),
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
      error(*card, layout::weight::kCategory,
            fmt::format("a category the scheme {} allocates ({} is off)", code,
                        category_name(w.category)));
    } else if (w.number && *w.number > have) {
      error(*card, layout::weight::kNumber,
            fmt::format("a {} parameter of scheme {}, 1-{}", category_name(w.category), code, have),
            card->trimmed(layout::weight::kNumber));
    }
  }
}

/// The last word on a `*PW*`: the parameter must be in the allocation built. With `*AL*`, a
/// parameter that an `*AL*` after the last leg starts acts on no leg and is not part of the
/// model (allocate()), so a `*PW*` that names it names nothing.
void DeckBuilder::check_weights_against_allocation() {
  for (const ParameterWeight& w : deck_.weights) {
    const int have = deck_.allocation.count(w.category);
    if (have > 0 && (!w.number || *w.number <= have)) continue;
    const Field& where = w.number ? layout::weight::kNumber : layout::weight::kCategory;
    diags_.add(
        {w.line, where.first, where.last, "*PW*", std::string(where.name),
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
  } else {
    deck_.allocation = allocate(deck_.scheme, deck_.network);
  }
  check_weights_against_allocation();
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
  // Pass one: every card, field by field, and the counts; under the numbering an *OP* card
  // anywhere in the deck asks for.
  const Numbering numbering = numbering_of(cards);
  std::vector<DeckRecord> records;
  records.reserve(cards.size());
  DeckCounts counts;
  for (const Card& card : cards) {
    records.push_back({&card, decode_card(card, numbering, diags)});
    count_record(records.back(), counts);
  }
  // Pass two: context, and the Deck.
  DeckBuilder builder(counts, numbering, diags);
  for (const DeckRecord& r : records) builder.add(r);
  Deck deck = builder.finish();
  if (diags.empty()) check_standard_error_span(deck, diags);
  if (!diags.empty()) throw DeckError(diags.sorted());
  return deck;
}

Deck read_deck(std::string_view text) {
  std::istringstream in{std::string(text)};
  return read_deck(in);
}

void require_reading_coordinates(const Deck& deck, bool plan) {
  const NumberedFields f = numbered_fields(deck.options.numbering == Numbering::Wide);
  std::vector<DeckDiagnostic> errors;
  const StationIndex stations(deck.network);
  for (const Leg& leg : deck.network.legs)
    for (const Reading& r : leg.readings) {
      if (r.has_coordinates) continue;
      const auto s = stations.find(r.ssn);
      const bool known = s && deck.network.stations[*s].known;
      if (plan && known) continue;
      if (errors.size() == kMaxDeckDiagnostics) break;
      errors.push_back({r.line, f.reading_latitude.first, f.reading_elevation.last,
                        r.kind == ReadingKind::Update ? "*UP*" : "*MK*",
                        "latitude, longitude and elevation",
                        plan ? "the reading's position: station " + std::to_string(r.ssn) +
                                   " has no *80* record to plan it from"
                             : "the reading's position (blank only in a plan, inertc --plan)",
                        std::string(f.reading_elevation.last - f.reading_latitude.first + 1, ' ')});
    }
  if (!errors.empty()) throw DeckError(std::move(errors));
}

}  // namespace inertc
