#include "inertc/report/search_report.hpp"

#include <fmt/format.h>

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

nlohmann::ordered_json row_json(const SearchRow& row) {
  nlohmann::ordered_json j;
  j["code"] = row.code;
  j["parameters"] = row.parameters;
  j["df"] = row.degrees_of_freedom;
  j["vtpv"] = row.vtpv;
  j["variance_of_unit_weight"] = row.variance_of_unit_weight;
  j["bic"] = row.bic;
  j["aic"] = row.aic;
  j["f_probability"] = nullptr;
  if (row.against_finest) j["f_probability"] = row.against_finest->probability;
  j["rejected"] = row.rejected;
  j["exact_vtpv"] = nullptr;
  if (row.exact_vtpv) j["exact_vtpv"] = *row.exact_vtpv;
  if (!row.exact_failure.empty()) j["exact_failure"] = row.exact_failure;
  return j;
}

}  // namespace

void write_allocation_search(Listing& listing, const AllocationSearch& search, bool print_times) {
  listing.keep(12);
  listing.line(
      fmt::format(" ALLOCATION SEARCH: {}   SCHEMES SCREENED: {}   SINGULAR: {}   "
                  "SIGNIFICANCE LEVEL ALPHA: {:g}",
                  to_string(search.mode), search.schemes_screened, search.singular, search.alpha));
  if (search.mode == SearchMode::Exhaustive)
    listing.line(
        fmt::format(" SCHEMES {} TO {} OF THE 6**9 = {} (NINE-LETTER CODES S1..S9), THE "
                    "{} BEST BY BIC",
                    search.slice.first, search.slice.last - 1, kSearchSpaceSize, search.keep));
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
  if (search.bic_choice) listing.line(" BIC STEPWISE CHOOSES: " + *search.bic_choice);
  if (search.aic_choice) listing.line(" AIC STEPWISE CHOOSES: " + *search.aic_choice);
  std::string same = " NOT DISTINGUISHED FROM THE BEST BY THE F-TESTS:";
  if (search.indistinguishable.empty()) same += " NONE";
  for (const std::string& code : search.indistinguishable) same += " " + code;
  listing.line(same);
  for (const std::string& step : search.steps) listing.line("   " + step);
}

nlohmann::ordered_json search_json(const AllocationSearch& search) {
  nlohmann::ordered_json j;
  j["mode"] = to_string(search.mode);
  j["schemes_screened"] = search.schemes_screened;
  j["singular"] = search.singular;
  j["best"] = nullptr;
  if (search.best) j["best"] = search.ranking[*search.best].code;
  j["finest"] = row_json(search.finest);
  j["ranking"] = nlohmann::ordered_json::array();
  for (const SearchRow& row : search.ranking) j["ranking"].push_back(row_json(row));
  j["indistinguishable"] = search.indistinguishable;
  j["bic_choice"] = nullptr;
  if (search.bic_choice) j["bic_choice"] = *search.bic_choice;
  j["aic_choice"] = nullptr;
  if (search.aic_choice) j["aic_choice"] = *search.aic_choice;
  j["alpha"] = search.alpha;
  j["first"] = search.slice.first;
  j["last"] = search.slice.last;
  return j;
}

}  // namespace inertc
