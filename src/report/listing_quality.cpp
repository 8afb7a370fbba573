#include "inertc/report/listing_quality.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>

#include "inertc/adjustment/accuracy.hpp"
#include "inertc/adjustment/adjustment.hpp"
#include "inertc/adjustment/fgcc.hpp"
#include "inertc/adjustment/fgdc_accuracy.hpp"
#include "inertc/adjustment/position_quality.hpp"
#include "inertc/quality/data_snooping.hpp"
#include "inertc/report/format.hpp"
#include "inertc/results/run_results.hpp"

namespace inertc {

namespace {

// The value with `decimals` decimals, unpadded for the format's own column, or in E-notation
// when that is wider than `width`. Not format.hpp's fixed(value, width, decimals), which pads
// and takes its arguments the other way round: hence another name.
std::string fitted(double value, int decimals, int width) {
  const std::string text = fmt::format("{:.{}f}", value, decimals);
  if (static_cast<int>(text.size()) <= width) return text;
  return fmt::format("{:.{}e}", value, std::max(width - 7, 1));
}

// Below this ratio of the semi-axes an ellipse is printed without an azimuth: a change of one
// variance by the same 1 % turns its axes by tens of degrees, so the direction says nothing.
constexpr double kNearCircular = 0.99;

bool near_circular(const ErrorEllipse& e) {
  return !(e.semi_minor < kNearCircular * e.semi_major);
}

std::string azimuth_text(const ErrorEllipse& e) {
  return near_circular(e) ? std::string("-") : fitted(e.azimuth_degrees(), 1, 8);
}

std::string ellipse_columns(const PositionQuality& q) {
  return fmt::format("{:>10} {:>10} {:>8} {:>10} {:>10} {:>9} {:>9}",
                     fitted(q.standard.semi_major, 4, 10), fitted(q.standard.semi_minor, 4, 10),
                     azimuth_text(q.standard), fitted(q.confidence.semi_major, 4, 10),
                     fitted(q.confidence.semi_minor, 4, 10), fitted(q.sd_up, 4, 9),
                     fitted(q.up_interval, 4, 9));
}

// A column heading of the level in force: "95% MAJOR"; "99.9%MAJOR" where the blank does not
// fit, "CONF MAJOR" where the percentage does not (the heading above the table states it).
std::string level_column(const ConfidenceLevel& level, std::string_view what, std::size_t width) {
  const std::string p = fmt::format("{:g}%", 100.0 * level.probability);
  for (std::string text : {p + " " + std::string(what), p + std::string(what)})
    if (text.size() <= width) return text;
  return "CONF " + std::string(what);
}

std::string ellipse_heading(const ConfidenceLevel& level) {
  return fmt::format("{:>10} {:>10} {:>8} {:>10} {:>10} {:>9} {:>9}", "SEMI-MAJOR", "SEMI-MINOR",
                     "AZIMUTH", level_column(level, "MAJOR", 10), level_column(level, "MINOR", 10),
                     "SD UP", level_column(level, "UP", 9));
}

// The summary's ratios as section 9 prints them.
std::string ratio(const RelativeAccuracy& a) {
  return ratio_text(a, kListingRatio);
}

}  // namespace

void write_deck_checks(Listing& listing, const Deck& deck, const DeckChecks& checks) {
  listing.keep(8);
  listing.line(" CHECKS BEFORE THE ADJUSTMENT");
  listing.line(
      " CLOSURE: THE CLOSING *UP* READING MINUS THE CLOSING STATION'S *80* POSITION, LESS THE "
      "SAME AT THE STARTING UPDATE, METRES;");
  listing.line(
      " PPM: HORIZONTAL CLOSURE IN PARTS PER MILLION OF THE LEG'S LENGTH ALONG ITS READINGS");
  listing.line();
  if (checks.closures.empty()) {
    listing.line("   NO LEG ENDS ON A CLOSING UPDATE");
  } else {
    listing.begin_table({fmt::format("   {:>5} {:>6} {:>8} {:>10} {:>10} {:>10} {:>12} {:>9}",
                                     "LEG", "SSN", "SEQ", "NORTH", "EAST", "UP", "LENGTH", "PPM")});
    for (const LegClosure& c : checks.closures)
      listing.line(fmt::format("   {:>5} {:>6} {:>8} {:>10} {:>10} {:>10} {:>12} {:>9}", c.leg,
                               c.ssn, c.sequence, fitted(c.north, 3, 10), fitted(c.east, 3, 10),
                               fitted(c.up, 3, 10), fitted(c.length, 1, 12),
                               c.ppm ? fitted(*c.ppm, 1, 9) : std::string("-")));
    listing.end_table();
  }
  if (!checks.legs_without_closure.empty()) {
    std::string legs;
    for (int leg : checks.legs_without_closure) legs += fmt::format(" {}", leg);
    listing.line(fmt::format("   LEGS ENDING ON A MARK (NO CLOSURE):{}", legs));
  }
  listing.line();

  // Forward against reverse: the largest horizontal difference of each run.
  listing.keep(5);
  listing.line(
      " FORWARD MINUS REVERSE READING AT THE MARKS BOTH LEGS OF A RUN SHARE, METRES: THE LARGEST "
      "HORIZONTAL DIFFERENCE OF EACH RUN");
  listing.line();
  if (checks.run_comparisons.empty()) {
    listing.line("   NO RUN HAS A MARK READ BY TWO OF ITS LEGS");
  } else {
    listing.begin_table({fmt::format("   {:>5} {:>7} {:>7} {:>6} {:>6} {:>10} {:>10} {:>10}", "RUN",
                                     "FORWARD", "REVERSE", "MARKS", "SSN", "NORTH", "EAST", "UP")});
    std::size_t k = 0;
    while (k < checks.run_comparisons.size()) {
      std::size_t end = k;
      const RunComparison* largest = &checks.run_comparisons[k];
      while (end < checks.run_comparisons.size() &&
             checks.run_comparisons[end].run == checks.run_comparisons[k].run &&
             checks.run_comparisons[end].reverse_leg == checks.run_comparisons[k].reverse_leg) {
        if (checks.run_comparisons[end].horizontal() > largest->horizontal())
          largest = &checks.run_comparisons[end];
        ++end;
      }
      listing.line(fmt::format("   {:>5} {:>7} {:>7} {:>6} {:>6} {:>10} {:>10} {:>10}",
                               largest->run, largest->forward_leg, largest->reverse_leg, end - k,
                               largest->ssn, fitted(largest->north, 3, 10),
                               fitted(largest->east, 3, 10), fitted(largest->up, 3, 10)));
      k = end;
    }
    listing.end_table();
  }
  listing.line();

  listing.keep(3);
  if (checks.warnings.empty()) {
    listing.line(" WARNINGS: NONE");
  } else {
    listing.line(fmt::format(" WARNINGS ({}; NOT FATAL)", checks.warnings.size()));
    for (const DeckWarning& w : checks.warnings) listing.line(fmt::format("   {}", w.message));
  }
  if (!checks.unobserved.empty()) {
    std::string ssns;
    for (int ssn : checks.unobserved) ssns += fmt::format(" {}", ssn);
    listing.line(fmt::format(" UNOBSERVED STATIONS, LEFT OUT OF THE ADJUSTMENT:{}", ssns));
  }
  (void)deck;
  listing.line();
}

void write_station_ellipses(Listing& listing, const Deck& deck,
                            const std::vector<StationQuality>& stations,
                            const ConfidenceLevel& level) {
  const std::string p = percent_text(level.probability);
  listing.keep(11);
  listing.line(fmt::format(
      " ERROR ELLIPSES: STANDARD (1 SIGMA) AND {} CONFIDENCE, SEMI-AXES IN METRES, AZIMUTH OF "
      "THE SEMI-MAJOR AXIS IN DEGREES",
      p));
  listing.line(
      " CLOCKWISE FROM NORTH ('-' WHERE THE SEMI-AXES DIFFER BY LESS THAN 1 %: A NEAR-CIRCLE HAS "
      "NO DIRECTION);");
  if (level.a_posteriori()) {
    // The semi-axes and SD UP are of sigma0_hat^2 J Q J', so they differ from the SDs of the
    // positions above (sigma0^2, eq. 3.10) by sigma0_hat / sigma0.
    listing.line(fmt::format(
        " VERTICAL: SD AND HALF-WIDTH OF THE {} INTERVAL. A-POSTERIORI VARIANCE OF UNIT WEIGHT "
        "{:.4f} (ELLIPSES=APOSTERIORI, DF {}):",
        p, level.unit_variance, level.degrees_of_freedom));
    listing.line(fmt::format(
        " THE SEMI-AXES AND SD UP ARE SIGMA0 HAT / SIGMA0 = {:.4f} TIMES THOSE OF THE A-PRIORI "
        "VARIANCE (AS THE SDS ABOVE);",
        std::sqrt(level.unit_variance / deck.options.variance)));
    listing.line(
        fmt::format(" {} FACTORS {:.4f} (2 F(2, {}), SQUARE ROOT) AND {:.4f} (STUDENT'S "
                    "T, {} DF)",
                    p, level.ellipse_factor(), level.degrees_of_freedom, level.interval_factor(),
                    level.degrees_of_freedom));
  } else {
    listing.line(fmt::format(
        " VERTICAL: SD AND HALF-WIDTH OF THE {} INTERVAL. A-PRIORI VARIANCE OF UNIT WEIGHT{};", p,
        level.a_posteriori_unavailable
            ? " (ELLIPSES=APOSTERIORI ASKED FOR, BUT NO DEGREES OF FREEDOM TO ESTIMATE IT)"
            : ""));
    listing.line(fmt::format(" {} FACTORS {:.4f} (CHI-SQUARE, 2 DF) AND {:.4f} (NORMAL)", p,
                             level.ellipse_factor(), level.interval_factor()));
  }
  listing.line();
  listing.begin_table({fmt::format("   {:>6}  {:<30} ", "SSN", "NAME") + ellipse_heading(level)});
  for (const StationQuality& s : stations)
    listing.line(fmt::format("   {:>6}  {:<30} ", s.ssn,
                             deck.network.stations[s.station].name.substr(0, 30)) +
                 ellipse_columns(s.quality));
  listing.end_table();
  listing.line();
}

void write_posterior_accuracies(Listing& listing, const Deck& deck,
                                const AccuracyAnalysis& analysis) {
  if (analysis.lines.empty()) return;
  listing.keep(6);
  listing.line(fmt::format(
      " THE SAME LINES WITH THE A-POSTERIORI VARIANCE OF UNIT WEIGHT: SD TIMES {:.4f} (SIGMA0 HAT "
      "OVER SIGMA0)",
      analysis.posterior_factor));
  listing.line();
  listing.begin_table(
      {fmt::format("   {:>6} {:>6} {:>13} {:>9} {:>14}", "FROM", "TO", "LENGTH", "SD", "1:A")});
  for (const LineResult& r : analysis.lines)
    listing.line(
        fmt::format("   {:>6} {:>6} {:>13} {:>9} {:>14}", deck.network.stations[r.line.from].ssn,
                    deck.network.stations[r.line.to].ssn, fitted(r.accuracy.length, 3, 13),
                    fitted(r.accuracy.sd_posterior, 4, 9), ratio(r.accuracy.propagated_posterior)));
  listing.end_table();
  if (analysis.summary) {
    const MinimumAccuracy& m = analysis.summary->propagated_posterior;
    const Line& l = analysis.lines[m.line].line;
    listing.line(fmt::format("   MINIMUM, A-POSTERIORI: {} LINE {} - {}  {}", ratio(m.accuracy),
                             deck.network.stations[l.from].ssn, deck.network.stations[l.to].ssn,
                             m.fgcc.words()));
  }
  listing.line();
}

void write_relative_ellipses(Listing& listing, const std::vector<RelativeQuality>& lines,
                             const ConfidenceLevel& level) {
  if (lines.empty()) return;
  listing.keep(6);
  listing.line(
      " RELATIVE ERROR ELLIPSES OF THE LINES ABOVE (TO MINUS FROM), METRES AND DEGREES, AS THE "
      "STATIONS' ELLIPSES OF SECTION 6");
  // The level stated only where it is not the default, so that the default listing keeps its
  // lines; section 6 states the variance and the factors in every case.
  if (level.probability != kConfidence || level.a_posteriori())
    listing.line(fmt::format(" AT {} CONFIDENCE WITH THE {} VARIANCE OF UNIT WEIGHT",
                             percent_text(level.probability),
                             level.a_posteriori() ? "A-POSTERIORI" : "A-PRIORI"));
  listing.line();
  listing.begin_table({fmt::format("   {:>6} {:>6}  ", "FROM", "TO") + ellipse_heading(level)});
  for (const RelativeQuality& r : lines)
    listing.line(fmt::format("   {:>6} {:>6}  ", r.from_ssn, r.to_ssn) +
                 ellipse_columns(r.quality));
  listing.end_table();
  listing.line();
}

void write_fgdc_accuracies(Listing& listing, const FgdcAccuracies& accuracies) {
  if (accuracies.stations.empty()) return;
  listing.keep(8);
  listing.line(
      " FGDC-STD-007.2-1998 ACCURACIES, CENTIMETRES AT 95 % CONFIDENCE (BESIDE THE FGCC 1984 "
      "CLASSES ABOVE)");
  listing.line(
      "   NETWORK: RADIUS OF THE 95 % CIRCLE OF THE STATION'S POSITION (ITS ELLIPSE, SECTION 6). "
      "LOCAL: THE SAME OF A LINE'S RELATIVE");
  listing.line(
      "   POSITION (ITS RELATIVE ELLIPSE ABOVE), AND OF A STATION THE MEDIAN OVER ITS LINES. "
      "R = K SIGMA MAX, K = 1.960790 + 0.004071 C");
  listing.line("   + 0.114276 C**2 + 0.371625 C**3, C = SIGMA MIN / SIGMA MAX (LEENHOUTS 1985)");
  listing.line();
  listing.begin_table({fmt::format("   {:>6}  {:>10}  {:>10}", "SSN", "NETWORK", "LOCAL")});
  for (const FgdcStationAccuracy& s : accuracies.stations)
    listing.line(fmt::format("   {:>6}  {:>10.2f}  {:>10}", s.ssn, s.network_cm,
                             s.local_cm ? fmt::format("{:.2f}", *s.local_cm) : "NO LINE"));
  listing.end_table();
  listing.line();
  if (accuracies.lines.empty()) return;
  listing.keep(4);
  listing.begin_table({fmt::format("   {:>6} {:>6}  {:>10}", "FROM", "TO", "LOCAL")});
  for (const FgdcLineAccuracy& l : accuracies.lines)
    listing.line(fmt::format("   {:>6} {:>6}  {:>10.2f}", l.from_ssn, l.to_ssn, l.local_cm));
  listing.end_table();
  listing.line();
}

void write_projected_positions(Listing& listing, const std::vector<StationQuality>& stations,
                               const ProjectedCoordinates& p) {
  listing.keep(7);
  listing.line(fmt::format(" ADJUSTED POSITIONS IN {} ({}), {}, BY PROJ {}", p.crs, p.name, p.unit,
                           proj_release()));
  listing.line(fmt::format("   FROM THE DECK'S DATUM BY: {}",
                           p.operation.empty() ? "NO OPERATION" : p.operation));
  listing.line(
      "   CONVERGENCE: GRID NORTH FROM TRUE NORTH, DEGREES, POSITIVE EAST; SCALE FACTOR: THE "
      "PROJECTION'S POINT SCALE K");
  listing.line();
  listing.begin_table({fmt::format("   {:>6}  {:>16}  {:>16}  {:>14}  {:>14}", "SSN", "EASTING",
                                   "NORTHING", "CONVERGENCE", "SCALE FACTOR")});
  for (std::size_t k = 0; k < p.positions.size() && k < stations.size(); ++k) {
    const ProjectedPosition& x = p.positions[k];
    listing.line(fmt::format("   {:>6}  {:>16.4f}  {:>16.4f}  {:>14.8f}  {:>14.10f}",
                             stations[k].ssn, x.easting, x.northing, x.convergence_deg,
                             x.scale_factor));
  }
  listing.end_table();
  listing.line();
}

void write_geometry_notes(Listing& listing, const std::vector<CollinearHeldStations>& notes) {
  if (notes.empty()) return;
  listing.keep(2 + static_cast<int>(notes.size()));
  listing.line(" GEOMETRY OF THE HELD STATIONS");
  for (const CollinearHeldStations& n : notes) listing.line(fmt::format("   {}", n.words));
  listing.line();
}

QualitySummary summarize_quality(const Deck& deck, const AdjustmentResult& result,
                                 const AccuracyAnalysis& accuracy,
                                 const std::vector<StationQuality>& stations,
                                 const DeckChecks& checks,
                                 const std::vector<CollinearHeldStations>& geometry,
                                 const SnoopingResult* snooping, const std::string& not_made,
                                 bool weights_estimated) {
  QualitySummary s;
  s.weights_estimated = weights_estimated;
  s.chi_square = result.chi_square;
  s.variance_of_unit_weight = result.variance_of_unit_weight;
  s.degrees_of_freedom = result.degrees_of_freedom;
  s.converged = result.converged;
  if (!result.converged)
    s.divergence_cause = likely_divergence_cause(checks, deck.options.far_reading);
  s.poorly_determined = result.poorly_determined.size();
  for (const CollinearHeldStations& n : geometry) s.geometry.push_back(n.words);
  s.accuracies = accuracy.summary;
  if (accuracy.summary) {
    const auto words = [&](std::size_t k) {
      const Line& l = accuracy.lines[k].line;
      return fmt::format("{} - {}", deck.network.stations[l.from].ssn,
                         deck.network.stations[l.to].ssn);
    };
    s.minimum_lines = {words(accuracy.summary->propagated.line),
                       words(accuracy.summary->propagated_posterior.line),
                       words(accuracy.summary->from_shift.line)};
  }
  for (const StationQuality& q : stations) {
    if (deck.network.stations[q.station].known) {
      bool held = false;
      for (const HeldStation& h : deck.network.held) held |= h.ssn == q.ssn;
      if (held) continue;
    }
    if (!s.largest_ellipse ||
        q.quality.confidence.semi_major > s.largest_ellipse->confidence.semi_major)
      s.largest_ellipse = SummaryEllipse{q.ssn, q.quality.confidence, q.quality.level.probability,
                                         q.quality.level.a_posteriori()};
  }
  s.warnings = checks.warnings;
  if (!snooping)
    s.suspects_not_searched = not_made;
  else if (deck.options.snoop == SnoopMode::Off)
    s.suspects_not_searched = "not searched (SNOOP=OFF)";
  else {
    const DetectionLevel& level = snooping->level;
    s.level = level.mode == SnoopLevel::Family
                  ? fmt::format("AT FAMILY-WISE LEVEL {} ({} READINGS TESTED)", level.alpha_family,
                                level.tested)
              : level.mode == SnoopLevel::Simulated
                  ? fmt::format("AT FAMILY-WISE LEVEL {}, SIMULATED ({} READINGS TESTED)",
                                level.alpha_family, level.tested)
                  : fmt::format("AT THE LEVEL PER READING {:.6f} ({} READINGS TESTED)",
                                snooping->tests.levels.alpha_q, level.tested);
    for (const Suspect& x : snooping->suspects)
      s.suspects.push_back(
          {fmt::format(
               "ROUND {}: LINE {} (SEQ {}), STATION {} IN LEG {}: ABOUT {:.3f} M (N {:.3f}, "
               "E {:.3f}, U {:.3f}), T(Q=3) {} > {:.3f}",
               x.round, x.line, x.sequence, x.ssn, x.leg_number, x.blunder.norm(), x.blunder[0],
               x.blunder[1], x.blunder[2],
               x.statistic < 1e6 ? fmt::format("{:.3f}", x.statistic)
                                 : fmt::format("{:.3E}", x.statistic),
               x.critical),
           x.left_out
               ? fmt::format("P (LIST) {:.1E}: A FAR READING, LEFT OUT: CHECK ITS STATION NUMBER, "
                             "CORRECT OR REMOVE LINE {}, THEN ADJUST AGAIN",
                             x.p_value_family, x.line)
               : fmt::format("P (LIST) {:.1E}: REOBSERVE OR REMOVE LINE {}, THEN ADJUST AGAIN",
                             x.p_value_family, x.line)});
    s.flagged = snooping->flagged.size();
    s.snooping_stopped = snooping->stopped;
    if (!snooping->suspects.empty() && snooping->cleaned_summary) {
      s.other_is_without_suspects = deck.options.snoop != SnoopMode::Remove;
      s.other_adjustment =
          s.other_is_without_suspects ? *snooping->cleaned_summary : snooping->all_readings;
    }
  }
  return s;
}

QualitySummary summarize_quality(const Deck& deck, const RunResults& r) {
  QualitySummary s = summarize_quality(deck, r.adjustment, r.accuracy, r.station_quality, r.checks,
                                       r.geometry, r.blunders.has_value() ? &*r.blunders : nullptr,
                                       r.blunders.reason, r.variance_components.has_value());
  if (!r.without_far_readings) return s;
  const FarReadingTrial& t = *r.without_far_readings;
  const auto lines = [](const std::vector<int>& l) {
    return fmt::format("LINE{} {}", l.size() == 1 ? "" : "S", fmt::join(l, ", "));
  };
  const std::string which = "WITHOUT " + lines(t.lines);
  if (t.adopted) {
    s.far_readings.push_back(
        fmt::format("THE DECK AS READ DID NOT CONVERGE ({} ITERATIONS); {} ({}) IT CONVERGED IN {}",
                    t.deck_iterations, which,
                    t.lines.size() == 1 ? "A FAR READING" : "FAR READINGS", t.iterations));
    std::vector<int> back;
    for (const int line : t.lines)
      if (std::find(t.kept_out.begin(), t.kept_out.end(), line) == t.kept_out.end())
        back.push_back(line);
    const std::vector<int> rejected = t.rejected_lines();
    const std::vector<int> accepted = t.not_put_back();
    // The one reading rejected, when one is: its test is quoted.
    const std::vector<const ReadingTest*> tests = t.rejected_back_in();
    const ReadingTest* kept_test = tests.size() == 1 ? tests[0] : nullptr;
    // Whose figures these are: IT or THEM when one line of the summary names all left out.
    const std::string without_them = accepted.empty() || rejected.empty()
                                         ? (t.kept_out.size() == 1 ? "IT" : "THEM")
                                         : lines(t.kept_out);
    if (!rejected.empty())
      s.far_readings.push_back(fmt::format(
          "{} LEFT OUT: {}; EVERY FIGURE HERE IS OF THE DECK WITHOUT {}", lines(rejected),
          kept_test && kept_test->testable
              ? fmt::format("TESTED BACK IN, REJECTED: T(Q=3) {:.3E} > {:.3f}",
                            kept_test->statistic, t.level.critical_q)
              : std::string("TESTED BACK IN, EACH REJECTED OR NOT TESTABLE (SECTION 13)"),
          without_them));
    // Accepted back in, yet left out: no suspects, but their cards are to be checked.
    if (!accepted.empty())
      s.far_readings.push_back(fmt::format(
          "{} LEFT OUT THOUGH TESTED BACK IN AND NOT REJECTED: {}; CHECK {} STATION NUMBER{}, "
          "THEN ADJUST AGAIN{}",
          lines(accepted), in_capitals(t.put_back_failed), accepted.size() == 1 ? "ITS" : "THEIR",
          accepted.size() == 1 ? "" : "S",
          rejected.empty() ? "; EVERY FIGURE HERE IS OF THE DECK WITHOUT " + without_them
                           : std::string()));
    if (!back.empty())
      s.far_readings.push_back(
          fmt::format("{} PUT BACK: TESTED BACK IN, NOT REJECTED", lines(back)));
    return s;
  }
  if (!t.failure.empty()) {
    s.divergence_trial = fmt::format("{}: NOT MADE: {}", which, in_capitals(t.failure));
  } else if (!t.converged) {
    s.divergence_trial =
        fmt::format("{}: DID NOT CONVERGE EITHER ({} ITERATIONS)", which, t.iterations);
  } else {
    const CleanedSummary& f = t.figures;
    s.divergence_trial = fmt::format(
        "{}: CONVERGED IN {} ITERATIONS, VARIANCE OF UNIT WEIGHT {}  DF = {}, CHI-SQUARE "
        "(TWO-SIDED) {}",
        which, t.iterations,
        f.variance_of_unit_weight ? fmt::format("{:.6f}", *f.variance_of_unit_weight) : "NONE",
        f.degrees_of_freedom,
        !f.chi_square            ? "NO TEST (DF <= 0)"
        : f.chi_square->accepted ? "ACCEPTED"
                                 : "REJECTED");
  }
  return s;
}

namespace {

// The warnings the summary page prints in full; the rest are counted.
constexpr std::size_t kSummaryWarnings = 5;

// A warning's kind as the summary counts it.
std::string summary_words(WarningKind kind) {
  switch (kind) {
    case WarningKind::FarReading:
      return "FAR FROM ITS STATION (FARREADING)";
    case WarningKind::NewStationNearStation:
      return "NEW STATION NEAR ANOTHER";
    case WarningKind::NewStationOneLeg:
      return "NEW STATION READ IN ONE LEG";
    case WarningKind::UnobservedStation:
      return "STATION READ BY NO LEG";
  }
  return "?";
}

}  // namespace

void write_quality_summary(Listing& listing, const QualitySummary& s) {
  const auto verdict = [](bool accepted) { return accepted ? "ACCEPTED" : "REJECTED"; };
  listing.line(
      " WHAT IS WRONG WITH THIS SURVEY, WHERE, AND HOW GOOD IS THE RESULT (DETAILS IN THE "
      "SECTIONS NAMED)");
  listing.line();
  listing.line(fmt::format("   ADJUSTMENT                           {}   SECTION 4",
                           s.converged ? "CONVERGED" : "DID NOT CONVERGE"));
  if (!s.converged)
    listing.line(fmt::format("     LIKELY CAUSE: {}", in_capitals(s.divergence_cause)));
  for (const std::string& f : s.far_readings) listing.line(fmt::format("     {}", f));
  if (!s.divergence_trial.empty()) listing.line(fmt::format("       {}", s.divergence_trial));
  // Of a solution not reached, the figures below are of the last iterate: shown, but neither
  // tested nor turned into accuracies.
  if (s.variance_of_unit_weight)
    listing.line(fmt::format(
        "   VARIANCE OF UNIT WEIGHT              {:.6f}  DF = {}{}   SECTION 5",
        *s.variance_of_unit_weight, s.degrees_of_freedom, s.converged ? "" : "  (NOT A SOLUTION)"));
  else
    listing.line(
        "   VARIANCE OF UNIT WEIGHT              NONE (NO DEGREES OF FREEDOM)   SECTION 5");
  if (s.chi_square && !s.converged) {
    listing.line(
        "   CHI-SQUARE                           NOT A TEST: THE ADJUSTMENT DID NOT CONVERGE   "
        "SECTION 4");
  } else if (s.chi_square && s.weights_estimated) {
    // The estimated factors make each group's V'PV its redundancy: the statistic is DF by
    // construction, so neither bound says anything of the weights.
    listing.line(
        fmt::format("   CHI-SQUARE                           NOT A TEST AFTER VCE= "
                    "({:.3f}, DF {}: THE WEIGHTS ARE FITTED TO IT)   SECTION 5",
                    s.chi_square->statistic, s.degrees_of_freedom));
  } else if (s.chi_square) {
    const ChiSquareTest& c = *s.chi_square;
    listing.line(fmt::format(
        "   CHI-SQUARE, ONE-SIDED (THESIS 3.3.4)  {}: {:.3f} {} {:.3f}, ALPHA = {}   SECTION 5",
        verdict(c.one_sided_accepted), c.statistic, c.one_sided_accepted ? "<=" : ">",
        c.one_sided_upper, c.alpha));
    listing.line(fmt::format(
        "   CHI-SQUARE, TWO-SIDED INTERVAL       {}: {:.3f} IN [{:.3f}, {:.3f}]{}   SECTION 5",
        verdict(c.accepted), c.statistic, c.lower, c.upper, c.accepted ? "" : " FAILS"));
  }
  listing.line(
      fmt::format("   POORLY DETERMINED UNKNOWNS           {}   SECTION 5", s.poorly_determined));
  for (const std::string& g : s.geometry) listing.line(fmt::format("     GEOMETRY: {}", g));
  if (!s.suspects_not_searched.empty()) {
    listing.line(fmt::format("   SUSPECT READINGS                     {}",
                             in_capitals(s.suspects_not_searched)));
  } else if (s.suspects.empty()) {
    listing.line(
        fmt::format("   SUSPECT READINGS                     NONE {}   SECTION 13", s.level));
  } else {
    listing.line(fmt::format("   SUSPECT READINGS                     {} {}   SECTION 13",
                             s.suspects.size(), s.level));
    for (const SummarySuspect& suspect : s.suspects) {
      listing.line(fmt::format("     {}", suspect.words));
      listing.line(fmt::format("       {}", suspect.action));
    }
    if (s.other_adjustment) {
      // What removing the suspects would change, beside what the figures above are of.
      const CleanedSummary& o = *s.other_adjustment;
      const std::string which =
          s.other_is_without_suspects ? fmt::format("WITHOUT THE {} SUSPECT{}", s.suspects.size(),
                                                    s.suspects.size() == 1 ? "" : "S")
          : s.far_readings.empty()    ? std::string("WITH ALL READINGS (THE SUSPECTS' TOO)")
                                      : std::string("WITH THE OTHER SUSPECTS' READINGS");
      const std::string variance = o.variance_of_unit_weight
                                       ? fmt::format("{:.6f}", *o.variance_of_unit_weight)
                                       : std::string("NONE");
      const std::string chi = !o.chi_square            ? std::string("NO TEST (DF <= 0)")
                              : s.weights_estimated    ? std::string("NOT A TEST AFTER VCE=")
                              : o.chi_square->accepted ? std::string("ACCEPTED")
                                                       : std::string("REJECTED");
      listing.line(
          fmt::format("     {}: VARIANCE OF UNIT WEIGHT {}  DF = {}, CHI-SQUARE "
                      "(TWO-SIDED) {}   SECTION 13",
                      which, variance, o.degrees_of_freedom, chi));
    }
  }
  if (s.flagged > 0)
    listing.line(
        fmt::format("   FLAGGED READINGS                     {} ABOVE THE PER-READING LEVEL ONLY, "
                    "NOT SUSPECT   "
                    "SECTION 13",
                    s.flagged));
  if (!s.snooping_stopped.empty())
    listing.line(fmt::format("     SNOOPING STOPPED: {}", in_capitals(s.snooping_stopped)));
  if (!s.converged) {
    listing.line(
        "   ACCURACIES (SECTIONS 6 AND 9)        NONE: THE ADJUSTMENT DID NOT CONVERGE, AND A "
        "SOLUTION NOT REACHED HAS NO ACCURACY");
  } else if (s.accuracies) {
    const AccuracySummary& a = *s.accuracies;
    listing.line(
        fmt::format("   MINIMUM LRA, PROPAGATED, A-PRIORI    {:<12} LINE {:<12} {}   SECTION 9",
                    ratio(a.propagated.accuracy), s.minimum_lines[0], a.propagated.fgcc.words()));
    listing.line(
        fmt::format("   MINIMUM LRA, PROPAGATED, A-POSTERIORI {:<11} LINE {:<12} {}   SECTION 9",
                    ratio(a.propagated_posterior.accuracy), s.minimum_lines[1],
                    a.propagated_posterior.fgcc.words()));
    listing.line(
        fmt::format("   MINIMUM LRA, FROM SHIFTS             {:<12} LINE {:<12} {}   SECTION 9",
                    ratio(a.from_shift.accuracy), s.minimum_lines[2], a.from_shift.fgcc.words()));
  } else {
    listing.line("   LENGTH RELATIVE ACCURACIES           NO LINE BETWEEN KNOWN STATIONS");
  }
  if (s.largest_ellipse && s.converged) {
    const SummaryEllipse& q = *s.largest_ellipse;
    const std::string label = fmt::format("LARGEST {} {}ELLIPSE", percent_text(q.probability),
                                          q.a_posteriori ? "A-POSTERIORI " : "");
    listing.line(fmt::format("   {:<37}STATION {}: {:.4f} M BY {:.4f} M {}   SECTION 6", label,
                             q.ssn, q.confidence.semi_major, q.confidence.semi_minor,
                             near_circular(q.confidence)
                                 ? std::string("(NEAR-CIRCULAR)")
                                 : fmt::format("AT {:.1f} DEG", q.confidence.azimuth_degrees())));
  }
  if (s.warnings.empty()) {
    listing.line("   WARNINGS                             NONE   SECTION 1");
  } else {
    // Counts by kind and the first few: section 1 and the JSON carry every warning, once each;
    // the summary page stays one page however many there are.
    listing.line(
        fmt::format("   WARNINGS                             {}   SECTION 1", s.warnings.size()));
    for (const WarningKind kind : {WarningKind::FarReading, WarningKind::NewStationNearStation,
                                   WarningKind::NewStationOneLeg, WarningKind::UnobservedStation}) {
      const auto count = std::count_if(s.warnings.begin(), s.warnings.end(),
                                       [kind](const DeckWarning& w) { return w.kind == kind; });
      if (count > 0) listing.line(fmt::format("     {:<35}{}", summary_words(kind), count));
    }
    const std::size_t shown = std::min(s.warnings.size(), kSummaryWarnings);
    for (std::size_t k = 0; k < shown; ++k)
      listing.line(fmt::format("     {}", s.warnings[k].message));
    if (shown < s.warnings.size())
      listing.line(fmt::format("     AND {} MORE, ALL IN SECTION 1 AND THE JSON",
                               s.warnings.size() - shown));
  }
  listing.line();
}

}  // namespace inertc
