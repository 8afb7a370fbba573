#include "inertc/report/quality_report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "inertc/adjustment/fgcc.hpp"
#include "inertc/quality/data_snooping.hpp"
#include "inertc/quality/robust_estimation.hpp"
#include "inertc/quality/variance_components.hpp"
#include "inertc/report/format.hpp"

namespace inertc {

std::string length_ratio_text(double ratio) {
  if (!(ratio > 0.0)) return "-";
  return ratio_text(RelativeAccuracy{1.0 / ratio}, kListingRatio);
}

namespace {

std::string verdict(const std::optional<ChiSquareTest>& t) {
  if (!t) return "NO TEST (DF <= 0)";
  return t->accepted ? "ACCEPTED" : "REJECTED";
}

// Readings sorted by decreasing T_q (testable ones), the earlier card on a tie.
std::vector<const ReadingTest*> by_statistic(const ReadingTests& tests) {
  std::vector<const ReadingTest*> out;
  for (const ReadingTest& t : tests.readings)
    if (t.testable) out.push_back(&t);
  std::sort(out.begin(), out.end(), [](const ReadingTest* a, const ReadingTest* b) {
    return a->statistic != b->statistic ? a->statistic > b->statistic : a->line < b->line;
  });
  return out;
}

// The suspects' (or flagged readings') table: the test, its p-values, the estimated blunder
// and its standard deviation.
void write_suspect_table(Listing& listing, const std::vector<Suspect>& rows,
                         std::string_view first) {
  listing.begin_table(
      {fmt::format("   {:>5} {:>6} {:>6} {:>5} {:>5} {:>10} {:>9} {:>9} {:>9}  {:>16} "
                   "{:>16} {:>16}",
                   first, "LINE", "SEQ", "LEG", "SSN", "T(Q=3)", "CRITICAL", "P", "P (LIST)",
                   "NORTH (M)  SD", "EAST (M)  SD", "UP (M)  SD")});
  for (const Suspect& x : rows)
    listing.line(fmt::format(
        "   {:>5} {:>6} {:>6} {:>5} {:>5} {} {:>9.3f} {:>9.2e} {:>9.2e}  {:>9.3f} {:>6.3f} "
        "{:>9.3f} {:>6.3f} {:>9.3f} {:>6.3f}",
        x.round > 0 ? std::to_string(x.round) : std::string(), x.line, x.sequence, x.leg_number,
        x.ssn, fixed(x.statistic, 10, 3), x.critical, x.p_value, x.p_value_family, x.blunder[0],
        x.blunder_sd[0], x.blunder[1], x.blunder_sd[1], x.blunder[2], x.blunder_sd[2]));
  listing.end_table();
}

}  // namespace

void write_blunder_detection(Listing& listing, const Deck& deck, const SnoopingResult& s) {
  const CleanedSummary& all = s.all_readings;
  const BMethodLevels& b = s.tests.levels;
  const DetectionLevel& level = s.level;
  const bool family = level.mode != SnoopLevel::Reading && level.tested > 0;
  listing.keep(4);
  if (level.mode == SnoopLevel::Simulated && level.tested > 0) {
    listing.line(fmt::format(
        " LEVEL OF THE LIST OF SUSPECTS (SNOOPLEVEL=SIMULATED): ALPHAF = {} FOR THE {} READINGS "
        "TESTED TOGETHER",
        level.alpha_family, level.tested));
    listing.line(fmt::format(
        "   T(Q=3) > {:.4f}: THE {} QUANTILE OF THE LARGEST T(Q=3) OF {} DECKS WITHOUT BLUNDERS "
        "SIMULATED FROM THIS ONE (LEHMANN 2012)",
        b.critical_q, 1.0 - level.alpha_family, level.simulations));
    listing.line(fmt::format("   PER READING {:.4e} (SIDAK'S BOUND WOULD BE {:.4e})", b.alpha_q,
                             sidak_level(level.alpha_family, level.tested)));
    listing.line(
        fmt::format(" CRITICAL VALUES AT THAT LEVEL, WITH BETA0 = {}: LAMBDA0 = {:.4f} "
                    "(NON-CENTRALITY SHARED BY ALL TESTS)",
                    b.beta0, b.lambda0));
  } else if (family) {
    listing.line(fmt::format(
        " LEVEL OF THE LIST OF SUSPECTS (SNOOPLEVEL=FAMILY): ALPHAF = {} FOR THE {} READINGS "
        "TESTED TOGETHER",
        level.alpha_family, level.tested));
    listing.line(fmt::format(
        "   PER READING 1 - (1 - ALPHAF)**(1/{}) = {:.4e} (SIDAK; CONSERVATIVE UNDER CORRELATION)",
        level.tested, b.alpha_q));
    listing.line(
        fmt::format("   A DECK WITHOUT BLUNDERS NAMES ANY SUSPECT WITH PROBABILITY AT MOST {}",
                    level.alpha_family));
    listing.line(
        fmt::format(" CRITICAL VALUES AT THAT LEVEL, WITH BETA0 = {}: LAMBDA0 = {:.4f} "
                    "(NON-CENTRALITY SHARED BY ALL TESTS)",
                    b.beta0, b.lambda0));
  } else {
    listing.line(
        fmt::format(" LEVEL OF THE LIST OF SUSPECTS (SNOOPLEVEL=READING): EACH READING AT THE "
                    "B-METHOD'S LEVEL"));
    listing.line(
        fmt::format("   A DECK WITHOUT BLUNDERS NAMES SOME SUSPECT WITH PROBABILITY ABOUT {:.3f} "
                    "(1 - (1 - LEVEL)**{}, INDEPENDENT TESTS)",
                    level.alpha_family, level.tested));
    listing.line(
        fmt::format(" CRITICAL VALUES BY BAARDA'S B-METHOD: ALPHA0 = {}  BETA0 = {}  "
                    "LAMBDA0 = {:.4f} (NON-CENTRALITY SHARED BY ALL TESTS)",
                    b.alpha0, b.beta0, b.lambda0));
  }
  listing.line(fmt::format("   W-TEST OF A DIFFERENCE (BAARDA)        |W| > {:9.4f}   LEVEL {:.4g}",
                           b.critical_w, b.alpha0));
  listing.line(
      fmt::format("   TAU-TEST OF A DIFFERENCE (POPE)        |TAU| > {:7.4f}   LEVEL {:.4g}, "
                  "DF = {}",
                  s.tests.tau_critical, b.alpha0, all.degrees_of_freedom));
  listing.line(
      fmt::format("   T(Q=3) TEST OF A READING (TEUNISSEN)   T > {:11.4f}   LEVEL {:.6f}, "
                  "CHI-SQUARE 3 DF, SAME LAMBDA0 AND BETA0",
                  b.critical_q, b.alpha_q));
  listing.line(fmt::format("   ITS F FORM (A-POSTERIORI VARIANCE)     F > {:11.4f}   F(3, {})",
                           s.tests.f_critical, all.degrees_of_freedom - 3));
  if (family) {
    const BMethodLevels& r = level.per_reading;
    listing.line(fmt::format(
        " PER READING (B-METHOD, ALPHA0 = {}): T(Q=3) > {:.4f}, LEVEL {:.6f}; A READING ABOVE "
        "IT ONLY IS FLAGGED, NOT SUSPECT",
        r.alpha0, r.critical_q, r.alpha_q));
  }
  listing.line();
  // The expected count lets a user tell a few false alarms from a blunder.
  const int testable = s.tests.testable_count();
  listing.line(
      fmt::format(" READINGS TESTED {}   NOT TESTABLE {}   REJECTED IN THE FIRST ROUND {}   "
                  "EXPECTED WITHOUT BLUNDERS {:.1f} (TESTED X LEVEL)",
                  testable, s.tests.readings.size() - static_cast<std::size_t>(testable),
                  s.tests.rejected_count(), s.tests.expected_rejections()));
  listing.line();
  const std::string mode = to_string(deck.options.snoop);
  if (deck.options.snoop == SnoopMode::Off) {
    listing.line(" ITERATED DATA SNOOPING NOT MADE (SNOOP=OFF)");
  } else if (s.suspects.empty()) {
    listing.line(fmt::format(" ITERATED DATA SNOOPING (SNOOP={}): NO READING IS SUSPECT", mode));
  } else {
    listing.keep(6);
    listing.line(
        fmt::format(" ITERATED DATA SNOOPING (SNOOP={}): SUSPECT READINGS, MOST SUSPECT "
                    "FIRST (EACH REMOVED BEFORE THE NEXT ROUND)",
                    mode));
    write_suspect_table(listing, s.suspects, "ROUND");
    for (const Suspect& x : s.suspects)
      if (x.left_out)
        listing.line(fmt::format(
            "   LINE {}: A FAR READING LEFT OUT, SINCE THE DECK WITH IT DID NOT CONVERGE, AND "
            "TESTED "
            "BACK IN: ITS T(Q=3) IS THAT OF THE DECK WITH IT, ONE GAUSS-NEWTON STEP FROM THE "
            "SOLUTION WITHOUT IT",
            x.line));
    if (!s.stopped.empty()) listing.line(" SNOOPING STOPPED: " + s.stopped);
    if (s.cleaned_summary) {
      const CleanedSummary& c = *s.cleaned_summary;
      listing.line();
      listing.line(
          fmt::format(" THE ADJUSTMENT WITHOUT THE SUSPECTS{}: DF {}  VTPV {:.6f}  "
                      "VARIANCE OF UNIT WEIGHT {}  CHI-SQUARE (TWO-SIDED) {}",
                      deck.options.snoop == SnoopMode::Remove ? " (PRINTED ABOVE)" : "",
                      c.degrees_of_freedom, c.vtpv,
                      c.variance_of_unit_weight ? fmt::format("{:.6f}", *c.variance_of_unit_weight)
                                                : std::string("-"),
                      verdict(c.chi_square)));
      listing.line(fmt::format(
          " THE ADJUSTMENT OF ALL READINGS: DF {}  VTPV {:.6f}  VARIANCE OF "
          "UNIT WEIGHT {}  CHI-SQUARE (TWO-SIDED) {}",
          all.degrees_of_freedom, all.vtpv,
          all.variance_of_unit_weight ? fmt::format("{:.6f}", *all.variance_of_unit_weight)
                                      : std::string("-"),
          verdict(all.chi_square)));
    }
  }
  if (!s.flagged.empty()) {
    listing.line();
    listing.keep(6);
    listing.line(fmt::format(
        " FLAGGED, NOT SUSPECT: {} READING{} ABOVE THE PER-READING VALUE {:.3f} BUT NOT THE "
        "FAMILY-WISE {:.3f}",
        s.flagged.size(), s.flagged.size() == 1 ? "" : "S", s.level.per_reading.critical_q,
        b.critical_q));
    listing.line(fmt::format(
        "   (CHANCE GIVES ABOUT {:.1f} SUCH READINGS IN A DECK WITHOUT BLUNDERS; LOOK AT THEM, "
        "DO NOT REMOVE THEM ON THIS ALONE)",
        static_cast<double>(s.level.tested) * s.level.per_reading.alpha_q));
    write_suspect_table(listing, s.flagged, "");
  }
  listing.line();
  const auto sorted = by_statistic(s.tests);
  const std::size_t shown = std::min<std::size_t>(10, sorted.size());
  listing.keep(4);
  listing.line(
      fmt::format(" THE {} LARGEST READING STATISTICS OF THE ADJUSTMENT OF ALL READINGS", shown));
  listing.begin_table(
      {fmt::format("   {:>6} {:>6} {:>5} {:>5} {:>11} {:>10}  {:>10} {:>10} {:>10}  {}", "LINE",
                   "SEQ", "LEG", "SSN", "T(Q=3)", "F", "NORTH (M)", "EAST (M)", "UP (M)", "")});
  for (std::size_t i = 0; i < shown; ++i) {
    const ReadingTest& t = *sorted[i];
    listing.line(
        fmt::format("   {:>6} {:>6} {:>5} {:>5} {:>11.3f} {:>10.3f}  {:>10.3f} {:>10.3f} "
                    "{:>10.3f}  {}",
                    t.line, t.sequence, t.leg_number, t.ssn, t.statistic, t.f_statistic,
                    t.blunder[0], t.blunder[1], t.blunder[2],
                    t.rejected                                             ? "REJECTED"
                    : family && t.statistic > level.per_reading.critical_q ? "FLAGGED"
                                                                           : ""));
  }
  listing.end_table();
  int w = 0;
  int tau = 0;
  for (const DifferenceTest& d : s.tests.differences) {
    w += d.w_rejected ? 1 : 0;
    tau += d.tau_rejected ? 1 : 0;
  }
  listing.line();
  listing.line(
      fmt::format(" DIFFERENCES REJECTED BY THE W-TEST {} AND BY THE TAU-TEST {} OF {} "
                  "(W = -V/SDV OF SECTION 8)",
                  w, tau, s.tests.differences.size()));
}

namespace {

// The weight function of section 13A in words, with its constant and its source.
std::string weight_words(const RobustResult& r) {
  if (r.estimator == Estimator::Huber)
    return fmt::format(
        " WEIGHT W = MIN(1, C / SQRT(T)), C**2 = {:.4f} (HUBER 1964, 1981): A BLUNDER'S "
        "INFLUENCE BOUNDED, NEVER REMOVED",
        r.critical);
  return fmt::format(
      " WEIGHT W = EXP(1 - T / C**2) ABOVE C**2 = {:.4f}, 1 BELOW (THE DANISH METHOD: KRARUP ET "
      "AL. 1980; KUBIK ET AL. 1985)",
      r.critical);
}

}  // namespace

void write_robust_estimation(Listing& listing, const RobustResult& r) {
  listing.subsection("13A",
                     "ROBUST ESTIMATION AT THE READING (ESTIMATOR=" + to_string(r.estimator) + ")");
  listing.line(
      " ITERATIVELY REWEIGHTED LEAST SQUARES: EACH READING WEIGHTED BY ITS T(Q=3), TESTED AT "
      "FULL WEIGHT AMONG THE OTHERS AS WEIGHTED");
  listing.line(weight_words(r));
  listing.line(
      "   C**2: THE CRITICAL VALUE OF THE T(Q=3) TEST AT THE LEVEL IN FORCE (SECTION 13); A "
      "READING THE TEST ACCEPTS KEEPS WEIGHT 1");
  listing.line(
      " THE POSITIONS PRINTED (SECTION 6) ARE THE LEAST SQUARES ONES; THESE WEIGHTS CHANGE NO "
      "OTHER SECTION");
  listing.line();
  listing.keep(4);
  listing.begin_table({fmt::format("   {:>9} {:>14} {:>16} {:>18}", "ITERATION", "DOWN-WEIGHTED",
                                   "LARGEST CHANGE", "VTPV (WEIGHTED)")});
  for (const RobustIteration& it : r.iterations)
    listing.line(fmt::format("   {:>9} {:>14} {:>16.6f} {:>18.6f}", it.number, it.down_weighted,
                             it.largest_change, it.vtpv));
  listing.end_table();
  if (r.converged)
    listing.line(fmt::format(" CONVERGED IN {} ITERATION{}: NO WEIGHT CHANGED BY MORE THAN {}",
                             r.iterations.size(), r.iterations.size() == 1 ? "" : "S",
                             kRobustWeightChange));
  else
    listing.line(" NOT CONVERGED: " + r.stopped);
  const auto below = std::count_if(r.readings.begin(), r.readings.end(),
                                   [](const RobustReading& x) { return x.weight < 0.1; });
  listing.line(fmt::format(" READINGS TESTED {}   DOWN-WEIGHTED {}   BELOW WEIGHT 0.1 {}", r.tested,
                           r.readings.size(), below));
  if (r.largest_horizontal_ssn != 0 || r.largest_vertical_ssn != 0)
    listing.line(
        fmt::format(" ROBUST MINUS LEAST SQUARES: LARGEST HORIZONTAL SHIFT {:.3f} M AT STATION {}, "
                    "VERTICAL {:.3f} M AT STATION {}",
                    r.largest_horizontal_shift, r.largest_horizontal_ssn, r.largest_vertical_shift,
                    r.largest_vertical_ssn));
  listing.line();
  if (r.readings.empty()) {
    listing.line(" NO READING IS DOWN-WEIGHTED");
    return;
  }
  listing.keep(4);
  listing.line(
      " DOWN-WEIGHTED READINGS, IN DECK ORDER (ESTIMATED BLUNDER WITH THE READING AT "
      "FULL WEIGHT)");
  listing.begin_table(
      {fmt::format("   {:>6} {:>6} {:>5} {:>5} {:>10} {:>11}  {:>10} {:>10} "
                   "{:>10}  {}",
                   "LINE", "SEQ", "LEG", "SSN", "WEIGHT", "T(Q=3)", "NORTH (M)", "EAST (M)",
                   "UP (M)", "SNOOPING")});
  for (const RobustReading& x : r.readings)
    listing.line(
        fmt::format("   {:>6} {:>6} {:>5} {:>5} {:>10.6f} {:>11.3f}  {:>10.3f} "
                    "{:>10.3f} {:>10.3f}  {}",
                    x.line, x.sequence, x.leg_number, x.ssn, x.weight, x.statistic, x.blunder[0],
                    x.blunder[1], x.blunder[2], x.also_suspect ? "SUSPECT" : ""));
  listing.end_table();
}

namespace {

std::string line_of(const ExternalReliability& e) {
  return e.line ? fmt::format("{}-{}", e.line_from_ssn, e.line_to_ssn) : "-";
}

// One line per reading in deck order: its card, its MDB and extents, then `external` of it.
template <typename External>
void write_reading_rows(Listing& listing, const SnoopingResult& s, External&& external) {
  for (std::size_t i = 0; i < s.tests.readings.size(); ++i) {
    const ReadingTest& t = s.tests.readings[i];
    if (!t.testable) {
      listing.line(
          fmt::format("   {:>6} {:>6} {:>5} {:>5}  NOT TESTABLE: THE ADJUSTMENT ABSORBS A "
                      "BLUNDER OF THIS READING",
                      t.line, t.sequence, t.leg_number, t.ssn));
      continue;
    }
    listing.line(fmt::format("   {:>6} {:>6} {:>5} {:>5} {:>9.3f} {:>9.3f} {:>9.3f} {:>9.3f}  ",
                             t.line, t.sequence, t.leg_number, t.ssn, t.mdb, t.mdb_extent[0],
                             t.mdb_extent[1], t.mdb_extent[2]) +
                 external(t, s.external.readings[i]));
  }
}

void write_exact_external(Listing& listing, const SnoopingResult& s) {
  const ExternalReliabilities& external = s.external;
  listing.line(
      " EXTERNAL RELIABILITY: THE LARGEST SHIFT OF A STATION COORDINATE AND OF A LENGTH "
      "(OVER ITS LENGTH) THAT THE UNDETECTED MDB CAUSES");
  listing.line(
      external.method == ExternalMethod::Auto
          ? fmt::format(" (EXTERNAL=AUTO: EXACT, ONE SOLVE PER READING, {} TESTABLE READINGS, "
                        "AT MOST {})",
                        external.testable, kExactExternalReadings)
          : std::string(" (EXTERNAL=EXACT: ONE SOLVE PER READING)"));
  listing.begin_table({fmt::format("   {:>6} {:>6} {:>5} {:>5} {:>9} {:>9} {:>9} {:>9}  {:>10} "
                                   "{:>5} {:<9} {:>13} {}",
                                   "LINE", "SEQ", "LEG", "SSN", "MDB (M)", "NORTH", "EAST", "UP",
                                   "SHIFT (M)", "SSN", "COMPONENT", "LENGTH", "LINE"),
                       ""});
  write_reading_rows(listing, s, [](const ReadingTest&, const ExternalReliability& e) {
    return fmt::format("{:>10.3f} {:>5} {:<9} {:>13} {}", e.coordinate, e.station_ssn,
                       to_string(e.component), length_ratio_text(e.length_ratio), line_of(e));
  });
}

// Baarda's bound: the shifts themselves would take one solve per reading. The listing gives the
// ratio and the length bound; the coordinate bound, BNR times the network's largest standard
// deviation (often a far elevation's), is in the JSON, since printed per reading it would read as
// a shift tens of times the real one.
void write_bounded_external(Listing& listing, const SnoopingResult& s) {
  const ExternalReliabilities& external = s.external;
  const std::string why = external.method == ExternalMethod::Auto
                              ? fmt::format("EXTERNAL=AUTO, {} TESTABLE READINGS, MORE THAN {}",
                                            external.testable, kExactExternalReadings)
                              : std::string("EXTERNAL=BOUND");
  listing.line(fmt::format(
      " EXTERNAL RELIABILITY ({}): BAARDA'S BIAS-TO-NOISE RATIO BNR, NOT THE SHIFTS", why));
  listing.line(
      " (EXTERNAL=EXACT GIVES THOSE, AT ONE SOLVE PER READING). THE UNDETECTED MDB MOVES NO "
      "COORDINATE BY MORE THAN BNR TIMES ITS SD");
  listing.line(
      " (SECTION 6) AND NO LENGTH BY MORE THAN BNR TIMES ITS SD (SECTION 9). LENGTH: BNR TIMES "
      "THE LARGEST SD OF A LENGTH");
  listing.line(fmt::format(" OVER THE LENGTH, {} (LINE {}), A BOUND ON THE CHANGE OF ANY LENGTH",
                           length_ratio_text(external.scale.length_ratio),
                           line_of(external.scale)));
  listing.begin_table(
      {fmt::format("   {:>6} {:>6} {:>5} {:>5} {:>9} {:>9} {:>9} {:>9}  {:>8} "
                   "{:>13}",
                   "LINE", "SEQ", "LEG", "SSN", "MDB (M)", "NORTH", "EAST", "UP", "BNR", "LENGTH"),
       ""});
  write_reading_rows(listing, s, [](const ReadingTest& t, const ExternalReliability& e) {
    return fmt::format("{:>8.3f} {:>13}", t.bias_to_noise, length_ratio_text(e.length_ratio));
  });
}

}  // namespace

void write_reliability(Listing& listing, const SnoopingResult& s) {
  const BMethodLevels& b = s.tests.levels;
  listing.line(
      fmt::format(" MINIMAL DETECTABLE BLUNDERS (MDB) WITH LAMBDA0 = {:.4f}, BETA0 = {}: "
                  "3-D (THE LARGEST OVER DIRECTIONS),",
                  b.lambda0, b.beta0));
  listing.line(" AND ITS NORTH, EAST, UP EXTENTS");
  if (s.external.exact)
    write_exact_external(listing, s);
  else
    write_bounded_external(listing, s);
  listing.end_table();
  // Per difference: the extremes (the full list is in the JSON).
  const auto& d = s.tests.differences;
  if (!d.empty()) {
    const auto [lo, hi] = std::minmax_element(
        d.begin(), d.end(), [](const auto& a, const auto& c) { return a.mdb < c.mdb; });
    listing.line();
    listing.line(
        fmt::format(" MDB OF ONE DIFFERENCE COMPONENT, SIGMA SQRT(LAMBDA0 / R): SMALLEST "
                    "{:.3f} M, LARGEST {:.3f} M (ALL OF THEM IN THE JSON)",
                    lo->mdb, hi->mdb));
  }
}

void write_variance_components(Listing& listing, const VarianceEstimation& e, double alpha) {
  listing.line(fmt::format(
      " VARIANCE COMPONENTS (VCE={}), FOERSTNER'S ESTIMATOR ITERATED: {} "
      "ADJUSTMENTS, {}",
      to_string(e.grouping), e.iterations, e.converged ? "CONVERGED" : "NOT CONVERGED"));
  listing.line(fmt::format(
      " A FACTOR IS APPLIED WHERE IT DIFFERS FROM 1 AT ALPHA = {} (TWO-SIDED CHI-SQUARE OF "
      "FACTOR X REDUNDANCY);",
      alpha));
  listing.line(
      " ELSEWHERE THE A-PRIORI STANDARD ERROR STANDS. THE ADJUSTMENT PRINTED USES THE FACTORS "
      "APPLIED");
  listing.begin_table({fmt::format("   {:<32} {:>6} {:>11} {:>10} {:>10}  {:>12} {:>12}  {}",
                                   "GROUP", "OBS", "REDUNDANCY", "FACTOR", "SD FACTOR",
                                   "A-PRIORI (M)", "ESTIMATED (M)", "APPLIED")});
  for (const VarianceComponent& c : e.components)
    listing.line(
        fmt::format("   {:<32} {:>6} {:>11.2f} {:>10.4f} {:>10.4f}  {:>12.4f} {:>12.4f}  {}",
                    c.name, c.observations, c.redundancy, c.factor, c.factor_sd, c.sd_a_priori,
                    c.sd_estimated, c.applied ? "YES" : "NO, NOT DIFFERENT FROM 1"));
  listing.end_table();
}

}  // namespace inertc
