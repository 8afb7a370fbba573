#include "inertc/report/listing_accuracy.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "inertc/adjustment/accuracy.hpp"
#include "inertc/adjustment/adjustment.hpp"
#include "inertc/adjustment/correlations.hpp"
#include "inertc/report/format.hpp"

namespace inertc {

namespace {

constexpr int kNameColumns = 20;  // station names are cut to this in the line table
// Correlation panels: a label column, then as many E-notation columns as fit in the width.
constexpr int kLabelColumns = 12;
constexpr int kCellColumns = 11;
constexpr int kCellsPerPanel = (Listing::kWidth - kLabelColumns) / kCellColumns;

std::string station_text(const Station& station) {
  return fmt::format("{:>5} {:<{}}", station.ssn, station.name.substr(0, kNameColumns),
                     kNameColumns);
}

std::string line_text(const Deck& deck, const Line& line) {
  return fmt::format("{} - {}", deck.network.stations[line.from].ssn,
                     deck.network.stations[line.to].ssn);
}

std::string line_row(std::string_view from, std::string_view to, std::string_view length,
                     std::string_view sd, std::string_view ratio_sd, std::string_view shift,
                     std::string_view ratio_shift, std::string_view three_sigma) {
  return fmt::format("   {:<26} {:<26} {:>13} {:>9} {:>14} {:>9} {:>14} {:>11}", from, to, length,
                     sd, ratio_sd, shift, ratio_shift, three_sigma);
}

void write_line_table(Listing& listing, const Deck& deck, const AccuracyAnalysis& analysis) {
  listing.begin_table({line_row("FROM", "TO", "LENGTH (M)", "SD (M)", "1:A BY SD", "SHIFT (M)",
                                "1:A BY SHIFT", "3 SIGMA (M)")});
  for (const LineResult& r : analysis.lines) {
    const LineAccuracy& a = r.accuracy;
    listing.line(line_row(station_text(deck.network.stations[r.line.from]),
                          station_text(deck.network.stations[r.line.to]), fixed(a.length, 13, 4),
                          fixed(a.sd, 9, 4), ratio_text(a.propagated, kListingRatio),
                          fixed(a.shift, 9, 4), ratio_text(a.from_shift, kListingRatio),
                          fixed(a.three_sigma, 9, 4)));
  }
  listing.end_table();
  listing.line();
}

void write_minimum(Listing& listing, const Deck& deck, const AccuracyAnalysis& analysis,
                   std::string_view kind, const MinimumAccuracy& minimum) {
  listing.line(fmt::format(" MINIMUM LENGTH RELATIVE ACCURACY BY {:<18}{:<16} LINE {:<12} {}", kind,
                           ratio_text(minimum.accuracy, kListingRatio),
                           line_text(deck, analysis.lines[minimum.line].line),
                           minimum.fgcc.words()));
}

void write_summary(Listing& listing, const Deck& deck, const AccuracyAnalysis& analysis) {
  listing.keep(8);
  write_minimum(listing, deck, analysis, "ERROR PROPAGATION", analysis.summary->propagated);
  write_minimum(listing, deck, analysis, "LENGTH SHIFTS", analysis.summary->from_shift);
  listing.line();
  listing.line(fmt::format(
      " FGCC HORIZONTAL CLASSIFICATION (MINIMUM OF BOTH)  {}",
      std::min(analysis.summary->propagated.accuracy, analysis.summary->from_shift.accuracy) ==
              analysis.summary->propagated.accuracy
          ? analysis.summary->propagated.fgcc.words()
          : analysis.summary->from_shift.fgcc.words()));
  listing.line(
      " (FIRST ORDER 1:100,000; SECOND ORDER CLASS I 1:50,000, CLASS II 1:20,000; THIRD ORDER "
      "CLASS I 1:10,000, CLASS II 1:5,000)");
}

std::string legs_text(const Deck& deck, const std::vector<std::size_t>& legs) {
  std::string text;
  for (std::size_t k = 0; k < legs.size(); ++k)
    text += fmt::format("{}{}", k ? ", " : "", deck.network.legs[legs[k]].number);
  return text;
}

// The upper triangle of one block, panel by panel of kCellsPerPanel columns.
void write_block(Listing& listing, const AdjustmentResult& result, const CorrelationBlock& block) {
  const int n = static_cast<int>(block.unknowns.size());
  for (int first = 0; first < n; first += kCellsPerPanel) {
    const int last = std::min(n, first + kCellsPerPanel);
    std::string heading = fmt::format("   {:<{}}", "", kLabelColumns - 3);
    for (int b = first; b < last; ++b)
      heading +=
          fmt::format("{:>{}}", parameter_label(result.unknowns, block.unknowns[b]), kCellColumns);
    listing.keep(std::min(last, 8) + 2);
    listing.begin_table({heading});
    for (int a = 0; a < last; ++a) {
      std::string row = fmt::format(
          "   {:<{}}", parameter_label(result.unknowns, block.unknowns[a]), kLabelColumns - 3);
      for (int b = first; b < last; ++b)
        row += b < a ? std::string(kCellColumns, ' ')
                     : scientific(block.matrix(a, b), kCellColumns, 3);
      listing.line(row);
    }
    listing.end_table();
    listing.line();
  }
}

}  // namespace

void write_length_accuracies(Listing& listing, const Deck& deck, const AccuracyAnalysis& analysis) {
  listing.section(Section::LengthAccuracies);
  listing.line(
      " LINES BETWEEN DIRECTLY CONNECTED, ADJACENT STATIONS OF KNOWN COORDINATES (THESIS 3.3.3)");
  listing.line(" LENGTH: GEODESIC BETWEEN THE ADJUSTED POSITIONS ON THE " + deck.ellipsoid.name() +
               " ELLIPSOID");
  listing.line(
      " SD: PROPAGATED WITH THE A-PRIORI VARIANCE OF UNIT WEIGHT; SHIFT: ADJUSTED MINUS "
      "PRELIMINARY (*80*) LENGTH");
  listing.line(
      fmt::format(" 3 SIGMA: 3 SD TIMES THE A-POSTERIORI OVER THE A-PRIORI STANDARD "
                  "DEVIATION OF UNIT WEIGHT ({:.4f})",
                  analysis.posterior_factor));
  listing.line();
  if (analysis.lines.empty() && analysis.unevaluated.empty()) {
    listing.line(" NO LINE JOINS TWO DIRECTLY CONNECTED STATIONS OF KNOWN COORDINATES");
    return;
  }
  write_line_table(listing, deck, analysis);
  for (const UnevaluatedLine& u : analysis.unevaluated)
    listing.line(fmt::format(" LINE {} NOT EVALUATED: {}", line_text(deck, u.line), u.reason));
  if (!analysis.unevaluated.empty()) listing.line();
  if (analysis.summary) write_summary(listing, deck, analysis);
}

void write_correlations(Listing& listing, const Deck& deck, const AdjustmentResult& result,
                        const ParameterCorrelations& correlations) {
  listing.section(Section::Correlations);
  if (correlations.blocks.empty()) {
    listing.line(" NO SYSTEM PARAMETERS IN THE MODEL");
    return;
  }
  listing.line(
      " CORRELATION COEFFICIENTS OF THE ADJUSTED SYSTEM PARAMETERS (THESIS APPENDIX 4);"
      " SK-N: PARAMETER N OF CATEGORY SK");
  if (correlations.full) {
    listing.line(" ALL PARAMETERS");
    listing.line();
    write_block(listing, result, correlations.blocks.front());
    return;
  }
  listing.line(fmt::format(" MORE THAN {} PARAMETERS: PER SET OF PARAMETERS USED BY A LEG",
                           kFullCorrelationLimit));
  listing.line();
  for (const CorrelationBlock& block : correlations.blocks) {
    listing.keep(6);
    listing.line(fmt::format(" {} {}", block.legs.size() == 1 ? "LEG" : "LEGS",
                             legs_text(deck, block.legs)));
    write_block(listing, result, block);
  }
}

}  // namespace inertc
