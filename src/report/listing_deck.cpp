// The listing sections that need only the deck: 1 deck summary, 2 parameter allocation, and
// 12 end (docs/LISTING.md).
#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

#include "inertc/deck/card_layout.hpp"
#include "inertc/report/format.hpp"
#include "inertc/report/listing.hpp"

namespace inertc {

namespace {

/// A count line: label, then the number right-aligned, then an optional remark.
std::string count_line(std::string_view label, long long count, std::string_view remark = {}) {
  return fmt::format("   {:<44}{:>8}   {}", label, count, remark);
}

void write_records(Listing& listing, const Deck& deck) {
  listing.line(" RECORDS READ");
  long long total = 0;
  for (const RecordLayout& kind : kRecordLayouts) {
    const auto found = deck.record_counts.find(std::string(kind.code));
    const int count = found == deck.record_counts.end() ? 0 : found->second;
    if (count == 0 && !kind.always_listed) continue;
    listing.line(count_line(fmt::format("{}  {}", kind.code, kind.holds), count));
  }
  // A code outside the contract cannot pass the reader; listed anyway so the total adds up.
  for (const auto& [code, count] : deck.record_counts) {
    total += count;
    if (record_layout(code) == nullptr) listing.line(count_line(code, count));
  }
  listing.line(count_line("ALL RECORDS", total));
  listing.line();
}

void write_network(Listing& listing, const Network& network) {
  long long readings = 0;
  long long differences = 0;
  for (const Leg& leg : network.legs) {
    readings += static_cast<long long>(leg.readings.size());
    if (!leg.readings.empty()) differences += 3 * static_cast<long long>(leg.readings.size() - 1);
  }
  const auto count = [](std::size_t n) { return static_cast<long long>(n); };
  listing.keep(13);
  listing.line(" NETWORK");
  listing.line(count_line("STATIONS", count(network.stations.size())));
  listing.line(count_line("  KNOWN (*80* RECORD)", count(network.known_station_count())));
  listing.line(count_line("  NEW (MARK READINGS ONLY)", count(network.new_station_count())));
  listing.line(count_line("HELD STATIONS (*FX*)", count(network.held.size())));
  listing.line(count_line("LEGS (SINGLE-RUN TRAVERSES)", count(network.legs.size())));
  listing.line(count_line("RUNS (DOUBLE-RUN TRAVERSES)", count(network.runs.size())));
  listing.line(
      count_line("DAYS", count(network.day_count()), "DAY OF A LEG: ITS RUN'S FIRST DATE"));
  listing.line(count_line("DIRECTION-DAYS", count(network.direction_day_count())));
  listing.line(count_line("DIRECTIONS OF TRAVEL", count(network.direction_count())));
  listing.line(count_line("READINGS (*UP* AND *MK*)", readings));
  listing.line(count_line("INERTIAL COORDINATE DIFFERENCES", differences,
                          "3 PER PAIR OF CONSECUTIVE READINGS"));
  listing.line();
}

/// One option: key, value as used (shortest exact decimal form), meaning, default mark.
std::string option_line(std::string_view key, std::string_view value, std::string_view meaning,
                        bool is_default) {
  // A key of 11 letters (SIMULATIONS) keeps one blank before its value; the meaning's column
  // stays where it is.
  const std::string k = key.size() < 11 ? fmt::format("{:<11}", key) : std::string(key) + " ";
  const std::string text = fmt::format("   {}{:<{}}{}", k, value, 41 - k.size(), meaning);
  return fmt::format("{:<109}{}", text, is_default ? "(DEFAULT)" : "");
}

void write_options(Listing& listing, const Deck& deck) {
  const Options& o = deck.options;
  const Ellipsoid& e = deck.ellipsoid;
  listing.keep(25);
  listing.line(" OPTIONS IN FORCE");
  listing.line(option_line(
      "ELLIPSOID", fmt::format("{}  A = {} m  1/F = {}", e.name(), e.a(), e.inverse_flattening()),
      "", !deck.ellipsoid_from_deck));
  const auto option = [&](std::string_view key, std::string value, std::string_view meaning) {
    listing.line(option_line(key, value, meaning, o.is_default(std::string(key))));
  };
  option("SDLAT", fmt::format("{} m", o.sd_latitude),
         "A-PRIORI STANDARD ERROR OF AN INERTIAL LATITUDE DIFFERENCE");
  option("SDLON", fmt::format("{} m", o.sd_longitude),
         "A-PRIORI STANDARD ERROR OF AN INERTIAL LONGITUDE DIFFERENCE");
  option("SDHGT", fmt::format("{} m", o.sd_height),
         "A-PRIORI STANDARD ERROR OF AN INERTIAL ELEVATION DIFFERENCE");
  option("VARIANCE", fmt::format("{}", o.variance), "A-PRIORI VARIANCE OF UNIT WEIGHT");
  option("MAXITER", fmt::format("{}", o.max_iterations), "ITERATION LIMIT");
  option("CONVERGE", fmt::format("{} m", o.converge),
         "CONVERGED WHEN THE LARGEST COORDINATE CORRECTION IS BELOW");
  option("ALPHA", fmt::format("{}", o.alpha), "SIGNIFICANCE LEVEL OF THE CHI-SQUARE AND F TESTS");
  option("ORDER", to_string(o.ordering), "REORDERING OF THE UNKNOWNS");
  option("MODEL", to_string(o.model), "OBSERVATION MODEL (EQ. 3.2, NINE SYSTEM PARAMETERS)");
  option("T0", to_string(o.t0),
         o.t0 == TimeOrigin::Leg ? "TIME ORIGIN: FIRST READING OF THE LEG"
                                 : "TIME ORIGIN: FIRST READING OF THE RUN");
  option("PRINT", print_list(o), "OPTIONAL LISTING SECTIONS");
  option("FARREADING", fmt::format("{} m", o.far_reading),
         "WARN OF A READING FARTHER THAN THIS FROM ITS *80* POSITION");
  option("ALPHA0", fmt::format("{}", o.alpha0), "LEVEL OF THE W-TEST OF A DIFFERENCE (B-METHOD)");
  option("BETA0", fmt::format("{}", o.beta0), "POWER OF THE BLUNDER TESTS AT THE MDB (B-METHOD)");
  option("SNOOP", to_string(o.snoop), "ITERATED DATA SNOOPING OF THE READINGS");
  option("SNOOPLEVEL", to_string(o.snoop_level),
         o.snoop_level == SnoopLevel::Family ? "A SUSPECT AT THE LEVEL OF THE WHOLE LIST (SIDAK)"
         : o.snoop_level == SnoopLevel::Simulated
             ? "A SUSPECT AT THE LEVEL OF THE WHOLE LIST (SIMULATED)"
             : "A SUSPECT AT THE B-METHOD'S LEVEL PER READING");
  option("SIMULATIONS", fmt::format("{}", o.simulations),
         "DECKS WITHOUT BLUNDERS SIMULATED (SNOOPLEVEL=SIMULATED)");
  option("ALPHAF", fmt::format("{}", o.alpha_family),
         "FAMILY-WISE LEVEL OF THE LIST OF SUSPECTS (SNOOPLEVEL=FAMILY)");
  option("SNOOPMAX", o.max_suspects > 0 ? fmt::format("{}", o.max_suspects) : "AUTO",
         "MOST SUSPECTS NAMED; AUTO: 50 OR 5 % OF THE READINGS TESTED");
  option("EXTERNAL", to_string(o.external), "EXTERNAL RELIABILITY OF SECTION 14");
  option("VCE", to_string(o.vce), "VARIANCE COMPONENT ESTIMATION");
  option("ESTIMATOR", to_string(o.estimator),
         o.estimator == Estimator::Lsq
             ? "LEAST SQUARES ALONE; HUBER OR DANISH: SECTION 13A"
             : "ROBUST ESTIMATION AT THE READING, SECTION 13A (POSITIONS STAY LEAST SQUARES')");
  option("CONFIDENCE", fmt::format("{}", o.confidence),
         "PROBABILITY OF THE CONFIDENCE ELLIPSES AND INTERVALS");
  option("ELLIPSES", to_string(o.ellipses),
         o.ellipses == EllipseVariance::APriori
             ? "THEIR VARIANCE OF UNIT WEIGHT: A-PRIORI (CHI-SQUARE, NORMAL)"
             : "THEIR VARIANCE OF UNIT WEIGHT: A-POSTERIORI (F, STUDENT'S T)");
  // The Blue Book's 4-digit numbers go without saying; only a deck that widens them says so.
  if (o.numbering == Numbering::Wide)
    option("NUMBERS", to_string(o.numbering),
           "STATION NUMBERS OF 7 DIGITS, LEG AND RUN NUMBERS OF 6 (WIDE CARD LAYOUT)");
  listing.line();
}

void write_echo(Listing& listing, std::string_view deck_text) {
  listing.keep(4);
  listing.line(" DECK (PRINT=ECHO)");
  listing.begin_table({fmt::format("   {:>6}  {}", "LINE", "CARD")});
  int number = 0;
  while (!deck_text.empty()) {
    const auto end = deck_text.find('\n');
    std::string_view card = deck_text.substr(0, end);
    deck_text.remove_prefix(end == std::string_view::npos ? deck_text.size() : end + 1);
    if (!card.empty() && card.back() == '\r') card.remove_suffix(1);
    listing.line(fmt::format("   {:>6}  {}", ++number, card));
  }
  listing.end_table();
  listing.line();
}

}  // namespace

void write_deck_summary(Listing& listing, const Deck& deck, std::string_view deck_text) {
  listing.section(Section::DeckSummary);
  write_records(listing, deck);
  write_network(listing, deck.network);
  write_options(listing, deck);
  if (deck.options.prints(PrintSection::Echo) && !deck_text.empty()) write_echo(listing, deck_text);
}

std::string_view allocation_letter_words(AllocationLetter letter) {
  switch (letter) {
    case AllocationLetter::A:
      return "A  ONE SET PER LEG";
    case AllocationLetter::B:
      return "B  ONE SET PER RUN";
    case AllocationLetter::C:
      return "C  ONE SET PER DIRECTION PER DAY";
    case AllocationLetter::D:
      return "D  ONE SET PER DAY";
    case AllocationLetter::E:
      return "E  ONE SET PER DIRECTION, ALL DAYS";
    case AllocationLetter::F:
      return "F  ONE SET FOR ALL DAYS";
    case AllocationLetter::Off:
      return "-  LEFT OUT OF THE MODEL";
  }
  return "?";
}

namespace {

std::string scheme_description(const Deck& deck) {
  switch (deck.allocation_source) {
    case AllocationSource::Default:
      return "AAA (default: no *AS* or *AL* record)";
    case AllocationSource::Scheme:
      return deck.scheme_text.empty() ? deck.scheme.to_string() : deck.scheme_text;
    case AllocationSource::Controls:
      return fmt::format("CONTROL RECORDS (*AL*), {} RECORDS", deck.controls.size());
  }
  return "?";
}

void write_category_counts(Listing& listing, const Deck& deck) {
  const bool by_scheme = deck.allocation_source != AllocationSource::Controls;
  const ObservationModel& model = observation_model(deck.options.model);
  listing.keep(kCategories + 3);  // a short table: keep it on one page
  listing.begin_table(
      {fmt::format("   {:<10}{:<40}{:<12}{:<38}{:>10}", "CATEGORY", "TERM OF EQ. 3.2", "UNIT",
                   "ALLOCATION (THESIS 4.3.1)", "PARAMETERS")});
  for (int c = 0; c < kCategories; ++c) {
    const std::string_view allocation =
        by_scheme ? allocation_letter_words(deck.scheme.letters[c]) : "BY *AL* RECORDS";
    const SystemParameterTerm& term = model.term(c);
    listing.line(fmt::format("   {:<10}{:<40}{:<12}{:<38}{:>10}", system_parameter_name(c),
                             term.meaning, term.unit, allocation, deck.allocation.count(c)));
  }
  listing.line(fmt::format("   {:<100}{:>10}", "ALL CATEGORIES", deck.allocation.total()));
  listing.end_table();
  listing.line();
}

std::string leg_row(std::string_view leg, std::string_view run, std::string_view day,
                    std::string_view direction, const std::array<std::string, kCategories>& s) {
  std::string row =
      fmt::format("   {}{}  {:<10}  {:^3} ", column(leg, 6), column(run, 6), day, direction);
  for (const std::string& cell : s) row += fmt::format("{:>7}", cell);
  return row;
}

void write_leg_table(Listing& listing, const Deck& deck) {
  const Network& network = deck.network;
  if (deck.allocation.leg_count() != network.legs.size())
    throw std::logic_error(fmt::format("the allocation covers {} legs, the network has {}",
                                       deck.allocation.leg_count(), network.legs.size()));
  listing.keep(6);
  listing.line(" PARAMETER NUMBER (WITHIN ITS CATEGORY) USED BY EACH LEG; - : CATEGORY LEFT OUT");
  std::array<std::string, kCategories> names;
  for (int c = 0; c < kCategories; ++c) names[c] = system_parameter_name(c);
  listing.begin_table({leg_row("LEG", "RUN", "DAY", "DIR", names)});
  for (std::size_t i = 0; i < network.legs.size(); ++i) {
    const Leg& leg = network.legs[i];
    const CivilDate day = network.run_of(leg).day;
    std::array<std::string, kCategories> cells;
    for (int c = 0; c < kCategories; ++c) {
      const std::optional<int> k = deck.allocation.parameter(i, c);
      cells[c] = k ? fmt::format("{}", *k) : "-";
    }
    listing.line(leg_row(fmt::format("{}", leg.number), fmt::format("{}", leg.run),
                         fmt::format("{:04}-{:02}-{:02}", day.year, day.month, day.day),
                         std::string(1, direction_letter(leg.direction)), cells));
  }
  listing.end_table();
  listing.line();
}

}  // namespace

void write_allocation(Listing& listing, const Deck& deck) {
  listing.keep(kCategories + 12);  // the heading, the scheme and the category table together
  listing.section(Section::ParameterAllocation);
  listing.line(fmt::format(" SCHEME  {}", scheme_description(deck)));
  listing.line();
  write_category_counts(listing, deck);
  write_leg_table(listing, deck);
}

void write_check_sections(Listing& listing, const Deck& deck, std::string_view deck_text) {
  write_deck_summary(listing, deck, deck_text);
  write_allocation(listing, deck);
  for (int s = static_cast<int>(Section::Reordering); s <= static_cast<int>(Section::Study); ++s)
    listing.skip(static_cast<Section>(s), "--check: the deck is read and checked, not adjusted");
}

void write_end(Listing& listing, int adjustments, std::optional<double> processor_seconds,
               const std::vector<std::string>& notes) {
  listing.section(Section::End);
  listing.line(" SECTIONS NOT PRINTED");
  if (listing.skipped().empty()) listing.line("   NONE");
  for (const auto& [section, reason] : listing.skipped())
    listing.line(fmt::format("   {:>2}. {:<40}{}", static_cast<int>(section),
                             section_title(section), reason));
  listing.line();
  if (!notes.empty()) {
    listing.line(" NOTES");
    for (const std::string& note : notes) listing.line("   " + note);
    listing.line();
  }
  listing.line(count_line("ADJUSTMENTS RUN", adjustments));
  listing.line(processor_seconds
                   ? fmt::format("   {:<44}{} s", "PROCESSOR TIME", fixed(*processor_seconds, 8, 2))
                   : fmt::format("   {:<44}(processor time not shown: SOURCE_DATE_EPOCH is set)",
                                 "PROCESSOR TIME"));
  listing.line();
  listing.line(" END OF INERTC");
}

}  // namespace inertc
