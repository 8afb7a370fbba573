// The listing sections of one adjustment: 4 iterations, 5 statistics, 6 adjusted positions,
// 7 system parameters, 8 residuals (docs/LISTING.md), and the table of sections 1-11.
#include "inertc/report/listing_adjustment.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "inertc/adjustment/adjustment.hpp"
#include "inertc/adjustment/adjustment_report.hpp"
#include "inertc/report/format.hpp"
#include "inertc/report/listing_accuracy.hpp"
#include "inertc/report/listing_ordering.hpp"
#include "inertc/report/listing_plan.hpp"
#include "inertc/report/listing_quality.hpp"
#include "inertc/report/listing_study.hpp"
#include "inertc/report/quality_report.hpp"
#include "inertc/report/search_report.hpp"
#include "inertc/results/run_results.hpp"

namespace inertc {

namespace {

/// A label and a value right-aligned after it, in the manner of section 1's count lines.
std::string value_line(std::string_view label, std::string_view value,
                       std::string_view remark = {}) {
  return fmt::format("   {:<44}{:>14}   {}", label, value, remark);
}

std::string count_text(long long n) {
  return fmt::format("{}", n);
}

/// A number inside a sentence: no column to fit, so no padding.
std::string compact(double value, int decimals) {
  return fmt::format("{:.{}f}", value, decimals);
}

std::string optional_fixed(const std::optional<double>& value, int width, int decimals) {
  return value ? fixed(*value, width, decimals) : fmt::format("{:>{}}", "-", width);
}

// ---------------------------------------------------------------- 4. iterations

std::string iteration_row(std::string_view number, std::string_view correction,
                          std::string_view unknown, std::string_view vtpv, std::string_view df,
                          std::string_view variance) {
  return fmt::format("   {:>9}  {:>16}  {:<56}{:>18}{:>8}{:>14}", number, correction, unknown, vtpv,
                     df, variance);
}

/// The unknown of an iteration's largest correction, unless that correction prints as zero:
/// then which of the vanishing corrections is largest is rounding noise, and naming one would
/// make the listing differ between compilers.
std::string correction_unknown(const Deck& deck, const AdjustmentResult& result,
                               const IterationRecord& record) {
  constexpr double kHalfLastDigit = 0.5e-7;  // of metres(..., 7)
  if (record.largest_correction < kHalfLastDigit) return "(EVERY CORRECTION BELOW 0.00000005 m)";
  return describe_unknown(deck, result.unknowns, record.largest_unknown);
}

void write_convergence(Listing& listing, const Deck& deck, const AdjustmentResult& result) {
  listing.line();
  if (result.converged) {
    const IterationRecord& last = result.iterations.back();
    listing.line(
        fmt::format(" ADJUSTMENT CONVERGED: THE LARGEST CORRECTION OF ITERATION {}, {} m, IS BELOW "
                    "CONVERGE = {} m",
                    last.number, compact(last.largest_correction, 7), deck.options.converge));
  } else {
    for (const std::string& line :
         wrap_words("ADJUSTMENT NOT CONVERGED: " + convergence_failure(deck, result),
                    Listing::kWidth, " ", "   "))
      listing.line(line);
    listing.line(
        " THE RESULTS BELOW ARE THOSE OF THE LAST ITERATION; THEY ARE NOT A CONVERGED "
        "SOLUTION");
  }
}

}  // namespace

void write_iterations(Listing& listing, const Deck& deck, const AdjustmentResult& result) {
  listing.section(Section::Iterations);
  listing.line(
      fmt::format(" GAUSS-NEWTON ITERATION (THESIS 3.2), AT MOST MAXITER = {}. "
                  "CORRECTIONS OF LATITUDE AND LONGITUDE IN METRES ON THE GROUND.",
                  deck.options.max_iterations));
  listing.line();
  listing.begin_table({iteration_row("ITERATION", "LARGEST CORRECTION", "OF THE UNKNOWN", "VTPV",
                                     "DF", "VARIANCE OF"),
                       iteration_row("", "", "", "", "", "UNIT WEIGHT")});
  for (const IterationRecord& r : result.iterations)
    listing.line(iteration_row(count_text(r.number), metres(r.largest_correction, 12, 7),
                               correction_unknown(deck, result, r), fixed(r.vtpv, 18, 6),
                               count_text(r.degrees_of_freedom),
                               optional_fixed(r.variance_of_unit_weight, 14, 6)));
  listing.end_table();
  for (const IterationRecord& r : result.iterations)
    if (r.factor_of_iteration != r.number)
      for (const std::string& line :
           wrap_words(fmt::format("ITERATION {}: THE CORRECTION BY {} STEPS OF CONJUGATE GRADIENTS "
                                  "PRECONDITIONED WITH THE FACTOR OF ITERATION {}, WITHOUT "
                                  "FACTORISING N AGAIN (THE SAME CORRECTION TO ROUNDING)",
                                  r.number, r.conjugate_gradient_steps, r.factor_of_iteration),
                      Listing::kWidth, " ", "   "))
        listing.line(line);
  write_convergence(listing, deck, result);
}

// ---------------------------------------------------------------- 5. statistics

namespace {

void write_counts(Listing& listing, const AdjustmentResult& result) {
  const ObservationCounts counts = count_observations(result);
  listing.keep(12);
  listing.line(" OBSERVATIONS");
  listing.line(value_line("INERTIAL COORDINATE DIFFERENCES (EQ. 3.2)",
                          count_text(counts.inertial_differences)));
  listing.line(
      value_line("HELD-COORDINATE OBSERVATIONS (*FX*)", count_text(counts.held_coordinates)));
  listing.line(value_line("PARAMETER WEIGHTS (*PW*)", count_text(counts.parameter_weights)));
  listing.line(value_line("ALL OBSERVATIONS (N)", count_text(result.observation_count())));
  listing.line();
  listing.line(" UNKNOWNS");
  listing.line(value_line("STATION COORDINATES", count_text(result.unknowns.station_unknowns())));
  listing.line(value_line("SYSTEM PARAMETERS", count_text(result.unknowns.parameter_unknowns())));
  listing.line(value_line("ALL UNKNOWNS (U)", count_text(result.unknown_count())));
  listing.line();
}

void write_variance(Listing& listing, const AdjustmentResult& result) {
  listing.keep(6);
  listing.line(
      value_line("DEGREES OF FREEDOM (DF = N - U)", count_text(result.degrees_of_freedom)));
  listing.line(value_line("VTPV", fixed(result.vtpv, 14, 6)));
  listing.line(value_line("A-PRIORI VARIANCE OF UNIT WEIGHT",
                          fixed(result.a_priori_variance, 14, 6), "SIGMA0**2 (VARIANCE=)"));
  const std::optional<double> variance = result.variance_of_unit_weight;
  listing.line(value_line("VARIANCE OF UNIT WEIGHT", optional_fixed(variance, 14, 6),
                          variance ? "VTPV / DF (EQ. 3.9)" : "NONE: DF IS NOT POSITIVE"));
  const std::optional<double> sd =
      variance ? std::optional<double>(std::sqrt(*variance)) : std::nullopt;
  listing.line(value_line("STANDARD DEVIATION OF UNIT WEIGHT", optional_fixed(sd, 14, 6)));
  listing.line();
}

std::string verdict(const ChiSquareTest& test) {
  if (test.accepted) return "ACCEPTED: THE VARIANCE OF UNIT WEIGHT AGREES WITH ITS A-PRIORI VALUE";
  if (test.statistic > test.upper)
    return "REJECTED: THE VARIANCE OF UNIT WEIGHT IS TOO LARGE (A BLUNDER, A MODEL OR ALLOCATION "
           "TOO "
           "COARSE, A-PRIORI ERRORS TOO SMALL)";
  return "REJECTED: THE VARIANCE OF UNIT WEIGHT IS TOO SMALL (A-PRIORI STANDARD ERRORS TOO LARGE)";
}

void write_chi_square(Listing& listing, const AdjustmentResult& result) {
  listing.keep(6);
  if (!result.chi_square) {
    listing.line(" CHI-SQUARE TEST OF THE VARIANCE OF UNIT WEIGHT (THESIS 3.3.4)");
    listing.line("   NOT MADE: THE ADJUSTMENT HAS NO DEGREES OF FREEDOM");
    listing.line();
    return;
  }
  const ChiSquareTest& t = *result.chi_square;
  listing.line(
      fmt::format(" CHI-SQUARE TEST OF THE VARIANCE OF UNIT WEIGHT (THESIS 3.3.4), "
                  "TWO-SIDED, ALPHA = {}, DF = {}",
                  t.alpha, t.df));
  listing.line(value_line("STATISTIC", fixed(t.statistic, 14, 6), "VTPV / SIGMA0**2"));
  listing.line(value_line("ACCEPTANCE INTERVAL, LOWER BOUND", fixed(t.lower, 14, 6),
                          fmt::format("CHI-SQUARE QUANTILE AT ALPHA/2 = {}", t.alpha / 2)));
  listing.line(value_line("ACCEPTANCE INTERVAL, UPPER BOUND", fixed(t.upper, 14, 6),
                          fmt::format("CHI-SQUARE QUANTILE AT 1 - ALPHA/2 = {}", 1 - t.alpha / 2)));
  listing.line("   " + verdict(t));
  listing.line(value_line("ONE-SIDED TEST (THESIS 3.3.4), UPPER BOUND",
                          fixed(t.one_sided_upper, 14, 6),
                          fmt::format("CHI-SQUARE QUANTILE AT 1 - ALPHA = {}", 1 - t.alpha)));
  listing.line(t.one_sided_accepted
                   ? "   ONE-SIDED: ACCEPTED, THE STATISTIC DOES NOT EXCEED THE UPPER BOUND"
                   : "   ONE-SIDED: REJECTED, THE STATISTIC EXCEEDS THE UPPER BOUND");
  listing.line();
}

// The list is made from the determinacy, which no ordering changes; the pivot ratio of the
// order in hand is shown beside it for the singularity test it serves.
void write_poorly_determined(Listing& listing, const AdjustmentResult& result) {
  listing.keep(4);
  listing.line(
      fmt::format(" POORLY DETERMINED UNKNOWNS: DETERMINACY (PIVOT RATIO IF ELIMINATED LAST, "
                  "1/(N(K,K) Q(K,K)), THE SAME IN EVERY ORDER) BELOW {}",
                  scientific(kPoorDeterminacy, 0, 0)));
  if (result.poorly_determined.empty())
    listing.line("   NONE");
  else
    listing.line(fmt::format("   {:<70}{:>12}{:>27}", "UNKNOWN", "DETERMINACY",
                             "PIVOT RATIO IN THIS ORDER"));
  for (const PoorlyDetermined& p : result.poorly_determined)
    listing.line(fmt::format("   {:<70}{}{}", p.description, scientific(p.determinacy, 12, 3),
                             scientific(p.pivot_ratio, 27, 3)));
  // The pivots are those of the iterations' last factorisation, which is not the last
  // iteration's when that one was solved with an earlier factor.
  if (!result.poorly_determined.empty() && !result.iterations.empty() &&
      result.iterations.back().factor_of_iteration != result.iterations.back().number)
    listing.line(fmt::format("   PIVOT RATIOS OF THE FACTORISATION OF ITERATION {}",
                             result.iterations.back().factor_of_iteration));
  listing.line();
}

}  // namespace

void write_statistics(Listing& listing, const Deck& /*deck*/, const AdjustmentResult& result) {
  listing.section(Section::Statistics);
  write_counts(listing, result);
  write_variance(listing, result);
  write_chi_square(listing, result);
  write_poorly_determined(listing, result);
}

// ---------------------------------------------------------------- 6. adjusted positions

namespace {

std::string flags(const AdjustedStation& s) {
  std::string text;
  if (s.held) text += "HELD";
  if (s.is_new) text += text.empty() ? "NEW" : " NEW";
  return text;
}

}  // namespace

void write_adjusted_positions(Listing& listing, const Deck& deck, const AdjustmentResult& result) {
  listing.section(Section::AdjustedPositions);
  listing.line(" ON THE ELLIPSOID " + deck.ellipsoid.name() +
               ". SHIFTS: ADJUSTED MINUS PRELIMINARY POSITION.");
  listing.line(" STANDARD DEVIATIONS (SD) WITH THE A-PRIORI VARIANCE OF UNIT WEIGHT (EQ. 3.10).");
  listing.line();
  listing.begin_table(
      {fmt::format("   {:>6}  {:<30}  {:<16}  {:<17}  {:>14}  {}", "SSN", "NAME", "LATITUDE",
                   "LONGITUDE", "ELEVATION", "FLAGS"),
       fmt::format("   {:>6}  {:<30}  {:>14}{:>14}{:>14}  {:>12}{:>12}{:>12}", "", "",
                   "SHIFT NORTH", "SHIFT EAST", "SHIFT UP", "SD NORTH", "SD EAST", "SD UP")});
  for (const AdjustedStation& s : adjusted_stations(deck, result)) {
    listing.keep(2);
    listing.line(fmt::format("   {:>6}  {:<30}  {}  {}  {}  {}", s.ssn, s.name,
                             latitude_dms(s.latitude), longitude_dms(s.longitude),
                             metres(s.elevation, 12, 4), flags(s)));
    listing.line(fmt::format("   {:>6}  {:<30}  {}{}{}  {}{}{}", "", "",
                             metres(s.shift_north, 12, 4), metres(s.shift_east, 12, 4),
                             metres(s.shift_up, 12, 4), metres(s.sd_north, 10, 4),
                             metres(s.sd_east, 10, 4), metres(s.sd_up, 10, 4)));
  }
  listing.end_table();
  listing.line();
}

// ---------------------------------------------------------------- 7. system parameters

namespace {

/// Leg numbers with consecutive runs written as ranges: "1-4, 7, 9-12".
std::string leg_ranges(const std::vector<int>& legs) {
  std::string text;
  for (std::size_t i = 0; i < legs.size();) {
    std::size_t j = i;
    while (j + 1 < legs.size() && legs[j + 1] == legs[j] + 1) ++j;
    if (!text.empty()) text += ", ";
    text += j == i ? fmt::format("{}", legs[i]) : fmt::format("{}-{}", legs[i], legs[j]);
    i = j + 1;
  }
  return text.empty() ? "NONE" : text;
}

std::string parameter_row(std::string_view category, std::string_view number, std::string_view unit,
                          std::string_view value, std::string_view sd, std::string_view ratio,
                          std::string_view legs) {
  return fmt::format("   {:<10}{:>6}  {:<10}{:>16}{:>16}{:>12}   {}", category, number, unit, value,
                     sd, ratio, legs);
}

}  // namespace

void write_system_parameters(Listing& listing, const Deck& deck, const AdjustmentResult& result) {
  listing.section(Section::SystemParameters);
  const std::vector<AdjustedParameter> parameters = adjusted_parameters(deck, result);
  const ObservationModel& model = observation_model(deck.options.model);
  if (parameters.empty()) {
    listing.line(" NONE: EVERY CATEGORY IS LEFT OUT OF THE MODEL");
    listing.line();
    return;
  }
  listing.line(
      " THE NINE SYSTEM PARAMETERS OF EQ. 3.2; SD: A-PRIORI VARIANCE OF UNIT WEIGHT; "
      "VALUE/SD IS THE NORMALIZED PARAMETER");
  listing.line();
  listing.begin_table(
      {parameter_row("CATEGORY", "NUMBER", "UNIT", "VALUE", "SD", "VALUE/SD", "LEGS USING IT")});
  int category = -1;
  for (const AdjustedParameter& p : parameters) {
    if (p.category != category && category >= 0) listing.line();
    category = p.category;
    listing.line(parameter_row(system_parameter_name(p.category), count_text(p.number),
                               model.term(p.category).unit, scientific(p.value, 16, 6),
                               scientific(p.sd, 16, 6), optional_fixed(p.normalized(), 12, 2),
                               leg_ranges(p.legs)));
  }
  listing.end_table();
  listing.line();
}

// ---------------------------------------------------------------- 8. residuals

namespace {

/// How many of the largest |V/SDV| are listed again.
constexpr std::size_t kLargestShown = 10;

std::string residual_row(std::string_view number, std::string_view leg, std::string_view from,
                         std::string_view to, std::string_view component, std::string_view observed,
                         std::string_view computed, std::string_view v, std::string_view sd,
                         std::string_view ratio, std::string_view redundancy,
                         std::string_view line) {
  // Wide station and leg numbers (NUMBERS=WIDE) take their room from the OBSERVED column's
  // leading blanks, so that the row still fits the page.
  const std::string numbers = column(number, 6) + column(leg, 6) + column(from, 6) + column(to, 6);
  const int observed_width = std::max(14, 19 - (static_cast<int>(numbers.size()) - 24));
  return fmt::format("   {}  {:<10}{:>{}}{:>19}{:>12}{:>12}{:>9}{:>11}{:>7}", numbers, component,
                     observed, observed_width, computed, v, sd, ratio, redundancy, line);
}

std::string component_name(const ObservationReport& o) {
  if (o.kind == ObservationKind::ParameterWeight)
    return fmt::format("{} {}", system_parameter_name(o.category), o.parameter);
  switch (o.component) {
    case Component::Latitude:
      return "LATITUDE";
    case Component::Longitude:
      return "LONGITUDE";
    case Component::Elevation:
      return "ELEVATION";
  }
  return "?";
}

/// An observed or computed value: differences in metres, held coordinates as angles or
/// metres, parameter weights in E-notation.
std::string observation_value(const ObservationReport& o, double value) {
  switch (o.kind) {
    case ObservationKind::InertialDifference:
      return metres(value * o.metres_per_unit, 15, 4);
    case ObservationKind::HeldCoordinate:
      if (o.component == Component::Latitude) return latitude_dms(value);
      if (o.component == Component::Longitude) return longitude_dms(value);
      return metres(value, 15, 4);
    case ObservationKind::ParameterWeight:
      return scientific(value, 17, 6);
  }
  return {};
}

std::string optional_int(const std::optional<int>& n) {
  return n ? count_text(*n) : "-";
}

std::string report_row(const ObservationReport& o) {
  const bool parameter = o.kind == ObservationKind::ParameterWeight;
  const std::string v = parameter ? scientific(o.v, 12, 3) : fixed(o.v, 12, 4);
  const std::string sd = parameter ? scientific(o.sd_v, 12, 3) : fixed(o.sd_v, 12, 4);
  const std::string leg = o.kind == ObservationKind::HeldCoordinate    ? "*FX*"
                          : o.kind == ObservationKind::ParameterWeight ? "*PW*"
                                                                       : optional_int(o.leg);
  return residual_row(count_text(o.number), leg, optional_int(o.from), optional_int(o.to),
                      component_name(o), observation_value(o, o.observed),
                      observation_value(o, o.computed), v, sd, optional_fixed(o.v_over_sd, 9, 2),
                      fixed(o.redundancy, 11, 4), count_text(o.line));
}

void begin_residual_table(Listing& listing) {
  listing.begin_table(
      {residual_row("OBS.", "LEG", "FROM", "TO", "COMPONENT", "OBSERVED", "COMPUTED", "V = C - O",
                    "SD OF V", "V/SDV", "REDUNDANCY", "DECK"),
       residual_row("NO.", "", "SSN", "SSN", "", "", "", "(M)", "(M)", "", "", "LINE")});
}

void write_largest(Listing& listing, const std::vector<ObservationReport>& reports) {
  std::vector<const ObservationReport*> ranked;
  for (const ObservationReport& o : reports)
    if (o.v_over_sd) ranked.push_back(&o);
  // Ties keep observation order, so that the listing does not depend on the sort.
  std::stable_sort(ranked.begin(), ranked.end(), [](const auto* a, const auto* b) {
    return std::abs(*a->v_over_sd) > std::abs(*b->v_over_sd);
  });
  ranked.resize(std::min(ranked.size(), kLargestShown));
  listing.keep(static_cast<int>(ranked.size()) + 6);
  listing.line(fmt::format(" THE {} LARGEST |V/SDV|", ranked.size()));
  begin_residual_table(listing);
  for (const ObservationReport* o : ranked) listing.line(report_row(*o));
  listing.end_table();
  listing.line();
}

}  // namespace

void write_residuals(Listing& listing, const Deck& deck, const AdjustmentResult& result) {
  listing.section(Section::Residuals);
  const std::vector<ObservationReport> reports = observation_reports(deck, result);
  // Two lines: as one it ran past column 132 and was broken in the middle of a word.
  listing.line(" V = C - O: COMPUTED (ADJUSTED) MINUS OBSERVED (EQ. 3.8).");
  listing.line(" INERTIAL DIFFERENCES IN METRES: LATITUDE TIMES M, LONGITUDE TIMES N COS(LAT).");
  listing.line(
      " HELD COORDINATES (LEG *FX*) AS ANGLES OR METRES; PARAMETER WEIGHTS (LEG *PW*) IN "
      "THE UNITS OF EQ. 3.2.");
  listing.line(
      " SD OF V WITH THE A-PRIORI VARIANCE OF UNIT WEIGHT. V/SDV IS NOT DEFINED (-) FOR AN "
      "OBSERVATION WITHOUT REDUNDANCY.");
  listing.line(
      " THE REDUNDANCY NUMBERS SUM TO DF. DECK LINE: THE READING AT THE END OF A DIFFERENCE, "
      "OR THE *FX* OR *PW* RECORD.");
  listing.line();
  begin_residual_table(listing);
  std::optional<int> leg;
  ObservationKind kind = ObservationKind::InertialDifference;
  for (const ObservationReport& o : reports) {
    if (o.number > 1 && (o.leg != leg || o.kind != kind)) listing.line();
    leg = o.leg;
    kind = o.kind;
    listing.line(report_row(o));
  }
  listing.end_table();
  listing.line();
  write_largest(listing, reports);
}

// ---------------------------------------------------------------- the section table

namespace {

/// What every section's entry reads.
struct RunView {
  const Deck& deck;
  const RunResults& results;
  const ListingOptions& options;
};

/// Why a section is left out of this run's listing; none: it is printed.
using LeftOut = std::optional<std::string> (*)(const RunView&);
using SectionWriter = void (*)(Listing&, const RunView&);

struct SectionEntry {
  Section section;
  LeftOut left_out;
  SectionWriter write;
};

std::optional<std::string> always_printed(const RunView&) {
  return std::nullopt;
}

template <PrintSection kind>
std::optional<std::string> unless_asked(const RunView& r) {
  if (r.deck.options.prints(kind)) return std::nullopt;
  return not_asked_for(r.deck.options);
}

template <typename T>
std::optional<std::string> unless_computed(const Computed<T>& result) {
  if (result.has_value()) return std::nullopt;
  return result.reason;
}

/// A plan made noise-free readings: the iterations, statistics, parameters and residuals of
/// their adjustment say nothing of the survey (zero corrections and residuals).
std::optional<std::string> unless_noise_free_plan(const RunView& r) {
  if (!r.results.plan.has_value() || r.results.plan->readings_given) return std::nullopt;
  return "a plan of noise-free readings: nothing to show (the SURVEY PLAN section is the plan)";
}

// The order of docs/LISTING.md. A new section is one more entry: when it is left out, and
// its writer, which prints only what RunResults holds.
constexpr SectionEntry kSections[] = {
    {Section::Summary, always_printed,
     [](Listing& l, const RunView& r) {
       l.section(Section::Summary);
       // What the data decide of the allocation, and what they leave open (section 11): what
       // a surveyor reads first.
       if (r.results.search.has_value() && r.results.search->confidence_set) {
         write_confidence_letters(l, *r.results.search->confidence_set);
         l.line();
       }
       write_quality_summary(l, summarize_quality(r.deck, r.results));
       l.new_page();
     }},
    {Section::DeckSummary, always_printed,
     [](Listing& l, const RunView& r) {
       write_deck_summary(l, r.deck, r.options.deck_text);
       write_deck_checks(l, r.deck, r.results.checks);
     }},
    {Section::ParameterAllocation, always_printed,
     [](Listing& l, const RunView& r) { write_allocation(l, r.deck); }},
    {Section::Reordering, always_printed,
     [](Listing& l, const RunView& r) {
       write_ordering(l, r.results.adjustment.ordering_report, r.options.print_times);
     }},
    {Section::Iterations, unless_noise_free_plan,
     [](Listing& l, const RunView& r) { write_iterations(l, r.deck, r.results.adjustment); }},
    {Section::Statistics, unless_noise_free_plan,
     [](Listing& l, const RunView& r) {
       write_statistics(l, r.deck, r.results.adjustment);
       write_geometry_notes(l, r.results.geometry);
     }},
    {Section::AdjustedPositions, always_printed,
     [](Listing& l, const RunView& r) {
       write_adjusted_positions(l, r.deck, r.results.adjustment);
       write_station_ellipses(l, r.deck, r.results.station_quality, r.results.confidence);
       if (r.results.projected)
         write_projected_positions(l, r.results.station_quality, *r.results.projected);
     }},
    {Section::SystemParameters, unless_noise_free_plan,
     [](Listing& l, const RunView& r) {
       write_system_parameters(l, r.deck, r.results.adjustment);
     }},
    {Section::Residuals,
     [](const RunView& r) {
       if (auto plan = unless_noise_free_plan(r)) return plan;
       return unless_asked<PrintSection::Residuals>(r);
     },
     [](Listing& l, const RunView& r) { write_residuals(l, r.deck, r.results.adjustment); }},
    {Section::LengthAccuracies, unless_asked<PrintSection::Accuracy>,
     [](Listing& l, const RunView& r) {
       write_length_accuracies(l, r.deck, r.results.accuracy);
       write_posterior_accuracies(l, r.deck, r.results.accuracy);
       write_relative_ellipses(l, r.results.relative_quality, r.results.confidence);
       write_fgdc_accuracies(l, r.results.fgdc);
     }},
    {Section::Correlations,
     [](const RunView& r) { return unless_computed(r.results.correlations); },
     [](Listing& l, const RunView& r) {
       write_correlations(l, r.deck, r.results.adjustment, *r.results.correlations);
     }},
    {Section::Study,
     [](const RunView& r) {
       return r.results.search.has_value() ? std::nullopt : unless_computed(r.results.study);
     },
     [](Listing& l, const RunView& r) {
       if (r.results.study.has_value())
         write_study(l, *r.results.study, &r.deck);
       else
         l.section(Section::Study);
       if (!r.results.search.has_value()) return;
       if (r.results.study.has_value()) l.line();
       write_allocation_search(l, *r.results.search, r.options.print_times);
     }},
    {Section::VarianceComponents,
     [](const RunView& r) { return unless_computed(r.results.variance_components); },
     [](Listing& l, const RunView& r) {
       l.section(Section::VarianceComponents);
       write_variance_components(l, *r.results.variance_components, r.deck.options.alpha);
     }},
    {Section::BlunderDetection,
     [](const RunView& r) {
       // Noise-free readings have nothing to test; their reliability (section 14) is the
       // design's and stays.
       if (auto plan = unless_noise_free_plan(r)) return plan;
       return unless_computed(r.results.blunders);
     },
     [](Listing& l, const RunView& r) {
       l.section(Section::BlunderDetection);
       write_blunder_detection(l, r.deck, *r.results.blunders);
       if (r.results.robust.has_value()) write_robust_estimation(l, *r.results.robust);
     }},
    {Section::Reliability, [](const RunView& r) { return unless_computed(r.results.blunders); },
     [](Listing& l, const RunView& r) {
       l.section(Section::Reliability);
       write_reliability(l, *r.results.blunders);
     }},
    {Section::SurveyPlan, [](const RunView& r) { return unless_computed(r.results.plan); },
     [](Listing& l, const RunView& r) {
       write_survey_plan(l, r.deck, r.results.accuracy, *r.results.plan);
     }},
};

}  // namespace

void write_listing(Listing& listing, const Deck& deck, const RunResults& results,
                   const ListingOptions& options) {
  const RunView view{deck, results, options};
  for (const SectionEntry& entry : kSections) {
    if (const auto reason = entry.left_out(view))
      listing.skip(entry.section, *reason);
    else
      entry.write(listing, view);
  }
}

}  // namespace inertc
