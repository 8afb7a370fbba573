#pragma once
/// \file study_row.hpp
/// What an allocation study knows of each scheme and of each nested pair (thesis §3.3.1,
/// Appendix 1): the rows every part of the study reads, whether adjusted here (study.hpp) or
/// read from a table of prior results (prior_results.hpp), the F-test tables
/// (f_test_tables.hpp) and the preferred allocation (preferred_allocation.hpp).

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "inertc/adjustment/adjustment_report.hpp"
#include "inertc/adjustment/length_relative_accuracy.hpp"
#include "inertc/adjustment/statistics.hpp"
#include "inertc/deck/allocation.hpp"

namespace inertc {

/// The worst line of a scheme by length shift (§5.3, Table 3).
struct MinimumShift {
  Line line;                 ///< stations of the line (indices into Network::stations)
  double length = 0.0;       ///< adjusted geodesic length, metres
  double shift = 0.0;        ///< adjusted minus preliminary length, metres
  RelativeAccuracy ratio;    ///< 1:(length / |shift|)
  double three_sigma = 0.0;  ///< a-posteriori 3 sigma of the length, metres (Table 3's 3 sigma-hat)
};

/// One scheme of a study: an Appendix 1 row.
struct StudyRow {
  SchemeCode scheme;
  std::string code;  ///< three letters for a group code, else nine
  /// The adjustment could not be made (singular, diverged, not converged); `failure` says why
  /// and the numbers below are meaningless.
  bool failed = false;
  std::string failure;
  int parameters = 0;  ///< system parameters of the allocation
  int degrees_of_freedom = 0;
  double vtpv = 0.0;                              ///< V'PV
  std::optional<double> variance_of_unit_weight;  ///< V'PV / DF (eq. 3.9)
  std::optional<ChiSquareTest> chi_square;        ///< §3.3.4; none from a table of prior results
  std::optional<MinimumShift> min_shift;          ///< none without lines, or from a table
  double seconds = 0.0;                           ///< wall time of this scheme's adjustment
  /// The adjusted stations, for the schemes keeps_stations() names (else empty): the plots
  /// draw them (Figures 24-35) from here rather than adjusting the schemes again.
  std::vector<AdjustedStation> stations;
};

/// One F-test between two schemes of the study (§3.3.1): `coarse` is a constraint of `fine`.
struct StudyComparison {
  std::size_t fine = 0;    ///< index into Study::rows
  std::size_t coarse = 0;  ///< index into Study::rows
  FTest test;
};

/// Which pairs are nested: nested(coarse, fine) over indices into the rows.
using NestingTest = std::function<bool(std::size_t coarse, std::size_t fine)>;

}  // namespace inertc
