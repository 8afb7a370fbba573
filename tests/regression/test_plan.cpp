// Survey planning (planner.hpp): the propagated figures of a plan against the adjustment of the
// same deck, and the planner's predicted FGCC classes against the surveys it simulates.

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "inertc/deck/deck_reader.hpp"
#include "inertc/results/planner.hpp"
#include "inertc/simulator/error_model.hpp"
#include "support/run_in_process.hpp"

using inertc::test::read_file;

namespace {

inertc::Deck arizona() {
  const std::string text = read_file(std::string(INERTC_DATA_DIR) + "/arizona.dat");
  return inertc::read_deck(std::string_view(text));
}

}  // namespace

TEST_CASE("A plan of a deck with readings has that deck's propagated figures", "[plan]") {
  const inertc::Deck deck = arizona();
  const inertc::RunResults adjusted = inertc::compute_results(deck);
  const inertc::PlannedSurvey planned = inertc::plan_survey(deck, {});
  REQUIRE(planned.results.plan.has_value());
  CHECK(planned.results.plan->readings_given);
  const auto& a = adjusted.accuracy.lines;
  const auto& p = planned.results.accuracy.lines;
  REQUIRE(a.size() == p.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    CHECK(p[i].accuracy.sd == Approx(a[i].accuracy.sd).epsilon(1e-9));
  CHECK(planned.results.accuracy.summary->propagated.accuracy.denominator ==
        Approx(adjusted.accuracy.summary->propagated.accuracy.denominator).epsilon(1e-9));
}

TEST_CASE("Noise-free readings give the design's figures to the linearisation's level", "[plan]") {
  // The partials of eq. 3.2 are evaluated at the solution: the preliminary positions and zero
  // parameters for noise-free readings, the adjusted ones for real readings. The propagated
  // standard deviations differ by that (parameters of order 1e-4, shifts of centimetres).
  const inertc::Deck deck = arizona();
  const inertc::RunResults adjusted = inertc::compute_results(deck);
  const inertc::Deck noise_free = inertc::noise_free_readings(deck);
  const inertc::RunResults design = inertc::compute_results(noise_free);
  CHECK(design.adjustment.vtpv == Approx(0.0).margin(1e-12));
  const auto& a = adjusted.accuracy.lines;
  const auto& d = design.accuracy.lines;
  REQUIRE(a.size() == d.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i)
    worst = std::max(worst, std::abs(d[i].accuracy.sd / a[i].accuracy.sd - 1.0));
  CHECK(worst < 5e-3);
  for (const auto& line : d) CHECK(line.accuracy.shift == Approx(0.0).margin(1e-6));
}

TEST_CASE("The classes the planner predicts are reached as often in its simulations", "[plan]") {
  // Ideal errors: the shifts are the adjustment's own errors, normal with the propagated sd.
  // The predicted probability is Šidák's product over the lines, a lower bound: the share of
  // simulated surveys must not fall below it by more than the binomial sampling error.
  inertc::PlanRequest request;
  request.simulations = 60;
  request.seed = 100;
  const inertc::PlannedSurvey planned = inertc::plan_survey(arizona(), request);
  const inertc::SurveyPlan& plan = *planned.results.plan;
  REQUIRE(plan.simulations.size() == 60);
  for (const auto& s : plan.simulations) CHECK(s.converged);
  const double n = 60.0;
  bool some_class_in_doubt = false;
  for (const auto& c : plan.classes) {
    const double share = c.surveys / n;
    const double sd = std::sqrt(std::max(c.predicted * (1.0 - c.predicted), 0.01) / n);
    INFO(c.fgcc_class.words() << ": predicted " << c.predicted << ", simulated " << share);
    CHECK(share >= c.predicted - 3.0 * sd);
    if (c.predicted == 0.0) CHECK(c.surveys == 0);  // the propagated minimum falls short
    if (c.predicted > 0.05 && c.predicted < 0.95) some_class_in_doubt = true;
    // A lower bound but not a loose one: the lines' shifts are only weakly correlated.
    CHECK(share <= c.predicted + 3.0 * sd + 0.15);
  }
  CHECK(some_class_in_doubt);  // the test says something: one class is neither sure nor out
}

TEST_CASE("inertc --plan prints the plan section and writes the JSON plan", "[plan]") {
  const auto json = std::filesystem::temp_directory_path() / "inertc_plan.json";
  const auto run = inertc::test::run_process("SOURCE_DATE_EPOCH=0 " + inertc::test::kInertcCommand +
                                             " --plan --simulate 3 --errors thesis '" +
                                             std::string(INERTC_DATA_DIR) +
                                             "/arizona.dat' --json '" + json.string() + "'");
  REQUIRE(run.exit_code == 0);
  CHECK(run.out.find("SURVEY PLAN") != std::string::npos);
  CHECK(run.out.find("SIMULATED SURVEYS: 3, ERROR MODEL thesis") != std::string::npos);
  const auto j = nlohmann::json::parse(read_file(json));
  std::filesystem::remove(json);
  CHECK(j["plan"]["simulations"].size() == 3);
  CHECK(j["plan"]["fgcc_class"] == "THIRD ORDER CLASS I");
  CHECK(j["plan"]["min_ratio_propagated"].get<double>() > 10000.0);
  const auto usage = inertc::test::run_process(inertc::test::kInertcCommand + " --simulate 3 '" +
                                               std::string(INERTC_DATA_DIR) + "/arizona.dat'");
  CHECK(usage.exit_code == 64);  // --simulate needs --plan
}

namespace {

// data/arizona.dat with the position (columns 24-57) of every *MK* card blanked: a plan as a
// surveyor writes it before the survey, with the stations, legs and times only.
std::string blank_marks(const std::string& deck) {
  std::string out;
  std::size_t start = 0;
  while (start < deck.size()) {
    std::size_t end = deck.find('\n', start);
    if (end == std::string::npos) end = deck.size();
    std::string line = deck.substr(start, end - start);
    if (line.size() >= 57 && line.compare(6, 4, "*MK*") == 0) line.replace(23, 34, 34, ' ');
    out += line + '\n';
    start = end + 1;
  }
  return out;
}

}  // namespace

TEST_CASE("A plan whose marks leave their positions blank is the noise-free design", "[plan]") {
  const std::string text = read_file(std::string(INERTC_DATA_DIR) + "/arizona.dat");
  const std::string blanked = blank_marks(text);
  REQUIRE(blanked != text);
  const inertc::Deck planned_deck = inertc::read_deck(std::string_view(blanked));
  int blank = 0;
  for (const auto& leg : planned_deck.network.legs)
    for (const auto& r : leg.readings) blank += r.has_coordinates ? 0 : 1;
  CHECK(blank > 400);  // every *MK* of the 36 legs
  const inertc::PlannedSurvey planned = inertc::plan_survey(planned_deck, {});
  REQUIRE(planned.results.plan.has_value());
  CHECK_FALSE(planned.results.plan->readings_given);
  // The second way: the original deck's readings replaced by its stations' positions, adjusted
  // as an ordinary deck. The blanked cards carry nothing else, so the figures are the same.
  const inertc::Deck noise_free = inertc::noise_free_readings(arizona());
  const inertc::RunResults design = inertc::compute_results(noise_free);
  const auto& p = planned.results.accuracy.lines;
  const auto& d = design.accuracy.lines;
  REQUIRE(p.size() == d.size());
  for (std::size_t i = 0; i < p.size(); ++i)
    CHECK(p[i].accuracy.sd == Approx(d[i].accuracy.sd).epsilon(1e-12));

  // The listing names the weakest line by its stations' numbers, as section 9 does. `--plan`
  // alone: no simulations, the ideal error model, seed 1 (as parse_command_line fills it in).
  inertc::AdjustmentRequest plan;
  plan.plan = inertc::PlanRequest{0, inertc::error_model_by_name("ideal"), 1};
  const auto run = inertc::test::run_in_process(blanked, plan);
  CHECK(run.exit_code == 0);
  const auto& weakest = design.accuracy.lines[design.accuracy.summary->propagated.line].line;
  const std::string names = "LINE " +
                            std::to_string(noise_free.network.stations[weakest.from].ssn) + " - " +
                            std::to_string(noise_free.network.stations[weakest.to].ssn);
  CHECK(run.out.find("MINIMUM LENGTH RELATIVE ACCURACY BY ERROR PROPAGATION") != std::string::npos);
  CHECK(run.out.find(names) != std::string::npos);

  // Without --plan the same deck is an error at every blanked card: line and columns 24-57.
  const auto adjust = inertc::test::run_in_process(blanked);
  CHECK(adjust.exit_code == 2);
  CHECK(adjust.out.empty());
  CHECK(adjust.err.find("deck line 36, columns 24-57 (*MK* latitude, longitude and elevation): "
                        "expected the reading's position (blank only in a plan, inertc --plan)") !=
        std::string::npos);
}

TEST_CASE("A plan cannot make the reading of a station without *80* coordinates", "[plan]") {
  // Station 1002's *80* card removed: its readings make it a new point, which a blank reading
  // cannot position.
  std::string text = blank_marks(read_file(std::string(INERTC_DATA_DIR) + "/arizona.dat"));
  std::string out;
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t end = text.find('\n', start);
    const std::string line = text.substr(start, end - start);
    if (!(line.compare(6, 8, "*80*1002") == 0)) out += line + '\n';
    start = end + 1;
  }
  const inertc::Deck deck = inertc::read_deck(std::string_view(out));
  try {
    inertc::require_reading_coordinates(deck, true);
    FAIL("no deck error");
  } catch (const inertc::DeckError& e) {
    REQUIRE(!e.diagnostics().empty());
    for (const auto& d : e.diagnostics()) {
      CHECK(d.expected.find("station 1002 has no *80* record to plan it from") !=
            std::string::npos);
      CHECK(d.first_column == 24);
      CHECK(d.last_column == 57);
    }
  }
  CHECK_NOTHROW(inertc::require_reading_coordinates(
      inertc::read_deck(
          std::string_view(blank_marks(read_file(std::string(INERTC_DATA_DIR) + "/arizona.dat")))),
      true));
}
