#include "inertc/deck/options.hpp"

#include <fmt/format.h>

#include <initializer_list>

#include "inertc/deck/card.hpp"
#include "inertc/deck/option_ranges.hpp"

namespace inertc {

std::string describe(OptionRange range) {
  return fmt::format("a number from {:g} to {:g}", range.min, range.max);
}

std::optional<std::string> read_option_in_range(std::string_view key, std::string_view text,
                                                OptionRange range, double& value) {
  const auto v = parse_number(text);
  if (!v || !range.contains(*v)) return fmt::format("{}={}", key, describe(range));
  value = *v;
  return std::nullopt;
}

const std::vector<std::string>& option_keys() {
  static const std::vector<std::string> keys{
      "SDLAT",   "SDLON",      "SDHGT",      "VARIANCE", "MAXITER",     "CONVERGE", "ALPHA",
      "ORDER",   "MODEL",      "T0",         "PRINT",    "FARREADING",  "ALPHA0",   "BETA0",
      "SNOOP",   "SNOOPLEVEL", "ALPHAF",     "SNOOPMAX", "SIMULATIONS", "EXTERNAL", "VCE",
      "NUMBERS", "ESTIMATOR",  "CONFIDENCE", "ELLIPSES"};
  return keys;
}

std::string to_string(Numbering n) {
  return n == Numbering::Wide ? "WIDE" : "STANDARD";
}

std::string to_string(Estimator e) {
  switch (e) {
    case Estimator::Lsq:
      return "LSQ";
    case Estimator::Huber:
      return "HUBER";
    case Estimator::Danish:
      return "DANISH";
  }
  return "?";
}

std::string to_string(EllipseVariance v) {
  return v == EllipseVariance::APosteriori ? "APOSTERIORI" : "APRIORI";
}

std::string to_string(OrderingMethod m) {
  switch (m) {
    case OrderingMethod::Banker:
      return "BANKER";
    case OrderingMethod::ReverseCuthillMcKee:
      return "RCM";
    case OrderingMethod::Amd:
      return "AMD";
    case OrderingMethod::Natural:
      return "NATURAL";
    case OrderingMethod::Metis:
      return "METIS";
    case OrderingMethod::Auto:
      return "AUTO";
  }
  return "?";
}

namespace {

template <class Value>
std::optional<Value> named(std::string_view word, std::initializer_list<Value> values) {
  for (const Value v : values)
    if (word == to_string(v)) return v;
  return std::nullopt;
}

}  // namespace

std::optional<OrderingMethod> ordering_method_named(std::string_view word) {
  return named(word,
               {OrderingMethod::Banker, OrderingMethod::ReverseCuthillMcKee, OrderingMethod::Amd,
                OrderingMethod::Natural, OrderingMethod::Metis, OrderingMethod::Auto});
}

std::optional<SnoopMode> snoop_mode_named(std::string_view word) {
  return named(word, {SnoopMode::Report, SnoopMode::Remove, SnoopMode::Off});
}

std::optional<SnoopLevel> snoop_level_named(std::string_view word) {
  return named(word, {SnoopLevel::Family, SnoopLevel::Reading, SnoopLevel::Simulated});
}

std::optional<Estimator> estimator_named(std::string_view word) {
  return named(word, {Estimator::Lsq, Estimator::Huber, Estimator::Danish});
}

std::optional<ExternalMethod> external_method_named(std::string_view word) {
  return named(word, {ExternalMethod::Auto, ExternalMethod::Exact, ExternalMethod::Bound});
}

std::optional<VarianceGrouping> variance_grouping_named(std::string_view word) {
  return named(word, {VarianceGrouping::Off, VarianceGrouping::Component,
                      VarianceGrouping::Direction, VarianceGrouping::Day, VarianceGrouping::Run});
}

std::optional<EllipseVariance> ellipse_variance_named(std::string_view word) {
  return named(word, {EllipseVariance::APriori, EllipseVariance::APosteriori});
}

std::string to_string(ObservationModelKind m) {
  switch (m) {
    case ObservationModelKind::Challstrom:
      return "CHALLSTROM";
  }
  return "?";
}

std::string to_string(TimeOrigin t) {
  return t == TimeOrigin::Leg ? "LEG" : "RUN";
}

std::string to_string(PrintSection s) {
  switch (s) {
    case PrintSection::Residuals:
      return "RESIDUALS";
    case PrintSection::Correlations:
      return "CORRELATIONS";
    case PrintSection::Accuracy:
      return "ACCURACY";
    case PrintSection::Echo:
      return "ECHO";
  }
  return "?";
}

std::string to_string(SnoopLevel l) {
  switch (l) {
    case SnoopLevel::Family:
      return "FAMILY";
    case SnoopLevel::Reading:
      return "READING";
    case SnoopLevel::Simulated:
      return "SIMULATED";
  }
  return "?";
}

std::string to_string(SnoopMode m) {
  switch (m) {
    case SnoopMode::Report:
      return "REPORT";
    case SnoopMode::Remove:
      return "REMOVE";
    case SnoopMode::Off:
      return "OFF";
  }
  return "?";
}

std::string to_string(ExternalMethod m) {
  switch (m) {
    case ExternalMethod::Auto:
      return "AUTO";
    case ExternalMethod::Exact:
      return "EXACT";
    case ExternalMethod::Bound:
      return "BOUND";
  }
  return "?";
}

std::string to_string(VarianceGrouping g) {
  switch (g) {
    case VarianceGrouping::Off:
      return "OFF";
    case VarianceGrouping::Component:
      return "COMPONENT";
    case VarianceGrouping::Direction:
      return "DIRECTION";
    case VarianceGrouping::Day:
      return "DAY";
    case VarianceGrouping::Run:
      return "RUN";
  }
  return "?";
}

std::string print_list(const Options& options) {
  std::string text;
  for (const PrintSection s : options.print) {
    if (!text.empty()) text += ',';
    text += to_string(s);
  }
  return text.empty() ? "NONE" : text;
}

std::string not_asked_for(const Options& options) {
  return "not asked for (PRINT=" + print_list(options) + ")";
}

}  // namespace inertc
