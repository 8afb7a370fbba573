#pragma once
/// \file adjustment_report.hpp
/// The results of one adjustment as the listing (sections 6-8) and the JSON report them:
/// stations with their shifts and standard deviations in metres on the ground, system
/// parameters with the legs that use them, residuals in metres. Both outputs are built from
/// these rows so that they can never disagree. Pure functions of the deck and the result.
///
/// Standard deviations use the a-priori variance of unit weight, sigma0^2 Q (eq. 3.10), as
/// AdjustmentResult::standard_deviations does.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "inertc/deck/deck.hpp"
#include "inertc/deck/observation_model.hpp"

namespace inertc {

// Taken by reference only: the rows are plain numbers, so that their readers (the report stage,
// the study's rows) parse no matrix.
struct AdjustmentResult;  // adjustment.hpp

/// One adjusted station (listing section 6).
struct AdjustedStation {
  std::size_t index = 0;  ///< into Network::stations
  int ssn = 0;
  std::string name;        ///< empty for a new point
  double latitude = 0.0;   ///< adjusted, radians
  double longitude = 0.0;  ///< adjusted, radians, positive east
  double elevation = 0.0;  ///< adjusted, metres
  /// Adjusted minus preliminary, metres: latitude times M, longitude times N cos(phi), at the
  /// adjusted latitude (for a new point the preliminary position is its first reading).
  double shift_north = 0.0;
  double shift_east = 0.0;
  double shift_up = 0.0;
  double sd_north = 0.0;  ///< metres, sqrt(sigma0^2 Q) of latitude times M
  double sd_east = 0.0;   ///< metres, of longitude times N cos(phi)
  double sd_up = 0.0;     ///< metres
  bool held = false;      ///< named on a `*FX*` record
  bool is_new = false;    ///< no `*80*` record
};

/// One system parameter (listing section 7).
struct AdjustedParameter {
  int unknown = -1;
  int category = 0;       ///< 0..8 for S1..S9
  int number = 0;         ///< 1-based within the category
  double value = 0.0;     ///< in the units of the model (ObservationModel::term())
  double sd = 0.0;        ///< same units
  std::vector<int> legs;  ///< leg numbers (`*LG*` columns) that use it, in deck order
  /// value / sd, the "normalized" parameter the thesis plots; none when sd is 0.
  [[nodiscard]] std::optional<double> normalized() const;
};

/// One observation's residual (listing section 8).
struct ObservationReport {
  int number = 0;  ///< 1-based, in the order of observations() (observation_equations.hpp)
  ObservationKind kind = ObservationKind::InertialDifference;
  Component component = Component::Latitude;
  std::optional<int> leg;   ///< leg number, inertial differences only
  std::optional<int> from;  ///< SSN of reading i, inertial differences only
  std::optional<int> to;    ///< SSN of reading j, or of the held station
  int line = 0;             ///< deck line of its record (reading j, `*FX*`, `*PW*`)
  int category = -1;        ///< parameter weights: 0..8
  int parameter = 0;        ///< parameter weights: 1-based number
  /// Observed and computed value in the observation's own units: radians for latitude and
  /// longitude (differences or held coordinates), metres for elevations, parameter units.
  double observed = 0.0;
  double computed = 0.0;
  double metres_per_unit = 1.0;  ///< Observation::metres_per_unit (1 for parameter weights)
  /// V = C - O and its standard deviation: metres for station observations (latitude and
  /// longitude converted with the M and N cos(phi) of the observation's weight), parameter
  /// units for parameter weights.
  double v = 0.0;
  double sd_v = 0.0;  ///< standard deviation of V, same units
  double redundancy = 0.0;
  /// V / SDV; none when the observation has (almost) no redundancy, so that its residual is
  /// determined by the others and the ratio is meaningless.
  std::optional<double> v_over_sd;
};

/// Redundancy numbers below this leave V/SDV undefined.
inline constexpr double kNoRedundancy = 1e-9;

/// The stations in Network::stations order.
[[nodiscard]] std::vector<AdjustedStation> adjusted_stations(const Deck& deck,
                                                             const AdjustmentResult& result);
/// The parameters in unknown order (S1 1..n1, S2 1..n2, ...).
[[nodiscard]] std::vector<AdjustedParameter> adjusted_parameters(const Deck& deck,
                                                                 const AdjustmentResult& result);
/// Every observation, in the order of AdjustmentResult::observations.
[[nodiscard]] std::vector<ObservationReport> observation_reports(const Deck& deck,
                                                                 const AdjustmentResult& result);

/// Observations counted by kind (listing section 5).
struct ObservationCounts {
  int inertial_differences = 0;
  int held_coordinates = 0;
  int parameter_weights = 0;
};
[[nodiscard]] ObservationCounts count_observations(const AdjustmentResult& result);

}  // namespace inertc
