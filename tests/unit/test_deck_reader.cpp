// Valid decks written by hand; every expected value is computed here from the card text by
// hand (degrees + minutes/60 + seconds/3600, clock arithmetic, §4.3.1 set counting), never
// copied from the reader's output.

#include <catch2/catch.hpp>
#include <cmath>

#include "inertc/deck/card.hpp"
#include "inertc/deck/deck_reader.hpp"
#include "support/deck_cards.hpp"

using namespace inertc;
using namespace inertc::test;

namespace {

constexpr double kDeg = M_PI / 180.0;

double dms(double d, double m, double s) {
  return (d + m / 60.0 + s / 3600.0) * kDeg;
}

std::string up(int ssn, std::string_view time, std::string_view lat, std::string_view lon,
               std::string_view elev) {
  return reading("*UP*", ssn, time, lat, 'N', lon, 'W', elev);
}
std::string mk(int ssn, std::string_view time, std::string_view lat, std::string_view lon,
               std::string_view elev) {
  return reading("*MK*", ssn, time, lat, 'N', lon, 'W', elev);
}

// The main test deck: 4 known stations, 2 new points, 4 legs in 2 runs on 2 days.
std::vector<std::string> full_deck() {
  return {
      title("INERTC READER TEST"),                                                   // 1
      "# a comment line",                                                            // 2
      "",                                                                            // 3
      datum("NORTH AMERICAN DATUM-27 CLARKE 1866", "6378206400", "2949786982"),      // 4
      options("SDLAT=0.05 ORDER=RCM PRINT=ECHO,RESIDUALS T0=RUN"),                   // 5
      options("MAXITER=25"),                                                         // 6
      station(1, "FORT MCDOWELL", "32400739636", 'N', "114242994778", 'W', "104."),  // 7
      station(2, "GILA", "32450000000", 'N', "114300000000", 'W', "95.1"),           // 8
      station(3, "MESA", "33000012345", 'N', "112000000000", 'W', "88.43"),          // 9
      station(4, "SOUTH EAST", "00303000000", 'S', "000150000000", 'E', "-3.5"),     // 10
      held(1),                                                                       // 11
      held(3, "0.002", "0.003"),                                                     // 12
      scheme("DCA"),                                                                 // 13
      weight(1, "2", "1.5E-5", "1.0E-5"),                                            // 14
      study("AAA DCA"),                                                              // 15
      study("ALL96"),                                                                // 16
      leg(1, 1, "19810319", 'N', "FORWARD"),                                         // 17
      up(1, "08000000", "32400739636", "114242994778", "104.00"),                    // 18
      mk(100, "08150050", "32422000000", "114250000000", "-5.25"),                   // 19
      up(2, "08300000", "32450000000", "114300000000", "95.10"),                     // 20
      leg(2, 1, "19810319", 'S'),                                                    // 21
      up(2, "23500000", "32450000000", "114300000000", "95.10"),                     // 22
      mk(100, "23550000", "32422000100", "114250000100", "-5.20"),                   // 23
      mk(1, "00100000", "32400739636", "114242994778", "104.00"),                    // 24
      leg(3, 2, "19810320", 'E'),                                                    // 25
      up(1, "09000000", "32400739636", "114242994778", "104.00"),                    // 26
      mk(3, "09300000", "33000012345", "112000000000", "88.43"),                     // 27
      leg(4, 2, "19810320", 'W'),                                                    // 28
      up(3, "10000000", "33000012345", "112000000000", "88.43"),                     // 29
      mk(101, "10150000", "32500000000", "113000000000", "50.0"),                    // 30
      mk(1, "10300000", "32400739636", "114242994778", "104.00"),                    // 31
  };
}

}  // namespace

TEST_CASE("Deck reader: title, datum and options", "[deck_reader]") {
  const Deck deck = read_deck(deck_text(full_deck()));
  CHECK(deck.title == "INERTC READER TEST");
  CHECK(deck.ellipsoid_from_deck);
  CHECK(deck.ellipsoid.name() == "NORTH AMERICAN DATUM-27 CLARKE 1866");
  CHECK(deck.ellipsoid.a() == 6378206.4);
  CHECK(deck.ellipsoid.inverse_flattening() == Approx(294.9786982).epsilon(1e-15));

  const Options& o = deck.options;
  CHECK(o.sd_latitude == 0.05);
  CHECK(o.ordering == OrderingMethod::ReverseCuthillMcKee);
  CHECK(o.print == std::set<PrintSection>{PrintSection::Echo, PrintSection::Residuals});
  CHECK(o.t0 == TimeOrigin::Run);
  CHECK(o.max_iterations == 25);
  // Not given: the contract's defaults.
  CHECK(o.sd_longitude == 0.1);
  CHECK(o.sd_height == 0.1);
  CHECK(o.variance == 1.0);
  CHECK(o.converge == 0.0001);
  CHECK(o.alpha == 0.05);
  CHECK(o.model == ObservationModelKind::Challstrom);
  CHECK(o.explicit_keys == std::set<std::string>{"SDLAT", "ORDER", "PRINT", "T0", "MAXITER"});
  CHECK(o.is_default("SDLON"));
  CHECK(deck.option_cards ==
        std::vector<std::vector<std::string>>{
            {"SDLAT=0.05", "ORDER=RCM", "PRINT=ECHO,RESIDUALS", "T0=RUN"}, {"MAXITER=25"}});
}

TEST_CASE("Deck reader: every ORDER of the contract, and METIS and AUTO", "[deck_reader]") {
  const std::pair<const char*, OrderingMethod> orders[] = {
      {"BANKER", OrderingMethod::Banker}, {"RCM", OrderingMethod::ReverseCuthillMcKee},
      {"AMD", OrderingMethod::Amd},       {"NATURAL", OrderingMethod::Natural},
      {"METIS", OrderingMethod::Metis},   {"AUTO", OrderingMethod::Auto}};
  for (const auto& [word, method] : orders) {
    INFO(word);
    std::vector<std::string> cards = full_deck();
    cards[4] = options(std::string("ORDER=") + word);
    const Deck deck = read_deck(deck_text(cards));
    CHECK(deck.options.ordering == method);
    CHECK(deck.options.explicit_keys.count("ORDER") == 1);
  }
}

TEST_CASE("Option words: each value's card spelling names it, and nothing else does",
          "[deck_reader]") {
  for (const OrderingMethod m :
       {OrderingMethod::Banker, OrderingMethod::ReverseCuthillMcKee, OrderingMethod::Amd,
        OrderingMethod::Natural, OrderingMethod::Metis, OrderingMethod::Auto})
    CHECK(ordering_method_named(to_string(m)) == m);
  for (const SnoopMode m : {SnoopMode::Report, SnoopMode::Remove, SnoopMode::Off})
    CHECK(snoop_mode_named(to_string(m)) == m);
  for (const ExternalMethod m :
       {ExternalMethod::Auto, ExternalMethod::Exact, ExternalMethod::Bound})
    CHECK(external_method_named(to_string(m)) == m);
  for (const VarianceGrouping g :
       {VarianceGrouping::Off, VarianceGrouping::Component, VarianceGrouping::Direction,
        VarianceGrouping::Day, VarianceGrouping::Run})
    CHECK(variance_grouping_named(to_string(g)) == g);
  for (const char* word : {"banker", "AMD ", "", "CUTHILL", "REPORTS"}) {
    INFO(word);
    CHECK_FALSE(ordering_method_named(word).has_value());
    CHECK_FALSE(snoop_mode_named(word).has_value());
    CHECK_FALSE(external_method_named(word).has_value());
    CHECK_FALSE(variance_grouping_named(word).has_value());
  }
}

TEST_CASE("Deck reader: stations, angles, elevations and held sds", "[deck_reader]") {
  const Deck deck = read_deck(deck_text(full_deck()));
  const auto& st = deck.network.stations;
  REQUIRE(st.size() == 6);
  CHECK(st[0].ssn == 1);
  CHECK(st[0].name == "FORT MCDOWELL");
  CHECK(st[0].latitude == Approx(dms(32, 40, 7.39636)).margin(1e-15));
  CHECK(st[0].longitude == Approx(-dms(114, 24, 29.94778)).margin(1e-15));
  CHECK(st[0].longitude < 0.0);  // west is negative inside the program
  CHECK(st[0].elevation == 104.0);
  CHECK(st[1].latitude == Approx(32.75 * kDeg).margin(1e-15));
  CHECK(st[1].longitude == Approx(-114.5 * kDeg).margin(1e-15));
  CHECK(st[2].latitude == Approx(dms(33, 0, 0.12345)).margin(1e-15));
  CHECK(st[3].latitude == Approx(-dms(0, 30, 30)).margin(1e-15));
  CHECK(st[3].longitude == Approx(0.25 * kDeg).margin(1e-15));
  CHECK(st[3].elevation == -3.5);

  // Decimals of the elevation set the held elevation's default sd (Table 1).
  CHECK(st[0].elevation_decimals == 0);
  CHECK(st[1].elevation_decimals == 1);
  CHECK(st[2].elevation_decimals == 2);
  CHECK(st[0].elevation_precision() == 1.0);
  CHECK(st[1].elevation_precision() == 0.1);
  CHECK(st[2].elevation_precision() == 0.01);
  for (int i = 0; i < 4; ++i) CHECK(st[static_cast<std::size_t>(i)].known);

  const auto& held = deck.network.held;
  REQUIRE(held.size() == 2);
  CHECK(held[0].ssn == 1);
  CHECK_FALSE(held[0].sd_latitude.has_value());
  CHECK(held[0].latitude_sd() == 0.001);
  CHECK(held[0].longitude_sd() == 0.001);
  CHECK(held[0].elevation_sd(st[0]) == 1.0);
  CHECK(held[1].latitude_sd() == 0.002);
  CHECK(held[1].longitude_sd() == 0.003);
  CHECK_FALSE(held[1].sd_elevation.has_value());
  CHECK(held[1].elevation_sd(st[2]) == 0.01);
  CHECK(held[1].line == 12);
}

TEST_CASE("Deck reader: new points follow the known stations", "[deck_reader]") {
  const Deck deck = read_deck(deck_text(full_deck()));
  const auto& st = deck.network.stations;
  REQUIRE(st.size() == 6);
  CHECK(deck.network.known_station_count() == 4);
  CHECK(deck.network.new_station_count() == 2);
  CHECK(st[4].ssn == 100);
  CHECK_FALSE(st[4].known);
  CHECK(st[4].line == 19);  // its first reading, not the second one on line 23
  CHECK(st[4].latitude == Approx(dms(32, 42, 20)).margin(1e-15));
  CHECK(st[4].longitude == Approx(-dms(114, 25, 0)).margin(1e-15));
  CHECK(st[4].elevation == -5.25);
  CHECK(st[5].ssn == 101);
  CHECK(st[5].line == 30);
  CHECK(st[5].latitude == Approx(dms(32, 50, 0)).margin(1e-15));
}

TEST_CASE("Deck reader: legs, times and the midnight rule", "[deck_reader]") {
  const Deck deck = read_deck(deck_text(full_deck()));
  const auto& legs = deck.network.legs;
  REQUIRE(legs.size() == 4);
  const Leg& l1 = legs[0];
  CHECK(l1.number == 1);
  CHECK(l1.run == 1);
  CHECK(l1.date == CivilDate{1981, 3, 19});
  CHECK(l1.direction == Direction::North);
  CHECK(l1.remark == "FORWARD");
  REQUIRE(l1.readings.size() == 3);
  CHECK(l1.readings[0].kind == ReadingKind::Update);
  CHECK(l1.readings[1].kind == ReadingKind::Mark);
  CHECK(l1.readings[2].kind == ReadingKind::Update);  // closing update
  CHECK(l1.readings[0].clock == 8 * 3600.0);
  CHECK(l1.readings[1].clock == 8 * 3600.0 + 15 * 60.0 + 0.5);
  CHECK(l1.readings[1].time == 900.5);
  CHECK(l1.readings[2].time == 1800.0);
  CHECK(l1.readings[1].elevation == -5.25);
  CHECK(l1.readings[1].longitude == Approx(-dms(114, 25, 0)).margin(1e-15));

  // 23:50 -> 23:55 -> 00:10 the next day: 5 and 15 minutes.
  const Leg& l2 = legs[1];
  REQUIRE(l2.readings.size() == 3);
  CHECK(l2.direction == Direction::South);
  CHECK(l2.readings[0].clock == 23 * 3600.0 + 50 * 60.0);
  CHECK(l2.readings[2].clock == 600.0);
  CHECK(l2.readings[1].time == 300.0);
  CHECK(l2.readings[2].time == 1200.0);
  CHECK(l2.readings[1].latitude == Approx(dms(32, 42, 20.001)).margin(1e-15));
}

TEST_CASE("Deck reader: the midnight rule's 6-hour bound", "[deck_reader]") {
  auto cards = [](std::string_view second) {
    return deck_text(
        {title("MIDNIGHT"), station(1, "ONE", "32400739636", 'N', "114242994778", 'W', "104."),
         leg(1, 1, "19810319", 'N'), up(1, "23000000", "32400739636", "114242994778", "104."),
         mk(2, second, "32410000000", "114242994778", "100.")});
  };
  // 23:00:00 -> 04:59:59 is 5 h 59 min 59 s: the next day.
  const Deck deck = read_deck(cards("04595900"));
  CHECK(deck.network.legs[0].readings[1].time == 5 * 3600.0 + 59 * 60.0 + 59.0);
  // 23:00:00 -> 05:00:00 would be exactly 6 hours: not shorter, an error.
  try {
    (void)read_deck(cards("05000000"));
    FAIL("no error");
  } catch (const DeckError& e) {
    REQUIRE(e.diagnostics().size() == 1);
    CHECK(e.diagnostics()[0].line == 5);
    CHECK(e.diagnostics()[0].first_column == 15);
    CHECK(e.diagnostics()[0].last_column == 22);
  }
}

TEST_CASE("Deck reader: runs, days, directions and record counts", "[deck_reader]") {
  const Deck deck = read_deck(deck_text(full_deck()));
  const Network& net = deck.network;
  REQUIRE(net.runs.size() == 2);
  CHECK(net.runs[0].number == 1);
  CHECK(net.runs[0].legs == std::vector<std::size_t>{0, 1});
  CHECK(net.runs[0].day == CivilDate{1981, 3, 19});
  CHECK(net.runs[0].north_south);
  CHECK(net.runs[1].legs == std::vector<std::size_t>{2, 3});
  CHECK(net.runs[1].day == CivilDate{1981, 3, 20});
  CHECK_FALSE(net.runs[1].north_south);
  CHECK(net.day_count() == 2);
  CHECK(net.direction_day_count() == 4);  // N, S on the 19th; E, W on the 20th
  CHECK(net.direction_count() == 4);

  const RecordCounts expected{{"*AA*", 1}, {"*13*", 1}, {"*OP*", 2}, {"*80*", 4},
                              {"*FX*", 2}, {"*AS*", 1}, {"*PW*", 1}, {"*ST*", 2},
                              {"*LG*", 4}, {"*UP*", 5}, {"*MK*", 6}};
  CHECK(deck.record_counts == expected);
}

TEST_CASE("Deck reader: the run's day is the date of its first leg", "[deck_reader]") {
  // Run 1 starts late on the 19th; its reverse leg starts after midnight, dated the 20th.
  const std::string text = deck_text({
      title("RUN DAY"),
      station(1, "ONE", "32400739636", 'N', "114242994778", 'W', "104."),
      station(2, "TWO", "32450000000", 'N', "114242994778", 'W', "104."),
      leg(1, 1, "19810319", 'N'),
      up(1, "23000000", "32400739636", "114242994778", "104."),
      up(2, "23300000", "32450000000", "114242994778", "104."),
      leg(2, 1, "19810320", 'S'),
      up(2, "00300000", "32450000000", "114242994778", "104."),
      up(1, "01000000", "32400739636", "114242994778", "104."),
  });
  const Deck deck = read_deck(text);
  REQUIRE(deck.network.runs.size() == 1);
  CHECK(deck.network.runs[0].day == CivilDate{1981, 3, 19});
  CHECK(deck.network.legs[1].date == CivilDate{1981, 3, 20});
  CHECK(deck.network.day_count() == 1);
}

TEST_CASE("Deck reader: an *AS* allocation, parameter per leg", "[deck_reader]") {
  const Deck deck = read_deck(deck_text(full_deck()));
  CHECK(deck.allocation_source == AllocationSource::Scheme);
  CHECK(deck.scheme_text == "DCA");
  CHECK(deck.scheme == *SchemeCode::parse("DCA"));
  const Allocation& a = deck.allocation;
  REQUIRE(a.leg_count() == 4);
  // D for group 1 (S1, S4): one per day; legs 1-2 on the 19th, 3-4 on the 20th.
  // C for group 2 (S2 S5 S7 S8): per direction per day: N19, S19, E20, W20.
  // A for group 3 (S3 S6 S9): per leg.
  const int by_day[4] = {1, 1, 2, 2};
  const int by_leg[4] = {1, 2, 3, 4};
  for (std::size_t leg = 0; leg < 4; ++leg) {
    for (int c : {0, 3}) CHECK(a.parameter(leg, c) == by_day[leg]);
    for (int c : {1, 4, 6, 7}) CHECK(a.parameter(leg, c) == by_leg[leg]);
    for (int c : {2, 5, 8}) CHECK(a.parameter(leg, c) == by_leg[leg]);
  }
  CHECK(a.total() == 2 * 2 + 4 * 4 + 3 * 4);

  REQUIRE(deck.weights.size() == 1);
  CHECK(deck.weights[0].category == 0);
  CHECK(deck.weights[0].number == 2);
  CHECK(deck.weights[0].value == 1.5e-5);
  CHECK(deck.weights[0].sd == 1.0e-5);
  CHECK(deck.weights[0].before_leg == 0);
  CHECK(deck.weights[0].line == 14);
}

TEST_CASE("Deck reader: a nine-letter *AS* code leaves categories out", "[deck_reader]") {
  auto cards = full_deck();
  cards[12] = scheme("F-ADCACC-");
  cards[13] = weight(1, "", "0.0", "1.0E-5");  // every S1 parameter (F: just one)
  const Deck deck = read_deck(deck_text(cards));
  for (std::size_t leg = 0; leg < 4; ++leg) {
    CHECK(deck.allocation.parameter(leg, 0) == 1);
    CHECK_FALSE(deck.allocation.parameter(leg, 1).has_value());
    CHECK_FALSE(deck.allocation.parameter(leg, 8).has_value());
  }
  CHECK_FALSE(deck.weights[0].number.has_value());
}

TEST_CASE("Deck reader: study schemes add up, duplicates removed", "[deck_reader]") {
  const Deck deck = read_deck(deck_text(full_deck()));
  CHECK(deck.study_cards == std::vector<std::vector<std::string>>{{"AAA", "DCA"}, {"ALL96"}});
  // AAA is one of the 96 (at most two letters), DCA is not: 2 + 95.
  REQUIRE(deck.study.size() == 97);
  CHECK(deck.study[0] == *SchemeCode::parse("AAA"));
  CHECK(deck.study[1] == *SchemeCode::parse("DCA"));
}

TEST_CASE("Deck reader: defaults without *13*, *OP*, *AS* or *AL*", "[deck_reader]") {
  const std::string text = deck_text({
      title("DEFAULTS"),
      station(1, "ONE", "32400739636", 'N', "114242994778", 'W', "104."),
      leg(1, 1, "19810319", 'N'),
      up(1, "08000000", "32400739636", "114242994778", "104."),
      mk(5, "08100000", "32410000000", "114242994778", "104."),
      leg(2, 1, "19810319", 'S'),
      up(1, "09000000", "32400739636", "114242994778", "104."),
      mk(5, "09100000", "32410000000", "114242994778", "104."),
  });
  const Deck deck = read_deck(text);
  CHECK_FALSE(deck.ellipsoid_from_deck);
  CHECK(deck.ellipsoid.a() == 6378137.0);
  CHECK(deck.ellipsoid.inverse_flattening() == 298.257222101);
  CHECK(deck.options.explicit_keys.empty());
  CHECK(deck.options.print ==
        std::set<PrintSection>{PrintSection::Residuals, PrintSection::Accuracy});
  CHECK(deck.allocation_source == AllocationSource::Default);
  CHECK(deck.scheme == *SchemeCode::parse("AAA"));
  CHECK(deck.allocation.parameter(0, 4) == 1);
  CHECK(deck.allocation.parameter(1, 4) == 2);
  CHECK(deck.study.empty());
}

TEST_CASE("Deck reader: an *AL* allocation, parameter per leg", "[deck_reader]") {
  const std::string text = deck_text({
      title("ALLOCATION CONTROL"),                                               // 1
      station(1, "ONE", "32400739636", 'N', "114242994778", 'W', "104."),        // 2
      control({"NEW", "NEW", "OFF", "NEW", "NEW", "OFF", "NEW", "NEW", "NEW"}),  // 3
      leg(1, 1, "19810319", 'N'),                                                // 4
      up(1, "08000000", "32400739636", "114242994778", "104."),                  // 5
      mk(5, "08100000", "32410000000", "114242994778", "104."),                  // 6
      "      *AL*  NEW",                                                         // 7
      leg(2, 1, "19810319", 'S'),                                                // 8
      up(1, "09000000", "32400739636", "114242994778", "104."),                  // 9
      mk(5, "09100000", "32410000000", "114242994778", "104."),                  // 10
      control({"    1", "NEW", "NEW", "", "", "", "", "", ""}),                  // 11
      weight(3, "1", "0.0", "1.0E-12"),                                          // 12
      leg(3, 2, "19810320", 'E'),                                                // 13
      up(1, "09000000", "32400739636", "114242994778", "104."),                  // 14
      mk(5, "09100000", "32410000000", "114242994778", "104."),                  // 15
  });
  const Deck deck = read_deck(text);
  CHECK(deck.allocation_source == AllocationSource::Controls);
  REQUIRE(deck.controls.size() == 3);
  CHECK(deck.controls[0].before_leg == 0);
  CHECK(deck.controls[1].before_leg == 1);
  CHECK(deck.controls[2].before_leg == 2);
  CHECK(deck.controls[1].fields[0].kind == ControlField::Kind::New);  // right-justified NEW
  CHECK(deck.controls[1].fields[1].kind == ControlField::Kind::NoChange);
  CHECK(deck.controls[2].fields[0].kind == ControlField::Kind::Reuse);
  CHECK(deck.controls[2].fields[0].reuse == 1);
  const Allocation& a = deck.allocation;
  // S1: NEW, NEW, reuse 1.  S2: NEW, -, NEW.  S3: OFF, -, NEW.  S4: NEW throughout.
  CHECK(a.parameter(0, 0) == 1);
  CHECK(a.parameter(1, 0) == 2);
  CHECK(a.parameter(2, 0) == 1);
  CHECK(a.parameter(0, 1) == 1);
  CHECK(a.parameter(1, 1) == 1);
  CHECK(a.parameter(2, 1) == 2);
  CHECK_FALSE(a.parameter(0, 2).has_value());
  CHECK_FALSE(a.parameter(1, 2).has_value());
  CHECK(a.parameter(2, 2) == 1);
  CHECK_FALSE(a.parameter(2, 5).has_value());
  CHECK(a.count(0) == 2);
  CHECK(a.count(1) == 2);
  CHECK(a.count(2) == 1);
  CHECK(a.count(3) == 1);
  REQUIRE(deck.weights.size() == 1);
  CHECK(deck.weights[0].category == 2);
  CHECK(deck.weights[0].before_leg == 2);
  CHECK(deck.record_counts.at("*AL*") == 3);
}

TEST_CASE("Deck reader: CR LF line ends and blanks past column 80", "[deck_reader]") {
  auto cards = full_deck();
  cards[0] += std::string(80 - cards[0].size(), ' ') + "     ";
  std::string text;
  for (const auto& c : cards) text += c + "\r\n";
  const Deck deck = read_deck(text);
  CHECK(deck.title == "INERTC READER TEST");
  CHECK(deck.network.legs.size() == 4);
}

TEST_CASE("Card fields: typed access by column range", "[card]") {
  const Card card("    10*80*   1NAME", 7);
  CHECK(card.code() == "*80*");
  CHECK(card.text(11, 14) == "   1");
  CHECK(card.trimmed({15, 44, "name"}) == "NAME");
  CHECK(card.blank({45, 80, "rest"}));
  const auto ssn = read_integer(card, {11, 14, "SSN"}, Justify::Right, 1, 9999);
  REQUIRE(ssn.ok());
  CHECK(ssn.value() == 1);
  const auto bad = read_integer(card, {15, 18, "SSN"}, Justify::Right, 1, 9999);
  REQUIRE_FALSE(bad.ok());
  CHECK(bad.error().line == 7);
  CHECK(bad.error().record == "*80*");
  CHECK(bad.error().found == "NAME");
  CHECK(parse_number("1.5E-3") == 1.5e-3);
  CHECK_FALSE(parse_number("1.5X").has_value());
  CHECK_FALSE(parse_number("nan").has_value());
}

TEST_CASE("Card fields: angles, clock, decimals and tokens", "[card]") {
  const Card card(
      reading("*UP*", 12, "08150050", "32400739636", 'N', "114242994778", 'W', "-12.345", "REMARK"),
      3);
  const auto lat = read_angle(card, {24, 34, "latitude"}, 2, 90);
  REQUIRE(lat.ok());
  CHECK(lat.value() == Approx((32 + 40 / 60.0 + 7.39636 / 3600.0) * M_PI / 180.0).margin(1e-16));
  const auto clock = read_clock(card, {15, 22, "time"});
  REQUIRE(clock.ok());
  CHECK(clock.value() == 8 * 3600 + 15 * 60 + 0.5);
  const auto elev = read_explicit(card, {49, 57, "elevation"}, true);
  REQUIRE(elev.ok());
  CHECK(elev.value().value == -12.345);
  CHECK(elev.value().decimals == 3);
  CHECK_FALSE(read_explicit(card, {49, 57, "elevation"}, false).ok());  // unsigned field
  const auto tokens = card.tokens({58, 80, "remark"});
  REQUIRE(tokens.size() == 1);
  CHECK(tokens[0].text == "REMARK");
  CHECK(tokens[0].first == 58);
  CHECK(tokens[0].last == 63);

  // Right-justified integers may not have trailing blanks; either-justified ones may.
  const Card al("      *AL*3    ", 4);
  CHECK_FALSE(read_optional_integer(al, {11, 15, "S1"}, Justify::Right, 1, 9).ok());
  const auto k = read_optional_integer(al, {11, 15, "S1"}, Justify::Either, 1, 9);
  REQUIRE(k.ok());
  CHECK(k.value() == 3);
  CHECK(read_optional_integer(al, {16, 20, "S2"}, Justify::Either, 1, 9).value() == std::nullopt);

  // 90 degrees exactly is a latitude; one 1e-5 arc-second more is not.
  CHECK(read_angle(Card("90000000000", 1), {1, 11, "latitude"}, 2, 90).value() ==
        Approx(M_PI / 2).margin(1e-16));
  CHECK_FALSE(read_angle(Card("90000000001", 1), {1, 11, "latitude"}, 2, 90).ok());
  CHECK(read_angle(Card("180000000000", 1), {1, 12, "longitude"}, 3, 180).value() ==
        Approx(M_PI).margin(1e-16));
}
