// inertc-sim --truth-scheme NONE: readings without system-parameter errors, the deck a model
// without parameters can fit (the peer comparisons need one: a program without eq. 3.2 adjusts
// the coordinate differences alone). Checked against the simulated truth: the variance of unit
// weight of such a deck adjusted without parameters is 1 within its sampling error, the free
// stations lie within their standard deviations of the truth, and the same course drawn with
// the default truth scheme does not fit that model.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <string>

#include "inertc/adjustment/adjustment.hpp"
#include "inertc/deck/deck_reader.hpp"
#include "support/run_process.hpp"
#include "support/truth_decks.hpp"

using inertc::test::has;
using inertc::test::run_process;

namespace {

struct Simulated {
  std::string deck_text;
  inertc::Deck deck;
  inertc::Truth truth;
};

Simulated simulate(const std::string& options) {
  namespace fs = std::filesystem;
  const fs::path truth_file =
      fs::temp_directory_path() / ("inertc-none-truth-" + std::to_string(::getpid()) + ".json");
  const auto r = run_process(std::string("'") + INERTC_SIM_EXE + "' " + options + " --truth '" +
                             truth_file.string() + "'");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  Simulated s{r.out, inertc::read_deck(r.out), inertc::test::read_truth(truth_file.string())};
  fs::remove(truth_file);
  return s;
}

}  // namespace

TEST_CASE("inertc-sim --truth-scheme NONE draws readings that a model without parameters fits",
          "[sim][truth]") {
  const std::string course = "--course grid --lines 12 --seed 31 --scheme NONE";
  const Simulated none = simulate(course + " --truth-scheme NONE");
  CHECK(none.truth.scheme == "NONE");
  CHECK(none.truth.parameters.empty());
  // The deck's own command line says NONE, so that it regenerates the deck (a nine-dash code
  // would be read as an option), and its *AS* card leaves all nine parameters out.
  CHECK(has(none.deck_text, "--truth-scheme NONE "));
  CHECK(has(none.deck_text, " --scheme NONE"));
  CHECK(has(none.deck_text, "*AS*---------"));
  const auto again =
      run_process(std::string("'") + INERTC_SIM_EXE + "' " + course + " --truth-scheme NONE");
  CHECK(again.out == none.deck_text);

  const inertc::AdjustmentResult a = inertc::adjust(none.deck);
  REQUIRE(a.converged);
  CHECK(a.unknowns.parameter_unknowns() == 0);
  const double df = a.degrees_of_freedom;
  REQUIRE(df > 1000);
  // Under the simulation's model V'PV ~ chi-square(DF): its variance of unit weight has the
  // standard deviation sqrt(2 / DF) (0.034 here); 4 of them is a chance of 6e-5.
  INFO("DF " << df << ", variance of unit weight " << *a.variance_of_unit_weight);
  CHECK(std::abs(*a.variance_of_unit_weight - 1.0) < 4.0 * std::sqrt(2.0 / df));
  inertc::test::RatioSummary stations;
  stations.add(inertc::test::station_ratios(none.deck, a, none.truth));
  INFO(stations.count << " coordinates, RMS " << stations.rms() << ", largest "
                      << stations.largest);
  REQUIRE(stations.count > 150);
  CHECK(stations.largest < 4.5);
  // The RMS of n standard normal ratios has the standard deviation about 1 / sqrt(2n); the
  // ratios share observations, so the bounds are wide.
  CHECK(stations.rms() > 0.7);
  CHECK(stations.rms() < 1.3);

  // The same course with the default truth scheme (DCA): its parameters' errors, metres over a
  // leg, are far above the 0.1 m noise, and the model without them does not fit.
  const Simulated dca = simulate(course);
  CHECK(dca.truth.scheme == "DCA");
  CHECK_FALSE(dca.truth.parameters.empty());
  const inertc::AdjustmentResult b = inertc::adjust(dca.deck);
  INFO("DCA truth: variance of unit weight " << *b.variance_of_unit_weight);
  CHECK(*b.variance_of_unit_weight > 10.0);
}
