#include "inertc/options.hpp"

namespace inertc {

const std::vector<std::string>& option_keys() {
  static const std::vector<std::string> keys{"SDLAT",   "SDLON",    "SDHGT", "VARIANCE",
                                             "MAXITER", "CONVERGE", "ALPHA", "ORDER",
                                             "MODEL",   "T0",       "PRINT"};
  return keys;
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
