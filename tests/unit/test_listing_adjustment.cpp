// Listing sections 4-8 and the JSON of one adjustment, on the hand-computable deck of
// test_adjustment_hand.cpp (two stations, one leg A -> B -> A, every parameter off), whose
// closed-form solution gives the shifts, standard deviations and residuals independently.
#include <fmt/format.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <sstream>
#include <string>

#include "inertc/adjustment/adjustment.hpp"
#include "inertc/adjustment/adjustment_report.hpp"
#include "inertc/report/format.hpp"
#include "inertc/report/json_writer.hpp"
#include "inertc/report/listing_adjustment.hpp"
#include "inertc/results/run_results.hpp"
#include "network_builder.hpp"

using namespace inertc;
using namespace inertc::test;

namespace {

constexpr double kPhiA = 0.57, kLamA = -1.98, kHA = 350.0;
constexpr double kPrelim[3] = {0.571, -1.978, 420.0};  // B's preliminary position
constexpr double kShown[3][3] = {
    {0.57, -1.98, 350.0}, {0.5710001, -1.9780002, 420.3}, {0.5700004, -1.9799993, 349.9}};
constexpr double kS0 = 2.0;  // a-priori variance of unit weight

Deck hand_deck() {
  Deck deck;
  deck.title = "HAND DECK";
  deck.options.variance = kS0;
  deck.network.stations = {make_station(1, kPhiA, kLamA, kHA),
                           make_station(2, kPrelim[0], kPrelim[1], kPrelim[2])};
  deck.network.stations[0].name = "ALPHA";
  deck.network.stations[1].name = "BRAVO";
  deck.network.held = {make_held(1, 0.02)};
  Leg leg;
  leg.number = 7;
  leg.run = 1;
  leg.date = {1981, 3, 10};
  for (int r = 0; r < 3; ++r)
    leg.readings.push_back(make_reading(r == 1 ? ReadingKind::Mark : ReadingKind::Update,
                                        r == 1 ? 2 : 1, 600.0 * r, kShown[r][0], kShown[r][1],
                                        kShown[r][2]));
  deck.network.legs = {leg};
  build_runs(deck.network);
  deck.allocation = per_leg_allocation(1, kAllOff);
  return deck;
}

/// The closed form of one component c (see test_adjustment_hand.cpp): B = a + u and
/// Q(B) = 1/pA + 1/(p1 + p2), in radians (latitude, longitude) or metres.
struct ClosedForm {
  double b = 0.0;
  double sd_b = 0.0;
  double v1 = 0.0;
};

ClosedForm closed_form(const Ellipsoid& e, int c) {
  const auto radius = [&](double phi) {
    return c == 0   ? e.meridian_radius(phi)
           : c == 1 ? e.prime_vertical_radius(phi) * std::cos(phi)
                    : 1.0;
  };
  const double held_sd[3] = {0.001, 0.001, 0.02};
  const double a[3] = {kPhiA, kLamA, kHA};
  const double p1 = kS0 / std::pow(0.1 / radius(0.5 * (kShown[0][0] + kShown[1][0])), 2);
  const double p2 = kS0 / std::pow(0.1 / radius(0.5 * (kShown[1][0] + kShown[2][0])), 2);
  const double pA = kS0 / std::pow(held_sd[c] / radius(kPhiA), 2);
  const double d1 = kShown[1][c] - kShown[0][c];
  const double d2 = kShown[2][c] - kShown[1][c];
  const double u = (p1 * d1 - p2 * d2) / (p1 + p2);
  return {a[c] + u, std::sqrt(kS0 * (1.0 / pA + 1.0 / (p1 + p2))), u - d1};
}

std::string listing_of(const Deck& deck) {
  const RunResults results = compute_results(deck);
  std::ostringstream out;
  Listing listing(out, {deck.title, 0});
  write_listing(listing, deck, results, {.deck_text = {}, .print_times = false});
  write_end(listing, results.adjustments(), std::nullopt);
  return out.str();
}

}  // namespace

TEST_CASE("Adjusted station rows: shifts and sds in metres from the closed form", "[listing]") {
  const Deck deck = hand_deck();
  const AdjustmentResult result = adjust(deck);
  const std::vector<AdjustedStation> rows = adjusted_stations(deck, result);
  REQUIRE(rows.size() == 2);
  const AdjustedStation& b = rows[1];
  const Ellipsoid& e = deck.ellipsoid;
  const ClosedForm lat = closed_form(e, 0), lon = closed_form(e, 1), up = closed_form(e, 2);
  const double m = e.meridian_radius(lat.b);
  const double n_cos = e.prime_vertical_radius(lat.b) * std::cos(lat.b);
  CHECK(b.ssn == 2);
  CHECK_FALSE(b.held);
  CHECK(rows[0].held);
  CHECK(b.shift_north == Approx((lat.b - kPrelim[0]) * m).margin(1e-8));
  CHECK(b.shift_east == Approx((lon.b - kPrelim[1]) * n_cos).margin(1e-8));
  CHECK(b.shift_up == Approx(up.b - kPrelim[2]).margin(1e-8));
  CHECK(b.sd_north == Approx(lat.sd_b * m).epsilon(1e-9));
  CHECK(b.sd_east == Approx(lon.sd_b * n_cos).epsilon(1e-9));
  CHECK(b.sd_up == Approx(up.sd_b).epsilon(1e-9));
  // The first difference's residual in metres: V1 times M at the mid-latitude of its readings.
  const std::vector<ObservationReport> obs = observation_reports(deck, result);
  REQUIRE(obs.size() == 9);
  CHECK(obs[0].leg == 7);
  CHECK(obs[0].from == 1);
  CHECK(obs[0].to == 2);
  CHECK(obs[0].v ==
        Approx(lat.v1 * e.meridian_radius(0.5 * (kShown[0][0] + kShown[1][0]))).epsilon(1e-8));
  CHECK(obs[6].kind == ObservationKind::HeldCoordinate);
  CHECK_FALSE(obs[6].v_over_sd.has_value());  // a held coordinate alone: no redundancy
}

TEST_CASE("Sections 4-8 print in order with the closed-form numbers", "[listing]") {
  const Deck deck = hand_deck();
  const AdjustmentResult result = adjust(deck);
  const std::string text = listing_of(deck);
  std::size_t at = 0;
  for (const char* heading :
       {" 1. DECK SUMMARY", " 2. PARAMETER ALLOCATION", " 4. ITERATIONS", " 5. STATISTICS",
        " 6. ADJUSTED POSITIONS", " 7. SYSTEM PARAMETERS", " 8. RESIDUALS", "16. END"}) {
    const auto found = text.find(heading, at);
    CHECK(found != std::string::npos);
    if (found != std::string::npos) at = found;
  }
  CHECK(text.find("ADJUSTMENT CONVERGED") != std::string::npos);
  CHECK(text.find("NONE: EVERY CATEGORY IS LEFT OUT OF THE MODEL") != std::string::npos);
  CHECK(text.find("3. REORDERING") != std::string::npos);  // listed as not printed
  // n = 9, u = 6, DF = 3 (test_adjustment_hand.cpp).
  CHECK(text.find("ALL OBSERVATIONS (N)                                     9") !=
        std::string::npos);
  CHECK(text.find("DEGREES OF FREEDOM (DF = N - U)                          3") !=
        std::string::npos);
  // B's line: its closed-form latitude, longitude in DMS and elevation.
  const Ellipsoid& e = deck.ellipsoid;
  const ClosedForm lat = closed_form(e, 0), lon = closed_form(e, 1), up = closed_form(e, 2);
  const std::string b_line =
      fmt::format("{}  {}  {}", latitude_dms(lat.b), longitude_dms(lon.b), metres(up.b, 12, 4));
  CHECK(text.find(b_line) != std::string::npos);
  const std::string sd_text = metres(up.sd_b, 10, 4);
  CHECK(text.find(sd_text) != std::string::npos);
}

TEST_CASE("PRINT without RESIDUALS leaves section 8 out and says so", "[listing]") {
  Deck deck = hand_deck();
  deck.options.print = {PrintSection::Accuracy};
  const std::string text = listing_of(deck);
  CHECK(text.find("\n 8. RESIDUALS\n") == std::string::npos);  // no heading
  CHECK(text.find(" 8. RESIDUALS                               not asked for (PRINT=ACCURACY)") !=
        std::string::npos);
  CHECK(text.find(" 7. SYSTEM PARAMETERS") != std::string::npos);
}

TEST_CASE("The end names every section left out, with the reason of its entry", "[listing]") {
  const Deck deck = hand_deck();  // PRINT=RESIDUALS,ACCURACY by default, no *ST* record
  const std::string text = listing_of(deck);
  const auto end = text.find("16. END");
  REQUIRE(end != std::string::npos);
  const std::string tail = text.substr(end);
  CHECK(tail.find("10. CORRELATIONS OF THE SYSTEM PARAMETERS   not asked for "
                  "(PRINT=RESIDUALS,ACCURACY)") != std::string::npos);
  CHECK(tail.find("11. ALLOCATION STUDY                        no *ST* record in the deck") !=
        std::string::npos);
  CHECK(tail.find(" 8. ") == std::string::npos);
  CHECK(tail.find(" 9. ") == std::string::npos);
  CHECK(tail.find("not printed by this version") == std::string::npos);
}

TEST_CASE("The JSON document: shape, key order and the closed-form numbers", "[json]") {
  const Deck deck = hand_deck();
  const RunResults results = compute_results(deck);
  const AdjustmentResult& result = results.adjustment;
  const Json doc = results_json(deck, results, false);
  std::vector<std::string> keys;
  for (const auto& item : doc.items()) keys.push_back(item.key());
  CHECK(keys == std::vector<std::string>{"program", "version", "format_version", "deck",
                                         "adjustments", "warnings",
                                         "unobserved_stations"});  // no *ST*
  const Json& a = doc["adjustments"][0];
  CHECK(a["observations"] == 9);
  CHECK(a["unknowns"] == 6);
  CHECK(a["degrees_of_freedom"] == 3);
  CHECK(a["parameters"].empty());
  const Json& b = a["stations"][1];
  const ClosedForm lat = closed_form(deck.ellipsoid, 0), lon = closed_form(deck.ellipsoid, 1);
  CHECK(b["latitude_deg"].get<double>() == Approx(lat.b * 180 / std::numbers::pi).epsilon(1e-14));
  CHECK(b["longitude_deg"].get<double>() == Approx(lon.b * 180 / std::numbers::pi).epsilon(1e-14));
  CHECK(b["held"] == false);
  CHECK(a["residuals"][0]["leg"] == 7);
  CHECK(a["residuals"][6]["kind"] == "held_coordinate");
  CHECK(a["residuals"][6]["v_over_sd"].is_null());
  // Written with full precision: the text reads back to the same doubles.
  std::ostringstream out;
  write_json(out, doc);
  const Json back = Json::parse(out.str());
  CHECK(back["adjustments"][0]["vtpv"].get<double>() == result.vtpv);
  CHECK(back["adjustments"][0]["stations"][1]["sd_up_m"].get<double>() ==
        result.standard_deviations[5]);
}
