// Eq. 3.2 of the thesis (§3.1), Hannah's error model rewritten for coordinate differences:
//   dphi_ij = (1 + S1)(phi_j - phi_i) + S2 (lam_j - lam_i) + S3 {(t_j - t0)^2 - (t_i - t0)^2}
//   dlam_ij = (1 + S4)(lam_j - lam_i) + S5 (phi_j - phi_i) + S6 {(t_j - t0)^2 - (t_i - t0)^2}
//   dh_ij   = (h_j - h_i) + S7 (phi_j - phi_i) + S8 (lam_j - lam_i) + S9 (t_j - t_i)
// The thesis calls S7 S8 unitless and S9 rad/s; with elevations in metres and angles in
// radians they are metres per radian and metres per second, which is what is printed.
#include "inertc/deck/angle.hpp"
#include "inertc/deck/observation_model.hpp"

namespace inertc {

namespace {

constexpr std::array<SystemParameterTerm, kCategories> kTerms{{
    {"SCALE OF LATITUDE DIFFERENCES", "1"},
    {"LATITUDE FROM LONGITUDE DIFFERENCES", "1"},
    {"LATITUDE DRIFT, TIME SQUARED", "RAD/S**2"},
    {"SCALE OF LONGITUDE DIFFERENCES", "1"},
    {"LONGITUDE FROM LATITUDE DIFFERENCES", "1"},
    {"LONGITUDE DRIFT, TIME SQUARED", "RAD/S**2"},
    {"ELEVATION FROM LATITUDE DIFFERENCES", "M/RAD"},
    {"ELEVATION FROM LONGITUDE DIFFERENCES", "M/RAD"},
    {"ELEVATION DRIFT, TIME", "M/S"},
}};

class ChallstromModel final : public ObservationModel {
 public:
  [[nodiscard]] ObservationModelKind kind() const override {
    return ObservationModelKind::Challstrom;
  }
  [[nodiscard]] std::string_view equation() const override { return "EQ. 3.2"; }
  [[nodiscard]] const SystemParameterTerm& term(int category) const override {
    return kTerms[static_cast<std::size_t>(category)];
  }

  [[nodiscard]] ModelledDifference difference(Component c, const ComponentParameters& s,
                                              const TimedPosition& i,
                                              const TimedPosition& j) const override {
    const double dphi = j.latitude - i.latitude;
    const double dlam = longitude_difference(j.longitude, i.longitude);
    const double dt2 = j.time * j.time - i.time * i.time;
    ModelledDifference d;
    switch (c) {
      case Component::Latitude:
        d.value = (1.0 + s[0]) * dphi + s[1] * dlam + s[2] * dt2;
        d.d_to = {1.0 + s[0], s[1], 0.0};
        d.d_parameters = {dphi, dlam, dt2};
        break;
      case Component::Longitude:
        d.value = (1.0 + s[0]) * dlam + s[1] * dphi + s[2] * dt2;
        d.d_to = {s[1], 1.0 + s[0], 0.0};
        d.d_parameters = {dlam, dphi, dt2};
        break;
      case Component::Elevation:
        d.value =
            (j.elevation - i.elevation) + s[0] * dphi + s[1] * dlam + s[2] * (j.time - i.time);
        d.d_to = {s[0], s[1], 1.0};
        d.d_parameters = {dphi, dlam, j.time - i.time};
        break;
    }
    // Every coordinate enters as a difference j - i.
    for (int k = 0; k < 3; ++k) d.d_from[k] = -d.d_to[k];
    return d;
  }

  [[nodiscard]] bool involves(Component c, Component coordinate,
                              const ParametersPresent& present) const override {
    if (coordinate == c) return true;
    switch (c) {
      case Component::Latitude:  // S2 multiplies the longitude difference
        return coordinate == Component::Longitude && present[1];
      case Component::Longitude:  // S5 multiplies the latitude difference
        return coordinate == Component::Latitude && present[1];
      case Component::Elevation:  // S7, S8 multiply the latitude, longitude differences
        return coordinate == Component::Latitude ? present[0] : present[1];
    }
    return false;
  }
};

}  // namespace

const ObservationModel& challstrom_model() {
  static const ChallstromModel model;
  return model;
}

}  // namespace inertc
