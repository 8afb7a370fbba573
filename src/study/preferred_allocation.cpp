#include "inertc/study/preferred_allocation.hpp"

#include <algorithm>
#include <map>
#include <sstream>
#include <utility>

#include "inertc/deck/observation_model.hpp"

namespace inertc {

namespace {

// The study's F-tests by (fine, coarse), indices into the rows.
class ComparisonIndex {
 public:
  explicit ComparisonIndex(const std::vector<StudyComparison>& comparisons) {
    for (std::size_t k = 0; k < comparisons.size(); ++k)
      by_pair_.emplace(std::pair{comparisons[k].fine, comparisons[k].coarse}, k);
  }
  [[nodiscard]] std::optional<std::size_t> find(std::size_t fine, std::size_t coarse) const {
    const auto it = by_pair_.find({fine, coarse});
    return it == by_pair_.end() ? std::nullopt : std::optional<std::size_t>(it->second);
  }

 private:
  std::map<std::pair<std::size_t, std::size_t>, std::size_t> by_pair_;
};

std::optional<std::size_t> finest_scheme(const std::vector<StudyRow>& rows) {
  std::optional<std::size_t> finest;
  for (std::size_t i = 0; i < rows.size(); ++i)
    if (!rows[i].failed &&
        (!finest || rows[i].degrees_of_freedom < rows[*finest].degrees_of_freedom))
      finest = i;
  return finest;
}

bool differs_only_in_group(const SchemeCode& a, const SchemeCode& b, int group) {
  bool differs = false;
  for (int c = 0; c < kCategories; ++c) {
    if (a.letters[c] == b.letters[c]) continue;
    if (kGroupOfCategory[c] != group) return false;
    differs = true;
  }
  return differs;
}

// The F-tests from `current` to its coarsenings in `group`, finest first.
std::vector<std::size_t> group_candidates(const std::vector<StudyRow>& rows,
                                          const std::vector<StudyComparison>& comparisons,
                                          std::size_t current, int group) {
  std::vector<std::size_t> candidates;
  for (std::size_t k = 0; k < comparisons.size(); ++k)
    if (comparisons[k].fine == current &&
        differs_only_in_group(rows[current].scheme, rows[comparisons[k].coarse].scheme, group))
      candidates.push_back(k);
  std::stable_sort(candidates.begin(), candidates.end(), [&](std::size_t a, std::size_t b) {
    return rows[comparisons[a].coarse].degrees_of_freedom <
           rows[comparisons[b].coarse].degrees_of_freedom;
  });
  return candidates;
}

GroupStep take_group_step(const std::vector<StudyRow>& rows,
                          const std::vector<StudyComparison>& comparisons,
                          const ComparisonIndex& index, std::size_t finest, std::size_t current,
                          int group) {
  GroupStep step;
  step.group = group;
  step.from = current;
  step.to = current;
  std::vector<std::size_t> acceptable;
  const auto key = [&](std::size_t k) {
    return std::pair{rows[comparisons[k].coarse].degrees_of_freedom,
                     -comparisons[k].test.probability};
  };
  for (const std::size_t candidate : group_candidates(rows, comparisons, current, group)) {
    const std::size_t coarse = comparisons[candidate].coarse;
    // Against the finest scheme, whose variance of unit weight is free of every constraint,
    // so that the coarsenings accepted so far are tested together.
    const std::size_t k = index.find(finest, coarse).value_or(candidate);
    std::optional<std::size_t> worse;
    if (comparisons[k].test.rejected) worse = k;
    for (std::size_t a = 0; a < acceptable.size() && !worse; ++a)
      if (const auto t = index.find(acceptable[a], coarse); t && comparisons[*t].test.rejected)
        worse = t;
    if (worse) {
      step.rejected.push_back({coarse, *worse});
      continue;
    }
    acceptable.push_back(coarse);
    if (!step.accepted || key(k) > key(*step.accepted)) step.accepted = k;
  }
  if (step.accepted) step.to = comparisons[*step.accepted].coarse;
  return step;
}

std::vector<std::size_t> indistinguishable_from(const std::vector<StudyComparison>& comparisons,
                                                std::size_t scheme) {
  std::vector<std::size_t> out;
  for (const StudyComparison& k : comparisons) {
    if (k.test.rejected) continue;
    if (k.fine == scheme) out.push_back(k.coarse);
    if (k.coarse == scheme) out.push_back(k.fine);
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string probability_words(const FTest& t) {
  std::ostringstream out;
  out.precision(3);
  out << std::fixed << t.probability;
  return out.str();
}

std::string alpha_words(double alpha) {
  std::ostringstream out;
  out << alpha;
  return out.str();
}

std::string rejected_words(const GroupStep& step, const std::vector<StudyRow>& rows,
                           const std::vector<StudyComparison>& comparisons) {
  std::string words;
  for (std::size_t i = 0; i < step.rejected.size(); ++i) {
    const StudyComparison& worse = comparisons[step.rejected[i].comparison];
    words += (i ? ", " : "") + rows[step.rejected[i].scheme].code + " (" +
             probability_words(worse.test) + " against " + rows[worse.fine].code + ")";
  }
  return words;
}

// None for a group without a candidate: there is nothing to say of it.
std::optional<std::string> step_words(const GroupStep& step, const std::vector<StudyRow>& rows,
                                      const std::vector<StudyComparison>& comparisons,
                                      double alpha) {
  std::string sentence =
      "Group " + std::to_string(step.group + 1) + " from " + rows[step.from].code + ": ";
  if (!step.accepted) {
    if (step.rejected.empty()) return std::nullopt;
    return sentence +
           "every coarser allocation is significantly worse at ALPHA=" + alpha_words(alpha) + " (" +
           rejected_words(step, rows, comparisons) + "); keep it.";
  }
  const StudyComparison& best = comparisons[*step.accepted];
  sentence +=
      rows[best.coarse].code + " is not significantly worse than " + rows[best.fine].code +
      " (probability of rejecting equal parameters " + probability_words(best.test) + " < " +
      alpha_words(1.0 - alpha) + ") with " +
      std::to_string(rows[best.coarse].degrees_of_freedom - rows[step.from].degrees_of_freedom) +
      " parameters fewer than " + rows[step.from].code;
  if (!step.rejected.empty())
    sentence += "; significantly worse: " + rejected_words(step, rows, comparisons);
  return sentence + ".";
}

std::string preferred_words(const Preference& preference, const std::vector<StudyRow>& rows) {
  std::string last = "Preferred: " + rows[*preference.scheme].code + ".";
  if (preference.indistinguishable.empty()) {
    last += " Every nested scheme of the study differs from it significantly.";
  } else {
    last += " The F-tests cannot distinguish it from:";
    for (std::size_t i : preference.indistinguishable) last += " " + rows[i].code;
    last += ".";
  }
  return last;
}

}  // namespace

Preference choose_preferred(const std::vector<StudyRow>& rows,
                            const std::vector<StudyComparison>& comparisons) {
  Preference p;
  p.finest = finest_scheme(rows);
  if (!p.finest) return p;
  const ComparisonIndex index(comparisons);
  std::size_t current = *p.finest;
  for (int group = 0; group < 3; ++group) {
    p.steps.push_back(take_group_step(rows, comparisons, index, *p.finest, current, group));
    current = p.steps.back().to;
  }
  p.scheme = current;
  p.indistinguishable = indistinguishable_from(comparisons, current);
  return p;
}

std::vector<std::string> preference_reasons(const Preference& preference,
                                            const std::vector<StudyRow>& rows,
                                            const std::vector<StudyComparison>& comparisons,
                                            double alpha) {
  if (!preference.finest)
    return {"No scheme of the study was adjusted successfully: nothing to prefer."};
  const StudyRow& finest = rows[*preference.finest];
  std::vector<std::string> reasons{"Start from the finest scheme, " + finest.code + " (DF " +
                                   std::to_string(finest.degrees_of_freedom) +
                                   "); each coarser candidate is tested against it."};
  for (const GroupStep& step : preference.steps)
    if (auto words = step_words(step, rows, comparisons, alpha)) reasons.push_back(*words);
  reasons.push_back(preferred_words(preference, rows));
  return reasons;
}

}  // namespace inertc
