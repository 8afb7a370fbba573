#include "inertc/report/json_search.hpp"

#include <algorithm>
#include <string>

#include "inertc/deck/allocation.hpp"
#include "inertc/deck/observation_model.hpp"
#include "inertc/study/allocation_search.hpp"
#include "inertc/study/confidence_set.hpp"

namespace inertc {

namespace {

Json row_json(const SearchRow& row) {
  Json j;
  j["code"] = row.code;
  j["parameters"] = row.parameters;
  j["df"] = row.degrees_of_freedom;
  j["vtpv"] = row.vtpv;
  j["variance_of_unit_weight"] = row.variance_of_unit_weight;
  j["bic"] = row.bic;
  j["aic"] = row.aic;
  j["f_probability"] = row.against_finest ? Json(row.against_finest->probability) : Json(nullptr);
  j["rejected"] = row.rejected;
  j["exact_vtpv"] = value_or_null(row.exact_vtpv);
  if (!row.exact_failure.empty()) j["exact_failure"] = row.exact_failure;
  return j;
}

}  // namespace

Json confidence_set_json(const ConfidenceSet& set) {
  Json j;
  j["alpha"] = set.rule.alpha;
  j["count"] = set.count;
  j["preferred"] = !set.parsimonious.empty() ? Json(set.parsimonious.front().code) : Json(nullptr);
  j["schemes"] = Json::array();
  const std::size_t listed = std::min<std::size_t>(set.members.size(), kConfidenceSchemesListed);
  for (std::size_t i = 0; i < listed; ++i)
    j["schemes"].push_back(nine_letter_code(scheme_at(set.members[i])));
  j["truncated"] = set.members.size() > listed;
  j["letters"] = Json::array();
  for (int c = 0; c < kCategories; ++c) {
    Json row;
    row["category"] = std::string(system_parameter_name(c));
    for (std::size_t l = 0; l < 6; ++l)
      row[std::string(1, "ABCDEF"[l])] = set.letters[static_cast<std::size_t>(c)][l];
    j["letters"].push_back(row);
  }
  j["parsimonious"] = Json::array();
  for (const SearchRow& m : set.parsimonious) {
    Json row;
    row["code"] = m.code;
    row["parameters"] = m.parameters;
    row["df"] = m.degrees_of_freedom;
    row["vtpv"] = m.vtpv;
    row["exact_vtpv"] = value_or_null(m.exact_vtpv);
    row["f"] = nullptr;
    row["f_probability"] = nullptr;
    if (m.against_finest) {
      row["f"] = m.against_finest->statistic;
      row["f_probability"] = m.against_finest->probability;
    }
    j["parsimonious"].push_back(row);
  }
  j["finest_exact_vtpv"] = set.rule.finest_vtpv;
  j["finest_df"] = set.rule.finest_df;
  j["screen_error"] = set.rule.screen_error;
  j["largest_screen_error"] = set.largest_error;
  j["undecided"] = set.undecided;
  j["undecided_inside"] = set.undecided_inside;
  j["failed"] = set.failed;
  return j;
}

Json search_json(const AllocationSearch& search) {
  Json j;
  j["mode"] = to_string(search.mode);
  j["schemes_screened"] = search.schemes_screened;
  j["singular"] = search.singular;
  j["best"] = search.best ? Json(search.ranking[*search.best].code) : Json(nullptr);
  j["finest"] = row_json(search.finest);
  j["ranking"] = Json::array();
  for (const SearchRow& row : search.ranking) j["ranking"].push_back(row_json(row));
  j["indistinguishable"] = search.indistinguishable;
  j["bic_choice"] = value_or_null(search.bic_choice);
  j["aic_choice"] = value_or_null(search.aic_choice);
  j["alpha"] = search.alpha;
  j["first"] = search.slice.first;
  j["last"] = search.slice.last;
  if (search.mode == SearchMode::Search) {
    j["best_in_confidence_set"] = value_or_null(search.best_in_confidence_set);
    j["best_f_test"] = nullptr;
    if (search.best_test) {
      j["best_f_test"] = {{"statistic", search.best_test->statistic},
                          {"critical", search.best_test->critical},
                          {"probability", search.best_test->probability},
                          {"rejected", search.best_test->rejected},
                          {"exact", !search.best_test_screened}};
    }
  }
  if (search.mode == SearchMode::Exhaustive) {
    j["confidence_set"] =
        search.confidence_set ? Json(confidence_set_json(*search.confidence_set)) : Json(nullptr);
    if (!search.confidence_set_failure.empty())
      j["confidence_set_failure"] = search.confidence_set_failure;
  }
  return j;
}

}  // namespace inertc
