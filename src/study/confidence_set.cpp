#include "inertc/study/confidence_set.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace inertc {

ConfidenceRule ConfidenceRule::make(double alpha, int finest_df, double finest_vtpv,
                                    double screen_error, int max_df) {
  if (finest_df <= 0 || !(finest_vtpv > 0.0))
    throw std::invalid_argument("ConfidenceRule: the finest scheme needs DF > 0 and V'PV > 0");
  ConfidenceRule rule;
  rule.alpha = alpha;
  rule.finest_df = finest_df;
  rule.finest_vtpv = finest_vtpv;
  rule.screen_error = screen_error;
  rule.bound.assign(static_cast<std::size_t>(std::max(max_df, finest_df) + 1),
                    std::numeric_limits<double>::infinity());
  for (int df = finest_df + 1; df <= max_df; ++df) {
    // The quantile only: f_test's critical value does not depend on the coarse V'PV.
    const double critical = f_test(finest_vtpv, finest_df, finest_vtpv, df, alpha).critical;
    rule.bound[static_cast<std::size_t>(df)] =
        finest_vtpv * (1.0 + (df - finest_df) * critical / finest_df);
  }
  return rule;
}

ConfidenceRule::Verdict ConfidenceRule::screened(int df, double vtpv) const {
  if (df <= finest_df) return Verdict::Inside;  // the finest scheme itself
  const double b = df < static_cast<int>(bound.size()) ? bound[static_cast<std::size_t>(df)]
                                                       : std::numeric_limits<double>::infinity();
  if (vtpv <= b * (1.0 - screen_error)) return Verdict::Inside;
  if (vtpv > b * (1.0 + screen_error)) return Verdict::Outside;
  return Verdict::Undecided;
}

std::optional<FTest> ConfidenceRule::test(int df, double vtpv) const {
  if (df <= finest_df) return std::nullopt;
  return f_test(finest_vtpv, finest_df, vtpv, df, alpha);
}

bool ConfidenceRule::inside(int df, double vtpv) const {
  const std::optional<FTest> t = test(df, vtpv);
  return !t || !t->rejected;
}

double allowed_screen_error(const std::vector<double>& probe_relative_errors) {
  double largest = 0.0;
  for (double e : probe_relative_errors) largest = std::max(largest, e);
  return std::max(kScreenErrorFloor, kScreenErrorSafety * largest);
}

namespace {

std::uint64_t index_of(const SchemeCode& code) {
  std::uint64_t index = 0;
  for (AllocationLetter l : code.letters) index = index * 6 + static_cast<std::uint64_t>(l);
  return index;
}

}  // namespace

bool more_parsimonious(const SearchRow& a, const SearchRow& b, bool exact) {
  if (a.parameters != b.parameters) return a.parameters < b.parameters;
  const double va = exact && a.exact_vtpv ? *a.exact_vtpv : a.vtpv;
  const double vb = exact && b.exact_vtpv ? *b.exact_vtpv : b.vtpv;
  if (va != vb) return va < vb;
  return index_of(a.scheme) < index_of(b.scheme);
}

std::array<std::array<std::uint64_t, 6>, 9> letter_counts(
    const std::vector<std::uint32_t>& members) {
  std::array<std::array<std::uint64_t, 6>, 9> counts{};
  for (std::uint32_t index : members)
    for (int c = 8; c >= 0; --c) {
      ++counts[static_cast<std::size_t>(c)][index % 6];
      index /= 6;
    }
  return counts;
}

std::vector<std::pair<std::uint32_t, std::uint32_t>> index_runs(
    const std::vector<std::uint32_t>& members) {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> runs;
  for (std::uint32_t index : members)
    if (!runs.empty() && runs.back().first + runs.back().second == index)
      ++runs.back().second;
    else
      runs.emplace_back(index, 1);
  return runs;
}

}  // namespace inertc
