// What every observation model shares: the names of S1..S9, the three components at once for
// the simulator, and the choice of model by the MODEL= option.
#include "inertc/deck/observation_model.hpp"

namespace inertc {

std::string to_string(Component c) {
  switch (c) {
    case Component::Latitude:
      return "latitude";
    case Component::Longitude:
      return "longitude";
    case Component::Elevation:
      return "elevation";
  }
  return "?";
}

CoordinateDifference ObservationModel::differences(const SystemParameters& s,
                                                   const TimedPosition& i,
                                                   const TimedPosition& j) const {
  std::array<double, 3> value{};
  for (int c = 0; c < 3; ++c) {
    ComponentParameters mine{};
    for (int k = 0; k < 3; ++k) mine[k] = s[kParametersOfComponent[c][k]];
    value[c] = difference(static_cast<Component>(c), mine, i, j).value;
  }
  return {value[0], value[1], value[2]};
}

const ObservationModel& observation_model(ObservationModelKind kind) {
  switch (kind) {
    case ObservationModelKind::Challstrom:
      return challstrom_model();
  }
  return challstrom_model();
}

}  // namespace inertc
