#pragma once
/// \file prior_results.hpp
/// A table of prior results (`inertc --compare`): the Appendix 1 rows of a study made
/// elsewhere, read from text and analysed as a deck's study would be (study.hpp), with the
/// nesting of the letters of Figure 2 since a table has no network.

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "inertc/study/study.hpp"

namespace inertc {

/// A table of prior results could not be read; the message names the line and the field.
class PriorResultsError : public std::runtime_error {
 public:
  PriorResultsError(int line, int column, const std::string& message);
  [[nodiscard]] int line() const { return line_; }
  [[nodiscard]] int column() const { return column_; }

 private:
  int line_;
  int column_;
};

/// Reads a table of prior results, one scheme per line: `CODE DF VARIANCE_OF_UNIT_WEIGHT` or
/// `CODE DF VTPV VARIANCE_OF_UNIT_WEIGHT`, optionally preceded by an adjustment number (as in
/// tests/data/appendix1.txt); `#` starts a comment; blank lines are skipped. Without a V'PV
/// column V'PV = DF x variance (the thesis prints the variance to two decimals, which is why
/// its Appendices 2 and 3 follow from Appendix 1 alone). Throws PriorResultsError.
[[nodiscard]] std::vector<StudyRow> read_prior_results(std::string_view text);

/// The study of a table of prior results: nesting by the letters (letters_nest).
[[nodiscard]] Study compare_prior_results(std::vector<StudyRow> rows, double alpha);

}  // namespace inertc
