#include "inertc/study_json.hpp"

namespace inertc {

namespace {

nlohmann::ordered_json scheme_json(const StudyRow& r) {
  nlohmann::ordered_json j;
  j["scheme"] = r.code;
  j["degrees_of_freedom"] = r.degrees_of_freedom;
  j["vtpv"] = r.vtpv;
  j["variance_of_unit_weight"] = nullptr;
  if (r.variance_of_unit_weight) j["variance_of_unit_weight"] = *r.variance_of_unit_weight;
  j["chi_square_accepted"] = nullptr;
  if (r.chi_square) j["chi_square_accepted"] = r.chi_square->accepted;
  j["min_ratio_shift"] = nullptr;
  if (r.min_shift && !r.min_shift->ratio.unbounded())
    j["min_ratio_shift"] = r.min_shift->ratio.denominator;
  if (r.failed) j["failure"] = r.failure;
  return j;
}

}  // namespace

nlohmann::ordered_json study_json(const Study& study) {
  nlohmann::ordered_json j;
  j["schemes"] = nlohmann::ordered_json::array();
  for (const StudyRow& r : study.rows) j["schemes"].push_back(scheme_json(r));
  j["f_tests"] = nlohmann::ordered_json::array();
  for (const StudyComparison& k : study.comparisons)
    j["f_tests"].push_back({{"fine", study.rows[k.fine].code},
                            {"coarse", study.rows[k.coarse].code},
                            {"statistic", k.test.statistic},
                            {"probability", k.test.probability}});
  j["preferred"] = nullptr;
  if (study.preferred.scheme) j["preferred"] = study.rows[*study.preferred.scheme].code;
  j["indistinguishable"] = nlohmann::ordered_json::array();
  for (std::size_t i : study.preferred.indistinguishable)
    j["indistinguishable"].push_back(study.rows[i].code);
  j["nesting"] = study.basis == NestingBasis::Allocations ? "allocations" : "letters";
  return j;
}

}  // namespace inertc
