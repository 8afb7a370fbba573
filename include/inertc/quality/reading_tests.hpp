#pragma once
/// \file reading_tests.hpp
/// Tests for blunders at the reading, the unit in which they happen in an inertial survey, and
/// the internal and external reliability of each reading (Baarda 1968; Teunissen 2000, ch. 4).
///
/// A reading j of a leg enters the differences j-1 -> j and j -> j+1 (eq. 3.2; the first and
/// the last reading of a leg only one). A blunder nabla = (north, east, up) in the latitude,
/// longitude and elevation the system showed at j adds +nabla to the first difference and
/// -nabla to the second: the alternative hypothesis L_b = F(X) + C nabla + e with a C of six
/// non-zero rows (three at the ends of a leg). With the least squares residuals e^ = -V, their
/// cofactors Q_vv = P^-1 - A Q A' (Q = (A'PA)^-1) and M = C'P Q_vv P C:
///   nabla^ = M^-1 C'P e^,   T_q = e^'P C M^-1 C'P e^ / sigma0^2 ~ chi-square(3) under H0,
/// the generalised likelihood ratio test of the q = 3 alternative (Teunissen's T_q); M / sigma0^2
/// is the inverse covariance of nabla^, so a blunder nabla is found with power beta0 when
/// nabla' M nabla / sigma0^2 = lambda0: the minimal detectable blunder (MDB) along a direction d
/// is sqrt(lambda0 sigma0^2 / d'M d), largest along the eigenvector of M's least eigenvalue.
///
/// The 6x6 block of Q_vv of a reading needs Q between the stations before and after it, which
/// need not be coupled in N and so may lie off the pattern of the adjustment's factor. The
/// adjustment therefore puts those couplings (reading_couplings()) on its factor's pattern
/// before it factors (AdjustmentOptions::covariance_cliques, listing_cliques(true)), and the
/// tests take every entry they need from its selected inverse: no factorisation of their own,
/// whatever the number of readings, and a fixed amount of work per reading. For an adjustment
/// made without them, reading_cofactors() factors N once more with the couplings added to its
/// pattern (explicit zeros: the matrix is the same).
///
/// Units: blunders and MDBs in metres north, east, up at the reading (latitude and longitude
/// converted with M and N cos(phi) at the latitude shown there); statistics dimensionless.

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "inertc/adjustment/adjustment.hpp"
#include "inertc/deck/deck.hpp"
#include "inertc/deck/options.hpp"
#include "inertc/quality/testing_theory.hpp"

namespace inertc {

/// Q = (A'PA)^-1 of `result` on a pattern that holds, for every reading, every pair of the
/// unknowns of the differences it enters (reading_couplings()): the adjustment's own cofactors
/// (shared) when their pattern holds them, as an adjustment given them among its cliques makes
/// it (listing_cliques()); otherwise the cofactors of its normal system at its solution
/// (system_at_solution()) holding them (covariance_factor(), as `method` says), one
/// factorisation more, counted into `counters` when given.
[[nodiscard]] Cofactors reading_cofactors(const AdjustmentResult& result,
                                          CofactorCounters* counters = nullptr,
                                          PairMethod method = PairMethod::Automatic);

/// A reading of the deck: leg and position in it.
struct ReadingRef {
  std::size_t leg = 0;      ///< index into Network::legs
  std::size_t reading = 0;  ///< index into Leg::readings
  friend bool operator==(const ReadingRef&, const ReadingRef&) = default;
};

/// The difference rows a reading enters (3 or 6 indices into the observations, latitude,
/// longitude, elevation of each difference) and the sign with which its blunder enters each:
/// +1 in the difference ending at it, -1 in the one starting from it.
struct ReadingRows {
  std::vector<std::size_t> observations;
  std::vector<double> signs;
};

/// A reading with its rows.
struct ReadingLayout {
  ReadingRef ref;
  ReadingRows rows;
};

/// Every reading of `network` that enters at least one difference of `observations` (as
/// observations(deck, index) orders them), legs and readings in deck order.
[[nodiscard]] std::vector<ReadingLayout> reading_layout(
    const Network& network, const std::vector<Observation>& observations);

/// A reading's rows restricted to the unknowns they involve: the sorted union of those unknowns
/// and A on them (one row per linearised row, in order).
struct LocalRows {
  std::vector<int> unknowns;
  Eigen::MatrixXd design;
};
[[nodiscard]] LocalRows local_rows(const std::vector<LinearisedRow>& rows);

/// The cofactors of those rows' residuals, Q_vv = P^-1 - A Q A', with weights P and the
/// entries Q_ij of the unknowns from `cofactor(i, j)`.
[[nodiscard]] Eigen::MatrixXd residual_cofactors(const LocalRows& local,
                                                 const Eigen::VectorXd& weights,
                                                 const std::function<double(int, int)>& cofactor);
/// The same, with the cofactors of local.unknowns given as a block (Cofactors::entries()).
[[nodiscard]] Eigen::MatrixXd residual_cofactors(const LocalRows& local,
                                                 const Eigen::VectorXd& weights,
                                                 const Eigen::MatrixXd& q);

/// What the test of one reading takes from an adjustment: for each of its rows (ReadingRows
/// order) the weight p, the least squares misclosure e^ = -V and, for all rows together, the
/// cofactor matrix of the residuals Q_vv = P^-1 - A Q A'.
struct ReadingEvidence {
  Eigen::VectorXd weights;
  Eigen::VectorXd misclosures;
  Eigen::MatrixXd residual_cofactors;
};

/// The weights and misclosures of a reading's rows (the indices `rows`, ReadingRows order): row
/// j's weight is `weight(j)`, its misclosure `misclosure(j)`. Q_vv is the caller's: each way of
/// testing a reading (at the solution, after removals, tested back in) has its own.
[[nodiscard]] ReadingEvidence reading_evidence(
    const std::vector<std::size_t>& rows, const std::function<double(std::size_t)>& weight,
    const std::function<double(std::size_t)>& misclosure);

/// The figures of the adjustment a reading's test is made in.
struct TestedAdjustment {
  double a_priori_variance = 1.0;  ///< sigma0^2
  double vtpv = 0.0;
  int degrees_of_freedom = 0;
  bool reliability = true;  ///< false: the test alone, no MDB (a snooping round's need)
};

/// The test and the internal reliability of one reading.
struct ReadingTest {
  ReadingRef ref;
  int line = 0;                           ///< deck line of the `*UP*` / `*MK*` card
  std::string sequence;                   ///< its sequence number (columns 1-6)
  int ssn = 0;                            ///< its station
  int leg_number = 0;                     ///< Leg::number
  std::vector<std::size_t> observations;  ///< the difference rows it enters (3 or 6)
  /// False when the adjustment absorbs a blunder of this reading whole (the least eigenvalue of
  /// M is below 1e-8 of that of C'PC, e.g. the only reading of a new station): no test, no MDB.
  bool testable = false;
  Eigen::Vector3d blunder = Eigen::Vector3d::Zero();      ///< nabla^, metres north, east, up
  Eigen::Matrix3d information = Eigen::Matrix3d::Zero();  ///< M (1/m^2 times sigma0^2)
  double statistic = 0.0;                                 ///< T_q, chi-square(3) under H0
  double f_statistic = 0.0;  ///< its F form, F(3, df - 3); NaN when df <= 3
  bool rejected = false;     ///< T_q > BMethodLevels::critical_q
  /// The MDB, metres: its length along the worst direction, the vector there, and the extents
  /// north, east and up of the ellipsoid nabla' M nabla = lambda0 sigma0^2.
  double mdb = 0.0;
  Eigen::Vector3d mdb_vector = Eigen::Vector3d::Zero();
  Eigen::Vector3d mdb_extent = Eigen::Vector3d::Zero();
  /// Baarda's bias-to-noise ratio sqrt(lambda_x) of the MDB: lambda_x sigma0^2 =
  /// nabla' C'P A Q A'P C nabla = nabla' (C'PC - M) nabla, the shift of the solution that the
  /// MDB causes in the metric of the normal equations. No estimable quantity f moves by more
  /// than sqrt(lambda_x) sigma_f (Cauchy-Schwarz; Baarda 1968; Teunissen 2000, ch. 4).
  double bias_to_noise = 0.0;
};

/// The w- and tau-tests and the MDB of one difference component.
struct DifferenceTest {
  std::size_t observation = 0;  ///< index into AdjustmentResult::observations
  int leg_number = 0;           ///< Leg::number
  int from_ssn = 0;             ///< the stations of its two readings
  int to_ssn = 0;
  Component component = Component::Latitude;
  double w = 0.0;             ///< e^ / (sigma0 sqrt(q_vv)) = -V / SDV
  double tau = 0.0;           ///< e^ / (sigma0_hat sqrt(q_vv)); NaN when DF <= 1
  bool w_rejected = false;    ///< |w| > z_(1 - alpha0/2)
  bool tau_rejected = false;  ///< |tau| > tau_critical(alpha0, DF)
  double mdb = 0.0;           ///< sigma sqrt(lambda0 / r) metres; infinite when r ~ 0
};

/// External reliability of a reading: the effect of its undetected MDB (mdb_vector), exact or
/// bounded (ExternalReliabilities::exact).
struct ExternalReliability {
  double coordinate = 0.0;  ///< largest |shift| of a station coordinate, metres
  std::size_t station = 0;  ///< the station it moves most (index into Network::stations)
  int station_ssn = 0;      ///< its SSN
  Component component = Component::Latitude;
  double length_ratio = 0.0;        ///< largest |shift of length| / length over the lines
  std::optional<std::size_t> line;  ///< index into directly_connected_lines(), if any line
  int line_from_ssn = 0;            ///< that line's ends
  int line_to_ssn = 0;
};

/// Every test of an adjustment.
struct ReadingTests {
  BMethodLevels levels;                     ///< q = 3
  double tau_critical = 0.0;                ///< NaN when DF <= 1
  double f_critical = 0.0;                  ///< F(3, DF - 3) at 1 - alpha_q; NaN when DF <= 3
  std::vector<ReadingTest> readings;        ///< legs, readings in deck order
  std::vector<DifferenceTest> differences;  ///< every InertialDifference row, in order

  [[nodiscard]] int testable_count() const;
  [[nodiscard]] int rejected_count() const;
  /// What a deck without blunders rejects on average: each testable reading is rejected with
  /// probability alpha_q under H0 (the calibration tests check the count by simulation).
  [[nodiscard]] double expected_rejections() const {
    return static_cast<double>(testable_count()) * levels.alpha_q;
  }
};

/// The level at which the snooping names suspects (SNOOPLEVEL=, ALPHAF=, ALPHA0=, BETA0=), for
/// `tested` testable readings.
struct DetectionLevel {
  SnoopLevel mode = SnoopLevel::Family;
  int tested = 0;       ///< m, the testable readings of the adjustment with all of them
  int simulations = 0;  ///< SIMULATED: the decks simulated; else 0
  /// SIMULATED: the largest T_q of each simulated deck, ascending; else empty.
  std::vector<double> simulated_largest;
  /// The probability that a deck without blunders names any suspect: ALPHAF under FAMILY (an
  /// upper bound, sidak_level()); under READING what the per-reading level gives a list of m
  /// independent tests, 1 - (1 - alpha_q)^m.
  double alpha_family = 0.0;
  BMethodLevels in_force;     ///< what the tests apply: rejection, MDBs, reliability
  BMethodLevels per_reading;  ///< the B-method's own (ALPHA0, BETA0): above it, a reading is
                              ///< flagged when it is not suspect at the level in force
};

/// The level of `options` for `tested` testable readings. FAMILY: the q = 3 test at
/// sidak_level(ALPHAF, tested), lambda0 and the w-test's level following from it with BETA0
/// (b_method_at_level_q), so that an MDB is found with power BETA0 by the test applied.
/// READING: b_method(ALPHA0, BETA0, 3). With no testable reading, the per-reading level.
[[nodiscard]] DetectionLevel detection_level(const Options& options, int tested);

/// The largest T_q of a deck without blunders, by simulation from the adjustment's own model
/// (Lehmann 2012, "Improved critical values for extreme normalized and studentized residuals in
/// Gauss-Markov models", J Geod 86): `simulations` error vectors e ~ N(0, sigma0^2 P^-1) over
/// every observation of `result` (a fixed stream from `seed`, so that a listing is reproducible),
/// each adjusted with the factor in hand (e^ = e - A Q A'P e), every testable reading of `tests`
/// tested on e^ as in test_reading(), the largest T_q kept. Ascending.
[[nodiscard]] std::vector<double> simulated_largest_statistics(const Deck& deck,
                                                               const AdjustmentResult& result,
                                                               const Cofactors& cofactors,
                                                               const ReadingTests& tests,
                                                               int simulations, std::uint64_t seed);

/// The level of the deck for the tests `tests` of `result` (made at any level): as
/// detection_level(options, tested) for FAMILY and READING; for SIMULATED the critical value is
/// the (1 - ALPHAF) quantile of simulated_largest_statistics() (SIMULATIONS of them), the level per
/// reading the chi-square(3) probability above it, lambda0 and the w-test's level from that
/// level and BETA0.
[[nodiscard]] DetectionLevel detection_level(const Deck& deck, const AdjustmentResult& result,
                                             const Cofactors& cofactors, const ReadingTests& tests);

/// Puts `tests`, made at some levels, at `levels`: the rejections, the critical values, and the
/// MDBs and bias-to-noise ratios, which grow as sqrt(lambda0). The statistics do not change.
void apply_levels(ReadingTests& tests, const BMethodLevels& levels, int degrees_of_freedom);

/// The test and internal reliability of the reading `layout` of `deck`, from its evidence in an
/// adjustment whose observations are `observations`.
[[nodiscard]] ReadingTest test_reading(const Deck& deck, const ReadingLayout& layout,
                                       const std::vector<Observation>& observations,
                                       const ReadingEvidence& evidence,
                                       const TestedAdjustment& adjustment,
                                       const BMethodLevels& levels);

/// Tests the readings and differences of `result`, an adjustment of `deck` made with
/// observation statistics (AdjustmentOptions::observation_statistics, the default).
[[nodiscard]] ReadingTests test_readings(const Deck& deck, const AdjustmentResult& result,
                                         const Cofactors& cofactors, const BMethodLevels& levels);
/// The tests at the deck's own detection level, and that level.
struct LevelledReadingTests {
  ReadingTests tests;
  DetectionLevel level;
};
/// Tests at the B-method's per-reading level first: the testable readings they find set the
/// deck's level (detection_level(): SNOOPLEVEL=, ALPHAF=), at which they are then judged.
[[nodiscard]] LevelledReadingTests test_readings_at_deck_level(const Deck& deck,
                                                               const AdjustmentResult& result,
                                                               const Cofactors& cofactors);
/// The same at the deck's own level, without the level.
[[nodiscard]] ReadingTests test_readings(const Deck& deck, const AdjustmentResult& result,
                                         const Cofactors& cofactors);
/// The same, factoring the cofactors itself.
[[nodiscard]] ReadingTests test_readings(const Deck& deck, const AdjustmentResult& result,
                                         const BMethodLevels& levels);

/// AUTO's limit (`EXTERNAL=AUTO`): the external reliability is exact up to this many testable
/// readings and bounded beyond. The exact one solves over the whole factor once per reading, so
/// its cost grows as readings times factor: on a 32 x 32 grid (4,096 readings) it was a fifth of
/// the whole run, on a 70 x 70 grid (19,600) most of it.
inline constexpr int kExactExternalReadings = 5000;

/// Whether `method` makes the external reliability of `testable` readings exactly.
[[nodiscard]] bool external_is_exact(ExternalMethod method, int testable);

/// The external reliability of every reading of an adjustment.
struct ExternalReliabilities {
  ExternalMethod method = ExternalMethod::Auto;  ///< as the deck asked (EXTERNAL=)
  int testable = 0;                              ///< readings tested, which AUTO decides by
  /// True: each reading's shifts are those its MDB causes. False: they are Baarda's bounds,
  /// its bias-to-noise ratio times `scale`.
  bool exact = true;
  /// Bounds only: the largest a-priori standard deviation of a station coordinate (metres, with
  /// its station and component) and of a line's length over its length (with its line). No
  /// undetected MDB moves a coordinate or a length by more than its bias-to-noise ratio times
  /// these.
  ExternalReliability scale;
  std::vector<ExternalReliability> readings;  ///< same order as ReadingTests::readings
};

/// The external reliability of each testable reading of `tests` (untestable ones get zeros),
/// by `method`. Exact: a solve with the factor per reading, made for blocks of readings at a
/// time. Bound: from each reading's bias-to-noise ratio and the standard deviations of the
/// coordinates and lines, from the adjustment's own cofactors (result.cofactors).
[[nodiscard]] ExternalReliabilities external_reliability(const Deck& deck,
                                                         const AdjustmentResult& result,
                                                         const Cofactors& cofactors,
                                                         const ReadingTests& tests,
                                                         ExternalMethod method);

/// The sparse column A'P C nabla of a blunder nabla (metres north, east, up) in reading `ref`:
/// the change of A'PL that it makes (exposed for tests).
[[nodiscard]] Eigen::VectorXd blunder_normal_column(const Deck& deck,
                                                    const AdjustmentResult& result,
                                                    const ReadingTest& test,
                                                    const Eigen::Vector3d& nabla);

/// Metres on the ground per unit of station unknown `unknown` of `result` (M or N cos(phi) at
/// the station's adjusted latitude for latitude and longitude, 1 for elevation).
[[nodiscard]] double station_metres(const Deck& deck, const AdjustmentResult& result, int unknown);

/// Metres per unit of latitude and longitude (and 1 for elevation) at a reading's shown
/// latitude: how a blunder in metres enters its differences.
[[nodiscard]] Eigen::Vector3d reading_metres_per_unit(const Deck& deck, const Reading& reading);

}  // namespace inertc
