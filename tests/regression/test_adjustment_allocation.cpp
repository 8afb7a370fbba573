// The allocation paths of the adjustment: `*AL*` control records that
// spell out the allocation of `*AS* DCA` give the same adjustment, and `OFF` removes a
// category's terms, as a `*PW*` pinning it to zero does. The decks go through the reader.

#include <catch2/catch.hpp>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "inertc/adjustment/adjustment.hpp"
#include "inertc/deck/deck_reader.hpp"
#include "support/deck_cards.hpp"
#include "support/deck_edits.hpp"
#include "support/truth_decks.hpp"

using namespace inertc;
using namespace inertc::test;

namespace {

void check_identical(const AdjustmentResult& a, const AdjustmentResult& b) {
  REQUIRE(a.unknown_count() == b.unknown_count());
  REQUIRE(a.observation_count() == b.observation_count());
  CHECK(std::abs(a.vtpv - b.vtpv) <= 1e-12 * a.vtpv);
  for (int k = 0; k < a.unknown_count(); ++k) {
    CHECK(std::abs(a.values[k] - b.values[k]) <= 1e-12 * a.standard_deviations[k]);
    CHECK(std::abs(a.standard_deviations[k] - b.standard_deviations[k]) <=
          1e-12 * a.standard_deviations[k]);
  }
}

}  // namespace

TEST_CASE("*AL* records spelling out DCA give the adjustment of *AS* DCA", "[allocation-paths]") {
  const Deck scheme_deck = read_deck(arizona_text());
  REQUIRE(scheme_deck.allocation_source == AllocationSource::Scheme);
  const ControlCards controls = controls_for(scheme_deck.allocation);
  // DCA's group 2 (per direction per day) goes back to an earlier set on every second leg of
  // a day with several runs: the cards reuse numbers, not only NEW.
  CHECK(controls.reuses > 0);
  // Leg 5 (data/arizona.truth.json: S1 set 2 is legs 3-6, S2 set 3 is legs 3 and 5, S3 per leg).
  CHECK(controls.cards[4] == control({"", "3", "NEW", "", "3", "NEW", "3", "3", "NEW"}));
  const Deck control_deck = read_deck(with_controls(arizona_text(), controls));
  REQUIRE(control_deck.allocation_source == AllocationSource::Controls);
  for (int c = 0; c < kCategories; ++c)
    CHECK(control_deck.allocation.count(c) == scheme_deck.allocation.count(c));
  check_identical(adjust(scheme_deck), adjust(control_deck));
}

TEST_CASE("OFF removes a category's terms", "[allocation-paths]") {
  // S9 left out: the nine-letter code of DCA with '-' for S9, as *AS* and as *AL* OFF.
  const std::string off_code = "DCADCACC-";
  const Deck dca = read_deck(arizona_text());
  const Deck off_scheme = read_deck(with_scheme(arizona_text(), off_code));
  const Deck off_controls =
      read_deck(with_controls(arizona_text(), controls_for(off_scheme.allocation)));
  CHECK(off_scheme.allocation.count(8) == 0);
  CHECK(off_controls.allocation.count(8) == 0);
  const AdjustmentResult full = adjust(dca);
  const AdjustmentResult off = adjust(off_scheme);
  CHECK(off.unknown_count() == full.unknown_count() - dca.allocation.count(8));
  CHECK(off.observation_count() == full.observation_count());
  check_identical(off, adjust(off_controls));
  // No observation row involves an S9 unknown any more.
  for (const Observation& o : off.observations)
    if (o.kind == ObservationKind::InertialDifference && o.component == Component::Elevation)
      CHECK(o.parameters[2] < 0);

  SECTION("the same as a *PW* pinning every S9 to zero") {
    // A direct observation S9 = 0 with sd sigma_p adds (s9 / sigma_p)^2 to V'PV; as sigma_p
    // goes to 0 the adjustment tends to the one without S9, the differences being of relative
    // order eps = (sigma_p / sd(S9))^2 (sd(S9) free, ~1e-5 m/s): with sigma_p = 1e-12 m/s,
    // eps <= 1e-12 (checked below), so what remains is rounding in a matrix whose scaled
    // condition is unchanged. Tolerances: 1e-9 relative in V'PV, 1e-6 sd in the unknowns.
    const double sigma_p = 1e-12;
    double smallest_sd = INFINITY;
    for (int k = 1; k <= dca.allocation.count(8); ++k)
      smallest_sd = std::min(smallest_sd, full.standard_deviations[full.unknowns.parameter(8, k)]);
    REQUIRE(sigma_p / smallest_sd < 1e-6);
    const Deck pinned = read_deck(after_scheme(arizona_text(), {weight(9, "", "0.0", "1.0E-12")}));
    REQUIRE(pinned.weights.size() == 1);
    const AdjustmentResult p = adjust(pinned);
    CHECK(p.degrees_of_freedom == off.degrees_of_freedom);
    CHECK(std::abs(p.vtpv - off.vtpv) <= 1e-9 * off.vtpv);
    for (int k = 1; k <= dca.allocation.count(8); ++k)
      CHECK(std::abs(p.parameter_value(8, k)) <= 1e-6 * smallest_sd);
    for (int k = 0; k < off.unknowns.station_unknowns(); ++k)
      CHECK(std::abs(p.values[k] - off.values[k]) <= 1e-6 * off.standard_deviations[k]);
    for (int c = 0; c < 8; ++c)
      for (int k = 1; k <= off_scheme.allocation.count(c); ++k) {
        const int a = off.unknowns.parameter(c, k);
        const int b = p.unknowns.parameter(c, k);
        CHECK(std::abs(p.values[b] - off.values[a]) <= 1e-6 * off.standard_deviations[a]);
        CHECK(p.standard_deviations[b] == Approx(off.standard_deviations[a]).epsilon(1e-6));
      }
  }
}
