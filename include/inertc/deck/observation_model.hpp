#pragma once
/// \file observation_model.hpp
/// The observation model: the coordinate differences an inertial system shows between two
/// consecutive readings i, j of a leg, given the true positions and nine system parameters, with
/// the analytic partial derivatives the adjustment needs (thesis §3.1), and everything about the
/// parameters S1..S9: their names, units, meanings, groups and the component each enters.
///
/// The simulator, the adjustment, the listing and the plots all go through this interface.
/// Every model has the same shape: nine parameters, three per component (S1-S3 latitude, S4-S6
/// longitude, S7-S9 elevation), each in one of the three groups of §4.3.1 that the allocation
/// schemes allocate alike; what a model defines is the value, the derivatives, and what its
/// parameters mean. A second model (e.g. the thesis' eq. 3.1, Hannah's form) is one new source
/// file implementing ObservationModel plus its case in observation_model().
///
/// Units: latitude and longitude in radians (longitude positive east), elevation in metres, time
/// in seconds.

#include <array>
#include <cstddef>
#include <string>
#include <string_view>

#include "inertc/deck/options.hpp"

namespace inertc {

/// Number of system parameter categories S1..S9.
inline constexpr int kCategories = 9;

/// The coordinate a station unknown or an observation refers to.
enum class Component { Latitude = 0, Longitude = 1, Elevation = 2 };

/// Which kind of observation a row is.
enum class ObservationKind {
  InertialDifference,  ///< eq. 3.2: a coordinate difference between consecutive readings
  HeldCoordinate,      ///< `*FX*`: a direct observation of a held station's coordinate
  ParameterWeight,     ///< `*PW*`: a direct observation of a system parameter
};

/// "latitude", "longitude", "elevation".
[[nodiscard]] std::string to_string(Component c);

/// The parameter groups of §4.3.1: group 1 scale (S1 S4), group 2 misalignment
/// (S2 S5 S7 S8), group 3 drift (S3 S6 S9). Index: category 0..8 -> group 0..2.
inline constexpr std::array<int, kCategories> kGroupOfCategory{0, 1, 2, 0, 1, 2, 1, 1, 2};
/// The groups' names, index 0..2.
inline constexpr std::array<std::string_view, 3> kGroupNames{"scale", "misalignment", "drift"};

/// The three categories that enter each component (index: Component), in the order of
/// ComponentParameters.
inline constexpr std::array<std::array<int, 3>, 3> kParametersOfComponent{
    {{0, 1, 2}, {3, 4, 5}, {6, 7, 8}}};

/// The component a category enters.
[[nodiscard]] constexpr Component component_of(int category) {
  return static_cast<Component>(category / 3);
}

/// "S1" .. "S9".
[[nodiscard]] constexpr std::string_view system_parameter_name(int category) {
  constexpr std::array<std::string_view, kCategories> kNames{"S1", "S2", "S3", "S4", "S5",
                                                             "S6", "S7", "S8", "S9"};
  return kNames[static_cast<std::size_t>(category)];
}

/// What one parameter category of a model is.
struct SystemParameterTerm {
  std::string_view meaning;  ///< what it multiplies, upper case (listing section 2)
  std::string_view unit;     ///< upper case as printed ("1", "RAD/S**2", "M/RAD", "M/S")
};

/// System parameter values S1..S9 (index 0..8) in the units of the model; a category left out
/// of the model is 0.
using SystemParameters = std::array<double, kCategories>;
/// The three parameters of one component (kParametersOfComponent), 0 where left out.
using ComponentParameters = std::array<double, 3>;

/// A station position with the time of the reading made there.
struct TimedPosition {
  double latitude = 0.0;   ///< radians
  double longitude = 0.0;  ///< radians, positive east
  double elevation = 0.0;  ///< metres
  double time = 0.0;       ///< seconds since t0
};

/// Coordinate differences as shown by the system: radians, radians, metres.
struct CoordinateDifference {
  double latitude = 0.0;
  double longitude = 0.0;
  double elevation = 0.0;
};

/// One component of the modelled difference and its partial derivatives.
struct ModelledDifference {
  double value = 0.0;
  std::array<double, 3> d_from{};        ///< by latitude, longitude, elevation of reading i
  std::array<double, 3> d_to{};          ///< by latitude, longitude, elevation of reading j
  std::array<double, 3> d_parameters{};  ///< by the component's three parameters
};

/// The parameters of one component that are in the model (allocated to the leg).
using ParametersPresent = std::array<bool, 3>;

class ObservationModel {
 public:
  virtual ~ObservationModel() = default;

  [[nodiscard]] virtual ObservationModelKind kind() const = 0;
  /// Where the model is written down, as the listing cites it ("EQ. 3.2").
  [[nodiscard]] virtual std::string_view equation() const = 0;
  /// What category 0..8 means and its unit.
  [[nodiscard]] virtual const SystemParameterTerm& term(int category) const = 0;

  /// Component c of the difference shown between readings i and j, and its partials.
  [[nodiscard]] virtual ModelledDifference difference(Component c, const ComponentParameters& s,
                                                      const TimedPosition& i,
                                                      const TimedPosition& j) const = 0;

  /// Whether component c depends on coordinate `coordinate` of the two stations whatever the
  /// values, given which of c's parameters are in the model: the sparsity pattern of a row,
  /// fixed through the iterations.
  [[nodiscard]] virtual bool involves(Component c, Component coordinate,
                                      const ParametersPresent& present) const = 0;

  /// All three components' values (the simulator's readings).
  [[nodiscard]] CoordinateDifference differences(const SystemParameters& s, const TimedPosition& i,
                                                 const TimedPosition& j) const;
};

/// The model an `*OP*` MODEL= option names.
[[nodiscard]] const ObservationModel& observation_model(ObservationModelKind kind);

/// Eq. 3.2 of the thesis (challstrom_model.cpp).
[[nodiscard]] const ObservationModel& challstrom_model();

}  // namespace inertc
