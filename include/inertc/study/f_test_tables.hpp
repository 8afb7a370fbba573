#pragma once
/// \file f_test_tables.hpp
/// The F-test tables of Appendices 2 and 3 (thesis §3.3.1, §5.1.1): the F-tests of a study
/// between nested allocations, laid out as the thesis prints them.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "inertc/study/study_row.hpp"

namespace inertc {

/// A cell of an Appendix 2 or 3 table.
struct FTestCell {
  enum class Status {
    Tested,      ///< both schemes adjusted, nested: `comparison` is the test
    Missing,     ///< a scheme of the cell is not in the study, or its adjustment failed
    NotNested,   ///< the coarse allocation is not a constraint of the fine one here
    Equivalent,  ///< the two allocations have equal degrees of freedom: nothing to test
  };
  Status status = Status::Missing;
  std::optional<std::size_t> comparison;  ///< index into Study::comparisons
  std::string fine;                       ///< code of the fine scheme of the cell
  std::string coarse;
};

/// A table laid out as in Appendix 2 (one group varied) or Appendix 3 (two groups varied
/// together): rows the twelve comparisons of Figure 2, columns the six allocations of the
/// groups held fixed.
struct FTestTable {
  int appendix = 2;
  int number = 1;                             ///< 1-3 within the appendix
  std::string title;                          ///< "S1 S4 - GROUP 1"
  std::vector<std::string> rows;              ///< "A-- : B--"
  std::vector<std::string> columns;           ///< "-AA"
  std::vector<std::vector<FTestCell>> cells;  ///< [row][column]
};

/// Appendix 2 tables 1-3 (groups 1, 2, 3 varied alone), then Appendix 3 tables 1-3 (groups
/// 1 and 2, 1 and 3, 2 and 3 varied together), over the group-code rows of a study that did
/// not fail. `comparisons` are the study's F-tests; `nested` tells a pair with equal degrees
/// of freedom (Equivalent) from one that is not nested.
[[nodiscard]] std::vector<FTestTable> appendix_tables(
    const std::vector<StudyRow>& rows, const std::vector<StudyComparison>& comparisons,
    const NestingTest& nested);

}  // namespace inertc
