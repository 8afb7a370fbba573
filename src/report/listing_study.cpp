// Listing section 11: the allocation study (docs/LISTING.md; thesis Appendices 1-3, Table 3).
#include "inertc/report/listing_study.hpp"

#include <fmt/format.h>

#include <cctype>
#include <cmath>
#include <sstream>

#include "inertc/report/format.hpp"
#include "inertc/study/study.hpp"

namespace inertc {

namespace {

std::string line_text(const Deck* deck, const Line& line) {
  if (!deck) return {};
  return fmt::format("{}-{}", deck->network.stations[line.from].ssn,
                     deck->network.stations[line.to].ssn);
}

// Which schemes lie in the confidence set of the study's own finest scheme: beside the nested
// F-tests of the tables, the one test per scheme whose level holds for the true allocation.
void write_confidence_marks(Listing& listing, const Study& study) {
  if (!study.finest) return;
  std::string inside, outside, apart;
  for (std::size_t i = 0; i < study.rows.size(); ++i) {
    const std::optional<bool>& in = study.in_confidence_set[i];
    if (study.rows[i].failed) continue;
    std::string& list = !in ? apart : (*in ? inside : outside);
    list += " " + study.rows[i].code;
  }
  listing.keep(4);
  for (const std::string& text : wrap_words(
           fmt::format("IN THE CONFIDENCE SET OF THE STUDY'S FINEST SCHEME {} (F-TEST AGAINST IT "
                       "NOT REJECTED AT ALPHA = {:g}):{}",
                       study.rows[*study.finest].code, study.alpha,
                       inside.empty() ? " NONE" : inside),
           Listing::kWidth, " ", "   "))
    listing.line(text);
  for (const std::string& text :
       wrap_words("REJECTED AGAINST IT:" + (outside.empty() ? std::string(" NONE") : outside),
                  Listing::kWidth, " ", "   "))
    listing.line(text);
  if (!apart.empty())
    for (const std::string& text :
         wrap_words("NOT NESTED IN IT (NO F-TEST):" + apart, Listing::kWidth, " ", "   "))
      listing.line(text);
  listing.line();
}

void write_summary(Listing& listing, const Study& study, const Deck* deck) {
  int failed = 0;
  for (const StudyRow& r : study.rows) failed += r.failed ? 1 : 0;
  listing.line(fmt::format(
      " SCHEMES: {}   ADJUSTED: {}   FAILED: {}   SIGNIFICANCE LEVEL ALPHA: {}", study.rows.size(),
      study.rows.size() - failed, failed, fmt::format("{:g}", study.alpha)));
  listing.line(study.basis == NestingBasis::Allocations
                   ? " NESTING OF SCHEMES CHECKED FROM THE ALLOCATIONS OF THIS NETWORK"
                   : " NESTING OF SCHEMES FROM THE LETTERS OF FIGURE 2 (NO NETWORK GIVEN)");
  listing.line();
  const bool adjusted = study.basis == NestingBasis::Allocations;
  listing.keep(6);
  std::vector<std::string> heading{
      "   NO. SCHEME     PARAMS      DF           VTPV   VARIANCE  CHI-SQUARE   MIN RATIO (SHIFT)"
      "   SHIFT (M)   3 SIGMA (M)  LINE"};
  listing.begin_table(heading);
  for (std::size_t i = 0; i < study.rows.size(); ++i) {
    const StudyRow& r = study.rows[i];
    if (r.failed) {
      listing.line(fmt::format("  {:>4} {:<9}  FAILED: {}", i + 1, r.code, r.failure));
      continue;
    }
    std::string text =
        fmt::format("  {:>4} {:<9} {:>7} {:>7} {} {}", i + 1, r.code,
                    adjusted ? std::to_string(r.parameters) : std::string(), r.degrees_of_freedom,
                    fixed(r.vtpv, 14, 4),
                    r.variance_of_unit_weight ? fixed(*r.variance_of_unit_weight, 10, 4)
                                              : std::string(10, ' '));
    if (r.chi_square)
      text += fmt::format("  {:<10}", r.chi_square->accepted ? "ACCEPTED" : "REJECTED");
    else
      text += std::string(12, ' ');
    if (r.min_shift)
      text += fmt::format("   {:>17} {} {}  {}", ratio_text(r.min_shift->ratio, kStudyRatio),
                          fixed(r.min_shift->shift, 11, 3), fixed(r.min_shift->three_sigma, 13, 3),
                          line_text(deck, r.min_shift->line));
    listing.line(text);
  }
  listing.end_table();
  listing.line();
  write_confidence_marks(listing, study);
}

std::string cell_text(const Study& study, const FTestCell& cell) {
  switch (cell.status) {
    case FTestCell::Status::Tested: {
      const FTest& t = study.comparisons[*cell.comparison].test;
      return fixed(t.probability, 6, 3) + (t.rejected ? "*" : " ");
    }
    case FTestCell::Status::Missing:
      return "     - ";
    case FTestCell::Status::NotNested:
      return "  N.N. ";
    case FTestCell::Status::Equivalent:
      return "   =   ";
  }
  return {};
}

void write_table(Listing& listing, const Study& study, const FTestTable& table) {
  listing.keep(18);
  listing.line(fmt::format(" F-TEST RESULTS, APPENDIX {} TABLE {}: {}", table.appendix,
                           table.number, table.title));
  std::string heading = "   FINE : COARSE  ";
  for (const std::string& c : table.columns) heading += fmt::format("{:>9}", c);
  listing.line(heading);
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    std::string text = fmt::format("   {:<15}", table.rows[r]);
    for (const FTestCell& cell : table.cells[r]) text += "  " + cell_text(study, cell);
    listing.line(text);
  }
  listing.line();
}

void write_tables(Listing& listing, const Study& study) {
  listing.line(
      " PROBABILITY OF REJECTING H0 (THE CONSTRAINED PARAMETERS ARE EQUAL), THESIS SECTION "
      "3.3.1:");
  listing.line(
      " THE F(DF2-DF1, DF1) DISTRIBUTION FUNCTION AT F = ((VTPV2-VTPV1)/(DF2-DF1)) / "
      "(VTPV1/DF1)");
  listing.line(
      fmt::format(" * REJECTED AT ALPHA = {}   - SCHEME NOT IN THE STUDY OR FAILED   "
                  "N.N. NOT NESTED HERE   = SAME DEGREES OF FREEDOM",
                  fmt::format("{:g}", study.alpha)));
  listing.line();
  std::size_t in_tables = 0;
  for (const FTestTable& table : study.tables) {
    write_table(listing, study, table);
    for (const auto& row : table.cells)
      for (const FTestCell& cell : row) in_tables += cell.status == FTestCell::Status::Tested;
  }
  listing.line(
      fmt::format(" NESTED PAIRS TESTED: {}; OUTSIDE THE TABLES ABOVE: {} (ALL ARE IN "
                  "THE JSON OUTPUT)",
                  study.comparisons.size(), study.comparisons.size() - in_tables));
  listing.line();
}

void write_ranking(Listing& listing, const Study& study, const Deck* deck) {
  if (study.ranking.empty()) return;
  listing.keep(6);
  listing.line(
      " MINIMUM LENGTH RELATIVE ACCURACIES COMPUTED FROM LENGTH SHIFTS, BEST FIRST "
      "(THESIS TABLE 3)");
  listing.begin_table({"  RANK SCHEME     RELATIVE ACCURACY   SHIFT (M)  3 SIGMA (M)  LINE"});
  for (std::size_t k = 0; k < study.ranking.size(); ++k) {
    const StudyRow& r = study.rows[study.ranking[k]];
    listing.line(
        fmt::format("  {:>4} {:<9}  {:>17} {} {}  {}", k + 1, r.code,
                    ratio_text(r.min_shift->ratio, kStudyRatio), fixed(r.min_shift->shift, 11, 3),
                    fixed(r.min_shift->three_sigma, 12, 3), line_text(deck, r.min_shift->line)));
  }
  listing.end_table();
  listing.line();
}

void write_preferred(Listing& listing, const Study& study) {
  listing.keep(4);
  const Preference& p = study.preferred;
  listing.line(fmt::format(" PREFERRED ALLOCATION: {}",
                           p.scheme ? study.rows[*p.scheme].code : std::string("NONE")));
  // Broken between words to the page width: split by hand, a line could overflow by its
  // last character and the listing would continue it on a line of its own.
  for (const std::string& text :
       wrap_words("RULE: FROM THE FINEST SCHEME, FOR GROUPS 1, 2, 3 IN TURN, MOVE TO THE "
                  "COARSEST ONE-GROUP COARSENING OF THE CURRENT SCHEME THAT IS NOT "
                  "SIGNIFICANTLY WORSE (F-TEST AT ALPHA) THAN THE FINEST SCHEME, NOR THAN A "
                  "FINER ACCEPTABLE ALTERNATIVE OF THE SAME GROUP.",
                  Listing::kWidth, " ", " "))
    listing.line(text);
  // The reasons are kept in mixed case for the JSON; the listing prints in capitals.
  for (const std::string& reason :
       preference_reasons(p, study.rows, study.comparisons, study.alpha))
    for (const std::string& text :
         wrap_words(in_capitals(reason), Listing::kWidth - 4, "   ", "   "))
      listing.line(text);
  listing.line();
}

}  // namespace

void write_study(Listing& listing, const Study& study, const Deck* deck) {
  listing.section(Section::Study);
  write_summary(listing, study, deck);
  write_tables(listing, study);
  write_ranking(listing, study, deck);
  write_preferred(listing, study);
}

}  // namespace inertc
