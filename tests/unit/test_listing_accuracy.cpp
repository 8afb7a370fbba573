// Listing sections 9 and 10 and their JSON fields, from an adjusted simulation of Arizona.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include "inertc/adjustment/accuracy.hpp"
#include "inertc/adjustment/adjustment.hpp"
#include "inertc/adjustment/correlations.hpp"
#include "inertc/adjustment/fgcc.hpp"
#include "inertc/report/json_writer.hpp"
#include "inertc/report/listing_accuracy.hpp"
#include "inertc/simulator/simulator.hpp"

using namespace inertc;

namespace {

struct Adjusted {
  Simulation sim;
  AdjustmentResult result;
  AccuracyAnalysis analysis;
};

Adjusted adjusted_arizona(std::uint64_t seed) {
  SimulationOptions o;
  o.seed = seed;
  o.deck_scheme = o.truth_scheme_text;
  Adjusted a{simulate(o), {}, {}};
  a.result = adjust(a.sim.deck);
  a.analysis = analyse_accuracy(a.sim.deck, a.result);
  return a;
}

// The FGCC words for a ratio, from the thresholds of notes/ngs-background.md.
std::string class_words(double a) {
  if (a >= 100000) return "FIRST ORDER";
  if (a >= 50000) return "SECOND ORDER CLASS I";
  if (a >= 20000) return "SECOND ORDER CLASS II";
  if (a >= 10000) return "THIRD ORDER CLASS I";
  if (a >= 5000) return "THIRD ORDER CLASS II";
  return "BELOW THIRD ORDER CLASS II";
}

std::string line_containing(const std::string& text, const std::string& what) {
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (line.find(what) != std::string::npos) return line;
  return {};
}

}  // namespace

TEST_CASE("Ratios print truncated with separators, a zero discrepancy in words", "[accwire]") {
  CHECK(ratio_text({99999.6}, kListingRatio) == "1:99,999");
  CHECK(ratio_text({1234567.0}, kListingRatio) == "1:1,234,567");
  CHECK(ratio_text({999.0}, kListingRatio) == "1:999");
  CHECK(ratio_text({9999999.9}, kListingRatio) == "1:9,999,999");
  CHECK(ratio_text({10000000.0}, kListingRatio) == ">1:10,000,000");
  CHECK(ratio_text({5.1e10}, kListingRatio) == ">1:10,000,000");
  CHECK(ratio_text({std::numeric_limits<double>::infinity()}, kListingRatio) == "UNBOUNDED");
  // The other styles of the one function: the study's and the plots' (by hand).
  CHECK(ratio_text({std::numeric_limits<double>::infinity()}, kStudyRatio) == "NO SHIFT");
  CHECK(ratio_text({5.1e10}, kStudyRatio) == "1:51,000,000,000");
  CHECK(ratio_text({28258.9}, kPlotRatio) == "1:28258");
  CHECK(ratio_text({std::numeric_limits<double>::infinity()}, kPlotRatio) == "unbounded");
  // Past 2^64 (a shift of 1e-19 m on a 5 km line) the digits are still those of the ratio:
  // 2^75, exact in a double.
  CHECK(ratio_text({std::ldexp(1.0, 75)}, kPlotRatio) == "1:37778931862957161709568");
  CHECK(with_separators(0) == "0");
  CHECK(with_separators(1000) == "1,000");
  CHECK(with_separators(999) == "999");
}

TEST_CASE("Section 9 lists every line and states both minima with their FGCC class", "[accwire]") {
  const Adjusted a = adjusted_arizona(21);
  std::ostringstream out;
  Listing listing(out, {"TEST", 0});
  write_length_accuracies(listing, a.sim.deck, a.analysis);
  const std::string text = out.str();
  REQUIRE(a.analysis.summary);
  double smallest_sd = INFINITY, smallest_shift = INFINITY;
  for (const LineResult& line : a.analysis.lines) {
    smallest_sd = std::min(smallest_sd, line.accuracy.length / line.accuracy.sd);
    smallest_shift = std::min(smallest_shift, line.accuracy.length / std::abs(line.accuracy.shift));
  }
  const std::string by_sd = line_containing(text, "MINIMUM LENGTH RELATIVE ACCURACY BY ERROR");
  const std::string by_shift = line_containing(text, "MINIMUM LENGTH RELATIVE ACCURACY BY LENGTH");
  CHECK(by_sd.find(ratio_text({smallest_sd}, kListingRatio)) != std::string::npos);
  CHECK(by_sd.find(class_words(smallest_sd)) != std::string::npos);
  CHECK(by_shift.find(ratio_text({smallest_shift}, kListingRatio)) != std::string::npos);
  CHECK(by_shift.find(class_words(smallest_shift)) != std::string::npos);
  const std::string overall = line_containing(text, "FGCC HORIZONTAL CLASSIFICATION");
  CHECK(overall.find(class_words(std::min(smallest_sd, smallest_shift))) != std::string::npos);
  for (const LineResult& line : a.analysis.lines) {
    const Station& from = a.sim.deck.network.stations[line.line.from];
    CHECK(text.find(ratio_text(line.accuracy.propagated, kListingRatio)) != std::string::npos);
    CHECK(text.find(std::to_string(from.ssn)) != std::string::npos);
  }
}

TEST_CASE("JSON of the accuracies: one object per line, minima and class", "[accwire]") {
  const Adjusted a = adjusted_arizona(22);
  Json j = Json::object();
  add_accuracy_json(j, a.sim.deck, a.analysis);
  REQUIRE(j["length_relative_accuracies"].size() == a.analysis.lines.size());
  const Json& first = j["length_relative_accuracies"][0];
  const LineAccuracy& line = a.analysis.lines[0].accuracy;
  CHECK(first["length_m"].get<double>() == line.length);
  CHECK(first["sd_m"].get<double>() == line.sd);
  CHECK(first["ratio_propagated"].get<double>() == Approx(line.length / line.sd));
  CHECK(first["shift_m"].get<double>() == line.shift);
  CHECK(first["ratio_shift"].get<double>() == Approx(line.length / std::abs(line.shift)));
  CHECK(first["three_sigma_m"].get<double>() == line.three_sigma);
  CHECK(first["from"].get<int>() == a.sim.deck.network.stations[a.analysis.lines[0].line.from].ssn);
  const double smallest =
      std::min(j["min_ratio_propagated"].get<double>(), j["min_ratio_shift"].get<double>());
  CHECK(j["fgcc_class"].get<std::string>() == class_words(smallest));
}

TEST_CASE("Section 10 prints the upper triangle of each correlation block", "[accwire]") {
  const Adjusted a = adjusted_arizona(23);
  const ParameterCorrelations sets = parameter_correlations(a.sim.deck, a.result, 0);
  std::ostringstream out;
  Listing listing(out, {"TEST", 0});
  write_correlations(listing, a.sim.deck, a.result, sets);
  const std::string text = out.str();
  CHECK(text.find("PER SET OF PARAMETERS USED BY A LEG") != std::string::npos);
  CHECK(text.find("1.000E+00") != std::string::npos);
  const Json j = correlations_json(a.sim.deck, a.result, sets);
  CHECK(j["blocks"].size() == sets.blocks.size());
}
