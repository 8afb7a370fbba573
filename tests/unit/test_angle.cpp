// One rounding of angles: the deck writer's DDMMSSsssss fields and the listing's DD MM SS.sssss
// columns come from the same split, so they agree on every digit and on the hemisphere of a
// value that rounds to zero.

#include <catch2/catch.hpp>
#include <cmath>
#include <sstream>
#include <string>

#include "inertc/deck/angle.hpp"
#include "inertc/deck/card.hpp"
#include "inertc/deck/deck_writer.hpp"
#include "inertc/report/format.hpp"

using namespace inertc;

namespace {

double radians(int d, int m, double s) {
  return (d + m / 60.0 + s / 3600.0) * M_PI / 180.0;
}

/// The latitude and longitude fields (digits and letter) of the `*80*` card the writer makes for
/// a station at (lat, lon).
std::pair<std::string, std::string> written(double lat, double lon) {
  Deck d;
  d.title = "ANGLES";
  Station s;
  s.ssn = 1;
  s.name = "A";
  s.latitude = lat;
  s.longitude = lon;
  d.network.stations = {s};
  std::istringstream in(deck_text(d));
  std::string line;
  std::getline(in, line);  // *AA*
  std::getline(in, line);
  const Card card(line, 2);
  using f = layout::station;
  return {std::string(card.text(f::kLatitude)) + std::string(card.text(f::kLatitudeHemisphere)),
          std::string(card.text(f::kLongitude)) + std::string(card.text(f::kLongitudeHemisphere))};
}

/// The listing's `DD MM SS.sssss H` as a card field: degrees zero-padded to `degree_digits`,
/// then minutes, seconds and their decimals without the point, then the letter.
std::string as_card(const std::string& text, int degree_digits) {
  std::istringstream in(text);
  std::string degrees, minutes, seconds, letter;
  in >> degrees >> minutes >> seconds >> letter;
  std::string out(static_cast<std::size_t>(degree_digits) - degrees.size(), '0');
  out += degrees + minutes;
  for (char c : seconds)
    if (c != '.') out += c;
  return out + letter;
}

}  // namespace

TEST_CASE("Angles: -0 has no hemisphere of its own, on a card and in the listing", "[angle]") {
  CHECK_FALSE(to_dms(-0.0).negative);
  CHECK_FALSE(to_dms(-1e-13).negative);  // rounds to 0.00000": a sum's leftover, not a side
  CHECK(to_dms(-1e-10).negative);        // 2e-5": south
  const auto [lat, lon] = written(-0.0, -0.0);
  CHECK(lat == "00000000000N");
  CHECK(lon == "000000000000E");
  CHECK(latitude_dms(-0.0) == " 0 00 00.00000 N");
  CHECK(longitude_dms(-0.0) == "  0 00 00.00000 E");
}

TEST_CASE("Angles: 59.999995\" and more carries into the minute, less does not", "[angle]") {
  // 10 59 59.999996 is 10 59 59.99999|6: rounds up to 11 00 00.00000.
  const Dms up = to_dms(radians(10, 59, 59.999996));
  CHECK(up.degrees == 11);
  CHECK(up.minutes == 0);
  CHECK(up.seconds == 0);
  CHECK(up.seconds_fraction == 0);
  CHECK(card_angle_digits(up, 2) == "11000000000");
  const Dms stays = to_dms(radians(10, 59, 59.99999));
  CHECK(card_angle_digits(stays, 2) == "10595999999");
  CHECK(card_angle_digits(to_dms(radians(179, 59, 59.999996)), 3) == "180000000000");
  CHECK(written(radians(10, 59, 59.999996), -radians(0, 59, 59.999996)) ==
        std::pair<std::string, std::string>{"11000000000N", "001000000000W"});
}

TEST_CASE("Angles: the card and the listing show the same digits and letter", "[angle]") {
  for (const double v :
       {0.0, -0.0, 1e-13, -1e-13, -1e-10, radians(32, 40, 7.39636), -radians(32, 40, 7.39636),
        radians(10, 59, 59.999996), -radians(0, 59, 59.999996), radians(45, 30, 15.5),
        radians(89, 59, 59.99999), -radians(0, 0, 0.000004), radians(0, 0, 0.000006)}) {
    INFO(v);
    const auto [lat, lon] = written(v, 2 * v);
    CHECK(lat == as_card(latitude_dms(v), 2));
    CHECK(lon == as_card(longitude_dms(2 * v), 3));
  }
}
