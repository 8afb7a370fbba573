#include "inertc/report/search_report.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "inertc/deck/observation_model.hpp"
#include "inertc/report/format.hpp"

namespace inertc {

namespace {

std::string verdict(const SearchRow& row) {
  if (!row.against_finest) return "FINEST";
  return row.rejected ? "REJECTED" : "ACCEPTED";
}

std::string row_text(std::size_t number, const SearchRow& row) {
  std::string text = fmt::format("  {:>4} {:<9} {:>6} {:>6} {} {} {} {}", number, row.code,
                                 row.parameters, row.degrees_of_freedom, fixed(row.vtpv, 15, 4),
                                 fixed(row.variance_of_unit_weight, 9, 4), fixed(row.bic, 11, 2),
                                 fixed(row.aic, 11, 2));
  if (row.against_finest)
    text += fmt::format(" {} {}", fixed(row.against_finest->statistic, 8, 3),
                        fixed(row.against_finest->probability, 7, 4));
  else
    text += std::string(16, ' ');
  text += fmt::format("  {:<8}", verdict(row));
  if (row.exact_vtpv)
    text += fmt::format(" {} {}", fixed(*row.exact_vtpv, 15, 4),
                        fmt::format("{:9.2e}", (row.vtpv - *row.exact_vtpv) / *row.exact_vtpv));
  else if (!row.exact_failure.empty())
    text += "  RE-ADJUSTMENT FAILED: " + row.exact_failure;
  return text;
}

std::string member_text(std::size_t number, const SearchRow& m) {
  std::string text = fmt::format("  {:>4} {:<9} {:>6} {:>6} {} ", number, m.code, m.parameters,
                                 m.degrees_of_freedom, fixed(m.vtpv, 15, 4));
  text += m.exact_vtpv ? fixed(*m.exact_vtpv, 15, 4) : std::string(15, ' ');
  if (m.against_finest)
    text += fmt::format(" {} {} {}", fixed(m.against_finest->statistic, 8, 3),
                        fixed(m.against_finest->critical, 8, 3),
                        fixed(m.against_finest->probability, 7, 4));
  else
    text += "   FINEST";
  if (!m.exact_failure.empty()) text += "  RE-ADJUSTMENT FAILED: " + m.exact_failure;
  return text;
}

std::string letter_row(int category, const std::array<std::uint64_t, 6>& counts,
                       std::uint64_t total) {
  std::string text = fmt::format("   {:<4}", system_parameter_name(category));
  int open = 0;
  for (std::uint64_t n : counts) {
    text += fmt::format(" {:>10}", n);
    open += n > 0 ? 1 : 0;
  }
  if (open == 1)
    for (std::size_t l = 0; l < counts.size(); ++l)
      if (counts[l] == total) text += fmt::format("   DECIDED: {}", "ABCDEF"[l]);
  if (open > 1) text += fmt::format("   OPEN: {} LETTERS", open);
  return text;
}

}  // namespace

void write_confidence_letters(Listing& listing, const ConfidenceSet& set) {
  listing.keep(12);
  listing.line(fmt::format(
      " CONFIDENCE SET OF THE ALLOCATION (ALPHA = {:g}): {} SCHEMES, PREFERRED {}", set.rule.alpha,
      set.count, set.parsimonious.empty() ? std::string("NONE") : set.parsimonious.front().code));
  listing.line(
      " MEMBERS WITH EACH LETTER IN EACH CATEGORY: ONE LETTER LEFT, THE DATA DECIDE IT; MORE, "
      "THEY LEAVE IT OPEN");
  listing.line("   CAT           A          B          C          D          E          F");
  for (int c = 0; c < kCategories; ++c)
    listing.line(letter_row(c, set.letters[static_cast<std::size_t>(c)], set.count));
}

void write_confidence_set(Listing& listing, const ConfidenceSet& set) {
  listing.keep(8);
  listing.line(fmt::format(
      " CONFIDENCE SET AT ALPHA = {:g}: EVERY SCHEME WHOSE F-TEST AGAINST THE FINEST SCHEME "
      "AAAAAAAAA IS NOT REJECTED",
      set.rule.alpha));
  listing.line(fmt::format(
      " (IT HOLDS THE TRUE ALLOCATION WITH PROBABILITY {:g}, HOWEVER MANY SCHEMES ARE SCREENED)",
      1.0 - set.rule.alpha));
  listing.line(fmt::format(
      " MEMBERS: {}   PREFERRED (FEWEST PARAMETERS, THEN THE SMALLER VTPV): {}", set.count,
      set.parsimonious.empty() ? std::string("NONE") : set.parsimonious.front().code));
  listing.line(fmt::format(
      " FINEST SCHEME: VTPV EXACT {} WITH DF {}; SCREEN'S RELATIVE ERROR ALLOWED {:.2e}, LARGEST "
      "SEEN {:.2e}",
      fmt::format("{:.4f}", set.rule.finest_vtpv), set.rule.finest_df, set.rule.screen_error,
      set.largest_error));
  listing.line(fmt::format(
      " DECIDED BY A RIGOROUS ADJUSTMENT (SCREENED VTPV WITHIN THAT ERROR OF THE BOUND): {}, "
      "OF THEM INSIDE: {}, FAILED: {}",
      set.undecided, set.undecided_inside, set.failed));
  if (set.largest_error > set.rule.screen_error)
    listing.line(
        " WARNING: A SCHEME'S SCREENED VTPV ERRED BY MORE THAN THE ERROR ALLOWED; MEMBERSHIP "
        "NEAR THE BOUND MAY BE WRONG");
  listing.line();
  listing.begin_table(
      {fmt::format(" THE {} MOST PARSIMONIOUS MEMBERS, PREFERRED FIRST", set.parsimonious.size()),
       "   NO. SCHEME    PARAMS     DF   VTPV SCREENED      VTPV EXACT        F   F CRIT    PROB"});
  for (std::size_t i = 0; i < set.parsimonious.size(); ++i)
    listing.line(member_text(i + 1, set.parsimonious[i]));
  listing.end_table();
  listing.line();
  write_confidence_letters(listing, set);
  listing.line();
}

void write_allocation_search(Listing& listing, const AllocationSearch& search, bool print_times) {
  listing.keep(12);
  listing.line(
      fmt::format(" ALLOCATION SEARCH: {}   SCHEMES SCREENED: {}   SINGULAR: {}   "
                  "SIGNIFICANCE LEVEL ALPHA: {:g}",
                  to_string(search.mode), search.schemes_screened, search.singular, search.alpha));
  if (search.mode == SearchMode::Exhaustive)
    listing.line(fmt::format(
        " SCHEMES {} TO {} OF THE 6**9 = {} (NINE-LETTER CODES S1..S9){}", search.slice.first,
        search.slice.last - 1, kSearchSpaceSize,
        search.confidence_set
            ? fmt::format(", THE {} BEST BY BIC AMONG THE CONFIDENCE SET'S MEMBERS", search.keep)
            : fmt::format(", THE {} BEST BY BIC", search.keep)));
  else
    listing.line(
        " STEPWISE FROM THE FINEST SCHEME, CATEGORY BY CATEGORY: THE COARSEST LETTER "
        "WHOSE F-TEST AGAINST THE FINEST IS ACCEPTED");
  listing.line(
      " VTPV SCREENED: ONE GAUSS-NEWTON STEP OF THE FINEST SCHEME'S REDUCED NORMAL "
      "EQUATIONS; EXACT: THE SCHEME ADJUSTED RIGOROUSLY");
  if (print_times)
    listing.line(
        fmt::format(" PROCESSOR TIME OF THE SCREENING: {:.2f} S", search.processor_seconds));
  listing.line();
  if (search.confidence_set) write_confidence_set(listing, *search.confidence_set);
  if (!search.confidence_set_failure.empty())
    for (const std::string& text : wrap_words("NO CONFIDENCE SET: " + search.confidence_set_failure,
                                              Listing::kWidth, " ", "   "))
      listing.line(text);
  listing.begin_table(
      {"   NO. SCHEME    PARAMS     DF   VTPV SCREENED  VARIANCE         BIC         AIC"
       "        F    PROB  VERDICT   VTPV EXACT   (SCR-EX)/EX"});
  // SEARCH's rows are its path, which starts at the finest scheme.
  if (search.mode == SearchMode::Exhaustive) listing.line(row_text(0, search.finest));
  for (std::size_t i = 0; i < search.ranking.size(); ++i)
    listing.line(row_text(search.mode == SearchMode::Exhaustive ? i + 1 : i, search.ranking[i]));
  listing.end_table();
  listing.line();
  if (search.best) {
    listing.line(" BEST SCHEME: " + search.ranking[*search.best].code);
  } else {
    listing.line(" BEST SCHEME: NONE (EVERY SCHEME SCREENED IS SINGULAR)");
  }
  if (search.best_in_confidence_set) {
    std::string text = fmt::format(" IN THE CONFIDENCE SET AT ALPHA = {:g}: {}", search.alpha,
                                   *search.best_in_confidence_set ? "YES" : "NO");
    if (search.best_test)
      text += fmt::format(" (F AGAINST THE FINEST {}, CRITICAL {}, {} VTPV)",
                          fmt::format("{:.3f}", search.best_test->statistic),
                          fmt::format("{:.3f}", search.best_test->critical),
                          search.best_test_screened ? "SCREENED" : "EXACT");
    listing.line(text);
    listing.line(
        " THE WALK'S RESULT IS ONE MEMBER OF THE CONFIDENCE SET, NOT THE SET: *ST*EXHAUSTIVE "
        "COMPUTES THE SET");
  }
  if (search.bic_choice) listing.line(" BIC STEPWISE CHOOSES: " + *search.bic_choice);
  if (search.aic_choice) listing.line(" AIC STEPWISE CHOOSES: " + *search.aic_choice);
  std::string same = " NOT DISTINGUISHED FROM THE BEST BY THE F-TESTS:";
  if (search.indistinguishable.empty()) same += " NONE";
  for (const std::string& code : search.indistinguishable) same += " " + code;
  listing.line(same);
  for (const std::string& step : search.steps) listing.line("   " + step);
}

}  // namespace inertc
