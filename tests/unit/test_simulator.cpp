#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "inertc/deck/deck_writer.hpp"
#include "inertc/simulator/simulator.hpp"
#include "support/thesis_tables.hpp"

using namespace inertc;

namespace {

SimulationOptions arizona_options(std::uint64_t seed = 1981) {
  SimulationOptions o;
  o.seed = seed;
  return o;
}

SimulationOptions noiseless_without_parameters() {
  SimulationOptions o = arizona_options();
  o.noise = 0.0;
  o.truth_scheme = *SchemeCode::parse("---------");
  o.truth_scheme_text = "---------";
  return o;
}

const Station& find(const std::vector<Station>& stations, int ssn) {
  for (const auto& s : stations)
    if (s.ssn == ssn) return s;
  throw std::runtime_error("no station " + std::to_string(ssn));
}

std::size_t difference_count(const Network& network) {
  std::size_t n = 0;
  for (const auto& leg : network.legs) n += leg.readings.size() - 1;
  return n;
}

/// Table 1 as transcribed in tests/data/table1.txt (tab-separated fields).
std::vector<std::vector<std::string>> table1() {
  std::ifstream in(INERTC_TEST_DATA_DIR "/table1.txt");
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> fields;
    std::istringstream s(line);
    for (std::string f; std::getline(s, f, '\t');) fields.push_back(f);
    rows.push_back(fields);
  }
  return rows;
}

/// "32", "40", "7.39636" -> "32400739636": the card's DDMMSSsssss, degrees `width` digits.
std::string card_angle(const std::string& d, const std::string& m, const std::string& s,
                       std::size_t width) {
  const auto point = s.find('.');
  const std::string whole = s.substr(0, point), fraction = s.substr(point + 1);
  REQUIRE(fraction.size() == 5);
  return std::string(width - d.size(), '0') + d + std::string(2 - m.size(), '0') + m +
         std::string(2 - whole.size(), '0') + whole + fraction;
}

std::string trimmed(std::string s) {
  s.erase(0, s.find_first_not_of(' '));
  s.erase(s.find_last_not_of(' ') + 1);
  return s;
}

}  // namespace

TEST_CASE("Arizona stations: Table 1's coordinates to the printed digits", "[simulator]") {
  // The simulator's deck and the three shipped ones.
  std::vector<std::string> texts{deck_text(simulate(arizona_options()).deck)};
  for (const char* name : {"arizona.dat", "arizona-calibration.dat", "arizona-study.dat"}) {
    std::ifstream file(std::string(INERTC_DATA_DIR) + "/" + name);
    std::ostringstream content;
    content << file.rdbuf();
    texts.push_back(content.str());
  }
  for (const std::string& text : texts) {
    std::map<int, std::string> cards;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);)
      if (line.size() > 10 && line.substr(6, 4) == "*80*")
        cards[std::stoi(line.substr(10, 4))] = line + std::string(80, ' ');
    const auto rows = table1();
    REQUIRE(rows.size() == 24);
    REQUIRE(cards.size() == 24);
    for (const auto& r : rows) {
      INFO(r[0]);
      REQUIRE(r.size() == 9);
      const std::string& card = cards.at(std::stoi(r[1]));
      CHECK(trimmed(card.substr(14, 30)) == r[0]);
      CHECK(card.substr(44, 11) == card_angle(r[2], r[3], r[4], 2));
      CHECK(card[55] == 'N');
      CHECK(card.substr(56, 12) == card_angle(r[5], r[6], r[7], 3));
      CHECK(card[68] == 'W');
      CHECK(trimmed(card.substr(69, 7)) == r[8]);
    }
  }
}

TEST_CASE("Arizona ellipsoid is NAD 27 / Clarke 1866 on a *13* card", "[simulator]") {
  const std::string text = deck_text(simulate(arizona_options()).deck);
  const auto at = text.find("*13*");
  REQUIRE(at != std::string::npos);
  CHECK(text.substr(at + 44, 20) == "63782064002949786982");
}

TEST_CASE("Arizona legs, runs and dates follow Table 2", "[simulator]") {
  const Network net = simulate(arizona_options()).deck.network;
  // Table 2: run dates (March 1981) and the West-East-West runs.
  const int days[18] = {19, 21, 21, 22, 22, 22, 24, 26, 27, 27, 27, 28, 28, 28, 29, 29, 29, 31};
  const std::set<int> east_west{1, 9, 10, 11, 12, 13, 14, 15, 16, 17};
  CHECK(net.legs.size() == 36);
  CHECK(net.runs.size() == 18);
  CHECK(net.day_count() == 9);
  CHECK(net.direction_day_count() == 18);
  CHECK(net.direction_count() == 4);
  CHECK(net.known_station_count() == 24);
  CHECK(net.new_station_count() == 0);
  for (int r = 1; r <= 18; ++r) {
    INFO("run " << r);
    const Leg& fwd = net.legs[2 * r - 2];
    const Leg& rev = net.legs[2 * r - 1];
    CHECK(fwd.number == 2 * r - 1);
    CHECK(rev.number == 2 * r);
    CHECK(fwd.run == r);
    CHECK(rev.run == r);
    CHECK(fwd.date == CivilDate{1981, 3, days[r - 1]});
    CHECK(rev.date == CivilDate{1981, 3, days[r - 1]});
    const bool ew = east_west.count(r) != 0;
    CHECK(fwd.direction == (ew ? Direction::East : Direction::North));
    CHECK(rev.direction == (ew ? Direction::West : Direction::South));
    CHECK(fwd.readings.front().ssn == 1001);
    CHECK(rev.readings.back().ssn == 1001);
    CHECK(fwd.readings.back().ssn == (ew ? 1013 : 2012));
    CHECK(rev.readings.front().ssn == (ew ? 1013 : 2012));
  }
  for (const Leg& leg : net.legs) {
    INFO("leg " << leg.number);
    CHECK(leg.readings.front().kind == ReadingKind::Update);
    CHECK(leg.readings.back().kind == ReadingKind::Update);
    // Every station of the line in order, one of them possibly twice in a row.
    std::vector<int> visited;
    for (std::size_t k = 0; k < leg.readings.size(); ++k) {
      if (k > 0 && k + 1 < leg.readings.size()) CHECK(leg.readings[k].kind == ReadingKind::Mark);
      if (visited.empty() || visited.back() != leg.readings[k].ssn)
        visited.push_back(leg.readings[k].ssn);
    }
    std::vector<int> line;
    if (leg.direction == Direction::East || leg.direction == Direction::West)
      for (int s = 1001; s <= 1013; ++s) line.push_back(s);
    else {
      line.push_back(1001);
      for (int s = 2002; s <= 2012; ++s) line.push_back(s);
    }
    if (leg.direction == Direction::West || leg.direction == Direction::South)
      std::reverse(line.begin(), line.end());
    CHECK(visited == line);
  }
}

TEST_CASE("Arizona observations give Appendix 1's degrees of freedom for all 96 schemes",
          "[simulator]") {
  const Network net = simulate(arizona_options()).deck.network;
  // 416 differences of the full legs plus the 29 repeat marks (data/README.md).
  REQUIRE(difference_count(net) == 445);
  REQUIRE(net.held.size() == 5);
  const auto rows = test::read_appendix1();
  REQUIRE(rows.size() == 96);
  int df_fff = 0;
  for (const auto& row : rows)
    if (row.code == "FFF") df_fff = row.df;
  REQUIRE(df_fff > 0);
  const int n = static_cast<int>(difference_count(net)) * 3 + 3 * static_cast<int>(net.held.size());
  for (const auto& row : rows) {
    INFO(row.code);
    const int parameters = allocate(*SchemeCode::parse(row.code), net).total();
    CHECK(parameters == 9 + df_fff - row.df);
    CHECK(n - (72 + parameters) == row.df);
  }
}

TEST_CASE("Held stations: three per line when free, every station for calibration", "[simulator]") {
  std::set<int> free_held;
  for (const auto& h : simulate(arizona_options()).deck.network.held) {
    free_held.insert(h.ssn);
    CHECK(!h.sd_latitude);  // blank on the card: the defaults of Table 1's note
    CHECK(!h.sd_elevation);
  }
  CHECK(free_held == std::set<int>{1001, 1007, 1013, 2007, 2012});
  SimulationOptions all = arizona_options();
  all.held = HeldMode::All;
  CHECK(simulate(all).deck.network.held.size() == 24);
}

TEST_CASE("Arizona field times are those of a helicopter survey", "[simulator]") {
  const Network net = simulate(arizona_options()).deck.network;
  std::map<int, double> first_of_day;
  for (const Leg& leg : net.legs) {
    INFO("leg " << leg.number);
    if (!first_of_day.count(leg.date.yyyymmdd()))
      first_of_day[leg.date.yyyymmdd()] = leg.readings.front().clock;
    for (std::size_t k = 1; k < leg.readings.size(); ++k) {
      const Reading& a = leg.readings[k - 1];
      const Reading& b = leg.readings[k];
      const double dt = b.clock - a.clock;
      CHECK(b.time == Approx(b.clock - leg.readings.front().clock));
      if (a.ssn == b.ssn) {
        CHECK(dt == 120.0);  // repeat mark after a further zero-velocity stop
      } else {
        // 3.6 to 12 km at 100 km/h with a 30 s ZUPT every 4 minutes, plus the stops.
        CHECK(dt > 3.0 * 60.0);
        CHECK(dt < 12.0 * 60.0);
      }
    }
    CHECK(leg.readings.back().clock < 20.0 * 3600.0);
  }
  CHECK(first_of_day.size() == 9);
  for (const auto& [day, clock] : first_of_day) CHECK(clock == 8.0 * 3600.0);
  // The reverse leg starts after a short stop at the far end.
  for (std::size_t i = 0; i + 1 < net.legs.size(); i += 2)
    CHECK(net.legs[i + 1].readings.front().clock - net.legs[i].readings.back().clock == 300.0);
}

TEST_CASE("Without parameters or noise the readings show the true differences", "[simulator]") {
  const Simulation sim = simulate(noiseless_without_parameters());
  CHECK(sim.truth.parameters.empty());
  for (const Leg& leg : sim.deck.network.legs) {
    const Station& start = find(sim.deck.network.stations, leg.readings.front().ssn);
    CHECK(leg.readings.front().latitude == start.latitude);
    CHECK(leg.readings.front().longitude == start.longitude);
    CHECK(leg.readings.front().elevation == start.elevation);
    for (std::size_t k = 1; k < leg.readings.size(); ++k) {
      const Station& a = find(sim.truth.stations, leg.readings[k - 1].ssn);
      const Station& b = find(sim.truth.stations, leg.readings[k].ssn);
      CHECK(leg.readings[k].latitude - leg.readings[k - 1].latitude ==
            Approx(b.latitude - a.latitude).margin(1e-14));
      CHECK(leg.readings[k].longitude - leg.readings[k - 1].longitude ==
            Approx(b.longitude - a.longitude).margin(1e-14));
      CHECK(leg.readings[k].elevation - leg.readings[k - 1].elevation ==
            Approx(b.elevation - a.elevation).margin(1e-9));
    }
  }
}

TEST_CASE("The reading noise has the requested standard deviation", "[simulator]") {
  SimulationOptions o = noiseless_without_parameters();
  o.noise = 0.1;
  const Simulation sim = simulate(o);
  const Ellipsoid& e = sim.deck.ellipsoid;
  std::vector<double> errors;  // metres
  for (const Leg& leg : sim.deck.network.legs)
    for (std::size_t k = 1; k < leg.readings.size(); ++k) {
      const Station& a = find(sim.truth.stations, leg.readings[k - 1].ssn);
      const Station& b = find(sim.truth.stations, leg.readings[k].ssn);
      const double mid = 0.5 * (a.latitude + b.latitude);
      const Reading& r = leg.readings[k];
      const Reading& p = leg.readings[k - 1];
      errors.push_back((r.latitude - p.latitude - (b.latitude - a.latitude)) *
                       e.meridian_radius(mid));
      errors.push_back((r.longitude - p.longitude - (b.longitude - a.longitude)) *
                       e.prime_vertical_radius(mid) * std::cos(mid));
      errors.push_back(r.elevation - p.elevation - (b.elevation - a.elevation));
    }
  REQUIRE(errors.size() == 1335);
  double sum = 0, sum2 = 0;
  for (double x : errors) sum += x, sum2 += x * x;
  const double mean = sum / errors.size();
  const double sd = std::sqrt(sum2 / errors.size() - mean * mean);
  // Standard error of the mean 0.1/sqrt(1335) = 0.0027 m; of the sd about 2 %.
  CHECK(std::abs(mean) < 0.011);
  CHECK(sd == Approx(0.1).epsilon(0.08));
}

TEST_CASE("Readings follow eq. 3.2 with the parameters of the truth file", "[simulator]") {
  SimulationOptions o = arizona_options();
  o.noise = 0.0;
  const Simulation sim = simulate(o);
  const auto truth = nlohmann::json::parse(truth_json(sim.truth));
  CHECK(truth["seed"] == 1981);
  CHECK(truth["scheme"] == "DCA");
  // DCA on Table 2: D 9 days, C 18 direction-days, A 36 legs.
  std::map<int, int> per_category;
  std::map<std::pair<int, int>, double> value;  // (leg number, category 1-9) -> S
  for (const auto& p : truth["parameters"]) {
    per_category[p["category"].get<int>()]++;
    for (int leg : p["legs"]) value[{leg, p["category"].get<int>()}] = p["value"].get<double>();
  }
  CHECK(per_category ==
        std::map<int, int>{
            {1, 9}, {2, 18}, {3, 36}, {4, 9}, {5, 18}, {6, 36}, {7, 18}, {8, 18}, {9, 36}});
  std::map<int, std::array<double, 3>> coordinates;
  for (const auto& s : truth["stations"])
    coordinates[s["ssn"].get<int>()] = {s["latitude"].get<double>(), s["longitude"].get<double>(),
                                        s["elevation"].get<double>()};
  for (const Leg& leg : sim.deck.network.legs) {
    std::array<double, 10> S{};
    for (int c = 1; c <= 9; ++c) S[c] = value.at({leg.number, c});
    const double t0 = leg.readings.front().clock;
    for (std::size_t k = 1; k < leg.readings.size(); ++k) {
      const Reading& ri = leg.readings[k - 1];
      const Reading& rj = leg.readings[k];
      const auto& i = coordinates.at(ri.ssn);
      const auto& j = coordinates.at(rj.ssn);
      const double ti = ri.clock - t0, tj = rj.clock - t0;
      const double dphi = j[0] - i[0], dlam = j[1] - i[1];
      // Eq. 3.2 written out afresh.
      const double lat = (1 + S[1]) * dphi + S[2] * dlam + S[3] * (tj * tj - ti * ti);
      const double lon = (1 + S[4]) * dlam + S[5] * dphi + S[6] * (tj * tj - ti * ti);
      const double h = (j[2] - i[2]) + S[7] * dphi + S[8] * dlam + S[9] * (tj - ti);
      CHECK(rj.latitude - ri.latitude == Approx(lat).margin(1e-14));
      CHECK(rj.longitude - ri.longitude == Approx(lon).margin(1e-14));
      CHECK(rj.elevation - ri.elevation == Approx(h).margin(1e-9));
    }
  }
}

TEST_CASE("True coordinates and parameters scatter as documented", "[simulator]") {
  const Simulation sim = simulate(arizona_options());
  const Ellipsoid& e = sim.deck.ellipsoid;
  for (const Station& t : sim.truth.stations) {
    const Station& p = find(sim.deck.network.stations, t.ssn);
    INFO(t.ssn);
    // N(0, 1 mm) and N(0, printed precision): beyond 5 sigma would be a bug, not bad luck.
    CHECK(std::abs(t.latitude - p.latitude) * e.meridian_radius(p.latitude) < 0.005);
    CHECK(std::abs(t.longitude - p.longitude) * e.prime_vertical_radius(p.latitude) *
              std::cos(p.latitude) <
          0.005);
    CHECK(t.latitude != p.latitude);
    CHECK(std::abs(t.elevation - p.elevation) < 5 * p.elevation_precision());
  }
  for (int c = 0; c < 9; ++c) {
    double sum = 0;
    int count = 0;
    for (const auto& p : sim.truth.parameters)
      if (p.category == c) sum += p.value, ++count;
    INFO("S" << c + 1);
    REQUIRE(count > 0);
    const double mean_error = sum / count - representative_parameters()[c];
    CHECK(std::abs(mean_error) < 4.0 * parameter_spreads()[c] / std::sqrt(count));
  }
}

TEST_CASE("The same seed gives the same deck, another seed another", "[simulator]") {
  const Simulation a = simulate(arizona_options(7)), b = simulate(arizona_options(7)),
                   c = simulate(arizona_options(8));
  CHECK(deck_text(a.deck) == deck_text(b.deck));
  CHECK(truth_json(a.truth) == truth_json(b.truth));
  CHECK(deck_text(a.deck) != deck_text(c.deck));
  CHECK(truth_json(a.truth) != truth_json(c.truth));
}

TEST_CASE("Box-Muller deviates are standard normal and reproducible", "[simulator]") {
  NormalSource x(42), y(42);
  double sum = 0, sum2 = 0;
  const int n = 100000;
  for (int i = 0; i < n; ++i) {
    const double v = x.next();
    CHECK(v == y.next());
    sum += v;
    sum2 += v * v;
  }
  CHECK(std::abs(sum / n) < 0.015);  // 4.7 standard errors
  CHECK(sum2 / n == Approx(1.0).epsilon(0.02));
}

TEST_CASE("Unknown courses are refused", "[simulator]") {
  SimulationOptions o;
  o.course = "nevada";
  CHECK_THROWS_AS(simulate(o), std::invalid_argument);
}

TEST_CASE("Undisturbed control: the truth is the published coordinates, the stream unchanged",
          "[simulator]") {
  SimulationOptions o = arizona_options(77);
  const Simulation disturbed = simulate(o);
  o.disturb_control = false;
  const Simulation exact = simulate(o);
  const Course course = arizona_course();
  REQUIRE(exact.truth.stations.size() == course.stations.size());
  for (std::size_t k = 0; k < course.stations.size(); ++k) {
    CHECK(exact.truth.stations[k].latitude == course.stations[k].latitude);
    CHECK(exact.truth.stations[k].longitude == course.stations[k].longitude);
    CHECK(exact.truth.stations[k].elevation == course.stations[k].elevation);
    CHECK(disturbed.truth.stations[k].latitude != course.stations[k].latitude);
  }
  REQUIRE(exact.truth.parameters.size() == disturbed.truth.parameters.size());
  for (std::size_t k = 0; k < exact.truth.parameters.size(); ++k)
    CHECK(exact.truth.parameters[k].value == disturbed.truth.parameters[k].value);
}
