#include "inertc/report/listing_plan.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "inertc/adjustment/accuracy.hpp"
#include "inertc/report/listing_accuracy.hpp"
#include "inertc/results/survey_plan.hpp"

namespace inertc {

namespace {

void write_design(Listing& listing, const Deck& deck, const AccuracyAnalysis& design,
                  const SurveyPlan& plan) {
  listing.line(
      " THE DESIGN: LINEAR ERROR PROPAGATION, WHICH NEEDS NO READINGS (THESIS 3.2, 3.3.3)");
  listing.line(
      plan.readings_given
          ? "   READINGS         THE DECK'S OWN (EVERY READING HAS COORDINATES)"
          : "   READINGS         NOISE-FREE: EACH SHOWS THE PRELIMINARY POSITION OF ITS STATION");
  if (!design.summary) {
    listing.line("   NO LINES BETWEEN DIRECTLY CONNECTED STATIONS OF KNOWN COORDINATES: NO RATIO");
    return;
  }
  const MinimumAccuracy& p = design.summary->propagated;
  const Line& line = design.lines[p.line].line;
  listing.line(
      fmt::format("   MINIMUM LENGTH RELATIVE ACCURACY BY ERROR PROPAGATION {:>12}   LINE {} - {}",
                  ratio_text(p.accuracy, kListingRatio), deck.network.stations[line.from].ssn,
                  deck.network.stations[line.to].ssn));
  listing.line(
      fmt::format("   FGCC ORDER AND CLASS BY ERROR PROPAGATION          {}", p.fgcc.words()));
  listing.line("   (SECTION 9 LISTS EVERY LINE; ITS SHIFTS ARE ZERO FOR NOISE-FREE READINGS)");
}

void write_simulations(Listing& listing, const SurveyPlan& plan) {
  const auto& sims = plan.simulations;
  listing.line();
  listing.line(fmt::format(" SIMULATED SURVEYS: {}, ERROR MODEL {}, SEEDS {} TO {}", sims.size(),
                           plan.error_model, sims.front().seed, sims.back().seed));
  int converged = 0, failed = 0, accepted = 0, tested = 0;
  std::vector<double> variances;
  std::vector<double> ratios;
  for (const SimulatedSurvey& s : sims) {
    if (!s.adjusted) {
      ++failed;
      continue;
    }
    if (!s.converged) continue;
    ++converged;
    if (s.variance_of_unit_weight) variances.push_back(*s.variance_of_unit_weight);
    if (s.chi_square_accepted) {
      ++tested;
      accepted += *s.chi_square_accepted ? 1 : 0;
    }
    if (s.min_ratio_shift && !s.min_ratio_shift->unbounded())
      ratios.push_back(s.min_ratio_shift->denominator);
  }
  listing.line(fmt::format("   ADJUSTED AND CONVERGED {:>6}   FAILED OR NOT CONVERGED {:>6}",
                           converged, static_cast<int>(sims.size()) - converged));
  if (!variances.empty()) {
    double mean = 0.0;
    for (double v : variances) mean += v;
    mean /= static_cast<double>(variances.size());
    const auto [lo, hi] = std::minmax_element(variances.begin(), variances.end());
    listing.line(
        fmt::format("   VARIANCE OF UNIT WEIGHT: MEAN {:.4f}, SMALLEST {:.4f}, LARGEST {:.4f}",
                    mean, *lo, *hi));
  }
  if (tested > 0)
    listing.line(fmt::format("   CHI-SQUARE TEST ACCEPTED IN {} OF {} SURVEYS ({:.1f} %)", accepted,
                             tested, 100.0 * accepted / tested));
  if (!ratios.empty()) {
    std::sort(ratios.begin(), ratios.end());
    listing.line(fmt::format("   MINIMUM RATIO BY LENGTH SHIFTS: WORST {}, MEDIAN {}, BEST {}",
                             ratio_text(RelativeAccuracy{ratios.front()}, kListingRatio),
                             ratio_text(RelativeAccuracy{ratios[ratios.size() / 2]}, kListingRatio),
                             ratio_text(RelativeAccuracy{ratios.back()}, kListingRatio)));
  }
  if (failed > 0)
    for (const SimulatedSurvey& s : sims)
      if (!s.adjusted) listing.line(fmt::format("   SEED {}: {}", s.seed, s.failure));
}

void write_classes(Listing& listing, const SurveyPlan& plan) {
  listing.line();
  listing.line(
      " FGCC ORDER AND CLASS REACHED OR BETTERED (BY THE SMALLER OF THE PROPAGATED AND THE SHIFT "
      "MINIMUM)");
  listing.line(
      "   PREDICTED: PRODUCT OVER THE LINES OF P(|SHIFT| <= LENGTH / A), SHIFTS NORMAL WITH THE "
      "PROPAGATED SD");
  listing.line("   (IDEAL ERRORS; A LOWER BOUND FOR CORRELATED LINES, SIDAK)");
  listing.line(fmt::format("   {:<28} {:>10} {:>22}", "ORDER AND CLASS", "PREDICTED",
                           plan.simulations.empty() ? "" : "SIMULATED"));
  const double n = static_cast<double>(plan.simulations.size());
  for (const ClassReached& c : plan.classes) {
    std::string simulated;
    if (!plan.simulations.empty())
      simulated =
          fmt::format("{:>4} OF {:<4} ({:.3f})", c.surveys, plan.simulations.size(), c.surveys / n);
    listing.line(
        fmt::format("   {:<28} {:>10.3f} {:>22}", c.fgcc_class.words(), c.predicted, simulated));
  }
}

}  // namespace

void write_survey_plan(Listing& listing, const Deck& deck, const AccuracyAnalysis& design,
                       const SurveyPlan& plan) {
  listing.section(Section::SurveyPlan);
  write_design(listing, deck, design, plan);
  if (!plan.simulations.empty()) write_simulations(listing, plan);
  write_classes(listing, plan);
}

}  // namespace inertc
