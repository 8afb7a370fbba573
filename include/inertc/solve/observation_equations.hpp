#pragma once
/// \file observation_equations.hpp
/// The unknowns and the observation equations of the adjustment (thesis §3.2 eqs. 3.3-3.6,
/// §4.3.3): which quantities are estimated, how they are numbered, which observations there
/// are, their weights, and the linearised rows A and misclosures L. The inertial differences
/// are those of the deck's observation model (observation_model.hpp, eq. 3.2).
///
/// Units: latitude and longitude in radians (longitude positive east), elevation in metres,
/// time in seconds, system parameters in the units of eq. 3.2.

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "inertc/deck/deck.hpp"
#include "inertc/deck/observation_model.hpp"

namespace inertc {

/// One unknown: a coordinate of a station, or a system parameter.
struct Unknown {
  enum class Kind { StationCoordinate, Parameter };
  Kind kind = Kind::StationCoordinate;
  std::size_t station = 0;                    ///< StationCoordinate: index into Network::stations
  Component component = Component::Latitude;  ///< StationCoordinate
  int category = 0;                           ///< Parameter: 0..8 for S1..S9
  int number = 0;                             ///< Parameter: 1-based number within the category
};

/// The numbering of the unknowns: first the three coordinates of every station in
/// Network::stations order (index 3s + component), then the parameters the allocation
/// creates, category by category (S1 1..n1, S2 1..n2, ...).
class UnknownIndex {
 public:
  UnknownIndex() = default;
  UnknownIndex(std::size_t station_count, const Allocation& allocation);

  [[nodiscard]] int station(std::size_t station_index, Component c) const {
    return static_cast<int>(3 * station_index) + static_cast<int>(c);
  }
  /// \param category 0..8, \param number 1-based
  [[nodiscard]] int parameter(int category, int number) const {
    return parameter_offset_[category] + number - 1;
  }
  [[nodiscard]] int size() const { return static_cast<int>(unknowns_.size()); }
  [[nodiscard]] int station_unknowns() const { return static_cast<int>(3 * station_count_); }
  [[nodiscard]] int parameter_unknowns() const { return size() - station_unknowns(); }
  [[nodiscard]] const Unknown& operator[](int index) const { return unknowns_[index]; }

 private:
  std::size_t station_count_ = 0;
  std::array<int, kCategories> parameter_offset_{};
  std::vector<Unknown> unknowns_;
};

/// One observation with its a-priori standard error.
struct Observation {
  ObservationKind kind = ObservationKind::InertialDifference;
  Component component = Component::Latitude;  ///< InertialDifference, HeldCoordinate
  std::size_t leg = 0;                        ///< InertialDifference: index into Network::legs
  std::size_t from = 0;                       ///< InertialDifference: index of reading i in the leg
  std::size_t to = 0;            ///< InertialDifference: index of reading j (= from + 1)
  std::size_t station_from = 0;  ///< InertialDifference: station index of reading i
  std::size_t station_to = 0;    ///< InertialDifference: station index of reading j; HeldCoordinate
  double t_from = 0.0;           ///< InertialDifference: t_i - t0, seconds
  double t_to = 0.0;             ///< InertialDifference: t_j - t0, seconds
  std::array<int, 3> parameters{-1, -1, -1};  ///< unknown index of the three S of this row, -1: off
  int unknown = -1;              ///< HeldCoordinate, ParameterWeight: the unknown observed directly
  double observed = 0.0;         ///< L_b: radians, metres or parameter units
  double sd = 0.0;               ///< standard error in the units of `observed`
  double metres_per_unit = 1.0;  ///< M or N cos(phi) for latitude/longitude rows, else 1
  int line = 0;                  ///< deck line of the record behind it (reading j, *FX*, *PW*)
  /// InertialDifference: the model that explains it (the deck's MODEL=).
  const ObservationModel* model = &challstrom_model();
};

/// The observations of a deck in a fixed order: for every leg, for every consecutive pair of
/// readings, latitude, longitude and elevation differences; then for every held station its
/// latitude, longitude and elevation; then the `*PW*` records (one per parameter they name).
///
/// Time terms use t0 = the leg's first reading, or with Options::t0 == TimeOrigin::Run the
/// first reading of the run's first leg. Metre standard errors of latitude and longitude are
/// converted to radians with M and N cos(phi) at the mean of the two shown latitudes (for a
/// difference) or at the station's preliminary latitude (for a held coordinate), so that the
/// weights stay fixed through the iterations (§4.3.3).
[[nodiscard]] std::vector<Observation> observations(const Deck& deck, const UnknownIndex& index);

/// The initial values X0: the stations' preliminary coordinates and zero parameters.
[[nodiscard]] Eigen::VectorXd initial_values(const Network& network, const UnknownIndex& index);

/// One linearised row of eq. 3.5: F(X0) and the non-zero partial derivatives dF/dX (eq. 3.4),
/// from ObservationModel::difference() for an inertial difference.
/// `unknowns` lists every unknown the observation involves, whatever the value of its
/// derivative, so that the sparsity pattern does not change between iterations; an unknown
/// appears once (derivatives of the same unknown are added, e.g. a leg that returns to the
/// station it started from).
struct LinearisedRow {
  double value = 0.0;  ///< F(X0)
  int size = 0;
  std::array<int, 9> unknowns{};
  std::array<double, 9> partials{};
};

/// The structural unknowns of an observation (those of LinearisedRow::unknowns), sorted: from
/// ObservationModel::involves(), so that they are the same as linearise()'s.
[[nodiscard]] std::vector<int> row_pattern(const Observation& observation);

/// The first observation row (the latitude) of every inertial difference: rows[leg][r] for the
/// difference from reading r to reading r + 1 of the leg (legs: Network::legs.size()); the
/// longitude and elevation rows follow it. A difference a leg lacks holds observations.size().
[[nodiscard]] std::vector<std::vector<std::size_t>> difference_rows(
    const std::vector<Observation>& observations, std::size_t legs);

/// For every reading, the unknowns of the differences it enters (the one ending at it and the
/// one starting from it), all three components, sorted: the unknowns whose cofactors the
/// reading's blunder test needs (reading_tests.hpp). Reading r + 1 of a leg couples the
/// stations of readings r and r + 2, and the components of the two, which N does not. A reading
/// at an end of a leg enters one difference, all of whose unknowns its neighbour's list holds,
/// so it has a list of its own only in a leg of one difference.
[[nodiscard]] std::vector<std::vector<int>> reading_couplings(
    const std::vector<Observation>& observations);

/// Evaluates F at x and its analytic partial derivatives (the model's, differentiated).
[[nodiscard]] LinearisedRow linearise(const Observation& observation, const Eigen::VectorXd& x);

/// The observation equations linearised at x (eq. 3.5): what N = A'PA, -A'PL and L'PL are made
/// of. At the solution L is V, the residuals (eq. 3.8).
struct LinearisedSystem {
  std::vector<LinearisedRow> rows;  ///< F(x) and A, one per observation, in their order
  std::vector<double> weights;      ///< P, diagonal, as given
  Eigen::VectorXd misclosures;      ///< L = F(x) - L_b
  /// L'PL, summed in the order of the observations: V'PV at the solution.
  [[nodiscard]] double weighted_square_sum() const;
};

/// Every observation of `observations` linearised at x, with the weights `weights` (one per
/// observation).
[[nodiscard]] LinearisedSystem linearised_system(const std::vector<Observation>& observations,
                                                 std::vector<double> weights,
                                                 const Eigen::VectorXd& x);

/// F(x) alone.
[[nodiscard]] double evaluate(const Observation& observation, const Eigen::VectorXd& x);

/// Weight p = sigma0^2 / sd^2 of eq. 3.6 (diagonal P).
[[nodiscard]] inline double weight(const Observation& observation, double variance) {
  return variance / (observation.sd * observation.sd);
}

}  // namespace inertc
