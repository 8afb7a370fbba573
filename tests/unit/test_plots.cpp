// The figure data of --plots as pure functions (figure_data.hpp): which legs and stations each
// figure holds, at which x, with which value, on the Arizona deck with hand-made parameter and
// station values, so that every number can be checked by hand; and the files written from them
// (plots.hpp). No gnuplot is run here.
#include <catch2/catch.hpp>
#include <fstream>
#include <sstream>
#include <string>

#include "inertc/deck/deck_reader.hpp"
#include "inertc/report/plots.hpp"
#include "support/truth_decks.hpp"

using namespace inertc;

namespace {

// Parameter k of category c has value 10 (c + 1) + k and standard deviation 2: its value / sd
// is known without the program.
std::vector<AdjustedParameter> hand_parameters(const Deck& deck) {
  std::vector<AdjustedParameter> out;
  for (int c = 0; c < kCategories; ++c)
    for (int k = 1; k <= deck.allocation.count(c); ++k) {
      AdjustedParameter p;
      p.category = c;
      p.number = k;
      p.value = 10.0 * (c + 1) + k;
      p.sd = 2.0;
      out.push_back(p);
    }
  return out;
}

const FigureTable& figure(const std::vector<FigureTable>& figures, const std::string& stem) {
  for (const FigureTable& f : figures)
    if (f.stem == stem) return f;
  FAIL("no figure " << stem);
  throw std::logic_error("unreachable");
}

double number(const CsvCell& cell) {
  if (const auto* n = std::get_if<long>(&cell)) return static_cast<double>(*n);
  return std::get<double>(cell);
}

}  // namespace

TEST_CASE("The first leg of a run is its forward leg, the other its reverse", "[plots]") {
  const Deck deck = test::arizona_deck();
  // data/arizona.dat: legs 1, 3, 5, ... are FORWARD, 2, 4, 6, ... REVERSE (their remarks).
  for (std::size_t leg = 0; leg < deck.network.legs.size(); ++leg)
    CHECK(is_forward_leg(deck.network, leg) == (leg % 2 == 0));
}

TEST_CASE("Figures 3-23: one per thesis figure, with value / sd of the parameter each leg uses",
          "[plots]") {
  const Deck deck = test::arizona_deck();  // scheme DCA: S1, S4 per day; drift per leg
  const std::vector<FigureTable> figures = parameter_figures(deck, hand_parameters(deck));
  REQUIRE(figures.size() == 21);
  for (int n = 3; n <= 23; ++n) CHECK(figures[n - 3].thesis_figure == n);
  CHECK(figures[0].stem == "fig03-s1-s4-scale");
  CHECK(figures[2].stem == "fig05-s1-scale-fwd-rev");
  CHECK(figures[5].stem == "fig08-s2-s5-s7-s8-misalignment");
  CHECK(figures[14].stem == "fig17-s3-s6-s9-drift");
  CHECK(figures[20].stem == "fig23-s9-drift-fwd-rev");

  const FigureTable& s1 = figure(figures, "fig04-s1-scale");
  REQUIRE(s1.series == std::vector<std::string>{"S1"});
  REQUIRE(s1.rows.size() == 36);  // every leg uses an S1 parameter
  // Leg 1 (run 1, 1981-03-19, the first day: S1 parameter 1): value 11, sd 2, at x = 1.
  CHECK(std::get<long>(s1.rows[0][3]) == 1);
  CHECK(number(s1.rows[0][2]) == 1.0);
  CHECK(number(s1.rows[0][10]) == Approx(11.0 / 2.0));
  // Leg 2, the reverse of run 1, half a run later, same day.
  CHECK(number(s1.rows[1][2]) == 1.5);
  CHECK(number(s1.rows[1][10]) == Approx(11.0 / 2.0));
  // Leg 3 (run 2, 1981-03-21, the second day: S1 parameter 2).
  CHECK(number(s1.rows[2][2]) == 2.0);
  CHECK(std::get<long>(s1.rows[2][7]) == 2);
  CHECK(number(s1.rows[2][10]) == Approx(12.0 / 2.0));
  // Leg 36 (run 18, 1981-03-31, the last day: the last S1 parameter).
  CHECK(number(s1.rows.back()[2]) == 18.5);
  CHECK(std::get<long>(s1.rows.back()[7]) == deck.allocation.count(0));

  const FigureTable& s3 = figure(figures, "fig19-s3-drift-fwd-rev");
  REQUIRE(s3.series == std::vector<std::string>{"S3 forward", "S3 reverse"});
  REQUIRE(s3.rows.size() == 36);
  // Forward rows first (legs 1, 3, ..., at their runs), then reverse (legs 2, 4, ...), both at
  // the run. Drift per leg (A): leg L uses S3 parameter L, value 30 + L.
  for (std::size_t i = 0; i < 18; ++i) {
    CHECK(std::get<std::string>(s3.rows[i][0]) == "S3 forward");
    CHECK(std::get<long>(s3.rows[i][3]) == static_cast<long>(2 * i + 1));
    CHECK(number(s3.rows[i][2]) == static_cast<double>(i + 1));
    CHECK(number(s3.rows[i][10]) == Approx((30.0 + 2 * i + 1) / 2.0));
    CHECK(std::get<std::string>(s3.rows[18 + i][0]) == "S3 reverse");
    CHECK(std::get<long>(s3.rows[18 + i][3]) == static_cast<long>(2 * i + 2));
    CHECK(number(s3.rows[18 + i][2]) == static_cast<double>(i + 1));
  }
  CHECK(s3.run_axis);
  CHECK(s3.y_label.find("standard deviation") != std::string::npos);
}

TEST_CASE("A category that no leg uses has no figure", "[plots]") {
  Deck deck = test::arizona_deck();
  deck.scheme = *SchemeCode::parse("DCADCA-CA");  // S7 off
  deck.allocation = allocate(deck.scheme, deck.network);
  const std::vector<FigureTable> figures = parameter_figures(deck, hand_parameters(deck));
  CHECK(figures.size() == 19);  // Figures 13 and 14 (S7) left out
  const FigureTable& all = figure(figures, "fig08-s2-s5-s7-s8-misalignment");
  CHECK(all.series == std::vector<std::string>{"S2", "S5", "S8"});
}

TEST_CASE("Figures 24-35: coordinate differences against the change from the first update",
          "[plots]") {
  const Deck deck = test::arizona_deck();
  // Shifts by hand: north 0.001 m times the SSN's last two digits, east minus that.
  const auto shifted = [&](const std::string& code, double factor) {
    SchemeStations s{code, {}};
    for (std::size_t i = 0; i < deck.network.stations.size(); ++i) {
      AdjustedStation a;
      a.index = i;
      a.ssn = deck.network.stations[i].ssn;
      a.latitude = deck.network.stations[i].latitude;
      a.longitude = deck.network.stations[i].longitude;
      a.shift_north = factor * 0.001 * (a.ssn % 100);
      a.shift_east = -factor * 0.001 * (a.ssn % 100);
      s.stations.push_back(a);
    }
    return s;
  };
  SECTION("one scheme: the four main figures") {
    const std::vector<FigureTable> figures = coordinate_figures(deck, {shifted("DCA", 1.0)});
    REQUIRE(figures.size() == 4);
    CHECK(figures[0].stem == "fig24-lat-diff-south-north");
    CHECK(figures[1].stem == "fig27-lon-diff-west-east");
    CHECK(figures[2].stem == "fig30-lat-diff-west-east");
    CHECK(figures[3].stem == "fig33-lon-diff-south-north");
    const FigureTable& f24 = figures[0];
    // The south-north legs read 1001 and 2002-2012: 12 stations, by increasing latitude.
    REQUIRE(f24.rows.size() == 12);
    CHECK(std::get<long>(f24.rows[0][1]) == 1001);
    CHECK(number(f24.rows[0][2]) == 0.0);
    // 2012 KOFA NORTH BASE 33 27 49.48687 N minus 1001 LANG 32 40 07.39636 N = 47' 42.09051".
    CHECK(std::get<long>(f24.rows.back()[1]) == 2012);
    CHECK(number(f24.rows.back()[2]) == Approx(47.0 + 42.09051 / 60.0).epsilon(1e-12));
    CHECK(number(f24.rows.back()[3]) == Approx(0.012));
    const FigureTable& f27 = figures[1];
    // The west-east legs read 1001-1013: 13 stations, 1013 STOVAL at 114 24 29.94778 W minus
    // 113 38 19.83475 W = 46' 10.11303" east.
    REQUIRE(f27.rows.size() == 13);
    CHECK(std::get<long>(f27.rows.back()[1]) == 1013);
    CHECK(number(f27.rows.back()[2]) == Approx(46.0 + 10.11303 / 60.0).epsilon(1e-12));
    CHECK(number(f27.rows.back()[3]) == Approx(-0.013));
    CHECK(number(figures[2].rows.back()[3]) == Approx(0.013));   // Figure 30: north shift
    CHECK(number(figures[3].rows.back()[3]) == Approx(-0.012));  // Figure 33: east shift
  }
  SECTION("six schemes: main figures and the auxiliary graphs of three each") {
    std::vector<SchemeStations> six;
    for (const char* code : {"AAA", "BBB", "CCC", "DDD", "EEE", "FFF"})
      six.push_back(shifted(code, 1.0 + static_cast<double>(six.size())));
    const std::vector<FigureTable> figures = coordinate_figures(deck, six);
    REQUIRE(figures.size() == 12);
    for (int i = 0; i < 12; ++i) CHECK(figures[i].thesis_figure == 24 + i);
    CHECK(figures[0].series.size() == 6);
    CHECK(figures[1].stem == "fig25-lat-diff-south-north-aaa-bbb-ccc");
    CHECK(figures[1].series == std::vector<std::string>{"AAA", "BBB", "CCC"});
    CHECK(figures[2].series == std::vector<std::string>{"DDD", "EEE", "FFF"});
    // FFF (factor 6) at 2012: 6 x 0.012 m.
    CHECK(number(figures[2].rows.back()[3]) == Approx(0.072));
  }
}

TEST_CASE("CSV quoting, gnuplot strings and the index page", "[plots]") {
  FigureTable f;
  f.stem = "fig99-test";
  f.thesis_figure = 3;
  f.title = "it's a \"title\"";
  f.caption = "a <caption> & more";
  f.x_label = "x (m)";
  f.y_label = "y (m)";
  f.columns = {"series", "x", "y"};
  f.series = {"a,b"};
  f.rows = {{std::string("a,b"), 1L, 0.1}, {std::string("a,b"), 2L, 1e-20}};
  CHECK(figure_csv(f) == "series,x,y\n\"a,b\",1,0.1\n\"a,b\",2,1e-20\n");
  const std::string script = gnuplot_script(f);
  CHECK(script.find("set title 'it''s a \"title\"' noenhanced") != std::string::npos);
  CHECK(script.find("set output 'fig99-test.svg'") != std::string::npos);
  CHECK(script.find("set output 'fig99-test.png'") != std::string::npos);
  CHECK(script.find("strcol(1) eq 'a,b' ? column(3)") != std::string::npos);
  const std::string html = index_html("T & T", {f}, std::nullopt);
  CHECK(html.find("a &lt;caption&gt; &amp; more") != std::string::npos);
  CHECK(html.find("<img src=\"fig99-test.png\"") != std::string::npos);
  CHECK(html.find("Figures 36-39") != std::string::npos);
  CHECK(html.find("Gregerson") != std::string::npos);
  const std::string skipped = index_html("T", {f}, std::string("gnuplot not found"));
  CHECK(skipped.find("<img") == std::string::npos);
  CHECK(skipped.find("gnuplot not found") != std::string::npos);
  CHECK(skipped.find("fig99-test.csv") != std::string::npos);
}
