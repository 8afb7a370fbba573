#include "inertc/quality/reading_tests.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/SparseCore>
#include <algorithm>
#include <array>
#include <boost/random/normal_distribution.hpp>
#include <cmath>
#include <limits>
#include <optional>
#include <random>
#include <stdexcept>

#include "inertc/adjustment/length_relative_accuracy.hpp"
#include "inertc/solve/covariance_factor.hpp"
#include "inertc/solve/normal_equations.hpp"

namespace inertc {

namespace {

constexpr double kUntestable = 1e-8;

ReadingRows reading_rows(const std::vector<std::vector<std::size_t>>& rows, ReadingRef ref,
                         std::size_t readings) {
  ReadingRows out;
  const auto add = [&](std::size_t first, double sign) {
    for (std::size_t c = 0; c < 3; ++c) {
      out.observations.push_back(first + c);
      out.signs.push_back(sign);
    }
  };
  if (ref.reading >= 1) add(rows[ref.leg][ref.reading - 1], 1.0);
  if (ref.reading + 1 < readings) add(rows[ref.leg][ref.reading], -1.0);
  return out;
}

// The unknowns of a set of rows, sorted, each once.
std::vector<int> union_of(const std::vector<LinearisedRow>& rows) {
  std::vector<int> u;
  for (const LinearisedRow& row : rows)
    u.insert(u.end(), row.unknowns.begin(), row.unknowns.begin() + row.size);
  std::sort(u.begin(), u.end());
  u.erase(std::unique(u.begin(), u.end()), u.end());
  return u;
}

std::vector<LinearisedRow> linearised(const AdjustmentResult& result,
                                      const std::vector<std::size_t>& observations) {
  std::vector<LinearisedRow> rows;
  rows.reserve(observations.size());
  for (std::size_t i : observations)
    rows.push_back(linearise(result.observations[i], result.values));
  return rows;
}

}  // namespace

Cofactors reading_cofactors(const AdjustmentResult& result, CofactorCounters* counters,
                            PairMethod method) {
  std::vector<std::vector<int>> couplings = reading_couplings(result.observations);
  const Cofactors& own = result.cofactors;
  if (own.size() == result.unknown_count() &&
      std::all_of(couplings.begin(), couplings.end(),
                  [&own](const std::vector<int>& coupling) { return own.holds(coupling); }))
    return counters ? own.counted_by(counters) : own;
  if (result.weights.size() != result.observations.size())
    throw std::logic_error("reading cofactors need the adjustment's weights");
  const LinearisedSystem system = system_at_solution(result);
  NormalEquations normal(result.observations, result.unknown_count());
  normal.assemble(system.rows, system.weights, system.misclosures);
  CovarianceFactor factor = covariance_factor(normal, std::move(couplings), counters, method);
  if (factor.failed_unknown)
    throw std::logic_error(
        "the normal equations of a finished adjustment are not positive definite");
  return std::move(factor.cofactors);
}

double station_metres(const Deck& deck, const AdjustmentResult& result, int unknown) {
  const Unknown& u = result.unknowns[unknown];
  const double phi = result.station_value(u.station, Component::Latitude);
  switch (u.component) {
    case Component::Latitude:
      return deck.ellipsoid.metres_per_radian(phi).latitude;
    case Component::Longitude:
      return deck.ellipsoid.metres_per_radian(phi).longitude;
    case Component::Elevation:
      return 1.0;
  }
  return 1.0;
}

Eigen::Vector3d reading_metres_per_unit(const Deck& deck, const Reading& reading) {
  const MetresPerRadian metres = deck.ellipsoid.metres_per_radian(reading.latitude);
  return {metres.latitude, metres.longitude, 1.0};
}

namespace {

// C of the reading's rows: sign / (metres per unit) in the row's component.
Eigen::MatrixXd blunder_design(const Deck& deck, const std::vector<Observation>& observations,
                               const ReadingRef& ref, const ReadingRows& rows) {
  const Reading& reading = deck.network.legs[ref.leg].readings[ref.reading];
  const Eigen::Vector3d metres = reading_metres_per_unit(deck, reading);
  Eigen::MatrixXd c = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(rows.observations.size()), 3);
  for (std::size_t r = 0; r < rows.observations.size(); ++r) {
    const int k = static_cast<int>(observations[rows.observations[r]].component);
    c(static_cast<Eigen::Index>(r), k) = rows.signs[r] / metres[k];
  }
  return c;
}

ReadingTest test_one(const Deck& deck, const AdjustmentResult& result, const Cofactors& cofactors,
                     const BMethodLevels& levels, const ReadingLayout& layout) {
  const LocalRows local = local_rows(linearised(result, layout.rows.observations));
  ReadingEvidence evidence = reading_evidence(
      layout.rows.observations, [&](std::size_t i) { return result.weights[i]; },
      [&](std::size_t i) { return -result.residuals[i].residual; });
  const std::optional<Eigen::MatrixXd> q = cofactors.entries(local.unknowns);
  if (!q) throw std::out_of_range("a cofactor off the pattern of the factor");
  evidence.residual_cofactors = residual_cofactors(local, evidence.weights, *q);
  return test_reading(deck, layout, result.observations, evidence,
                      {result.a_priori_variance, result.vtpv, result.degrees_of_freedom}, levels);
}

}  // namespace

ReadingEvidence reading_evidence(const std::vector<std::size_t>& rows,
                                 const std::function<double(std::size_t)>& weight,
                                 const std::function<double(std::size_t)>& misclosure) {
  const auto nr = static_cast<Eigen::Index>(rows.size());
  ReadingEvidence evidence;
  evidence.weights.resize(nr);
  evidence.misclosures.resize(nr);
  for (Eigen::Index r = 0; r < nr; ++r) {
    const std::size_t j = rows[static_cast<std::size_t>(r)];
    evidence.weights[r] = weight(j);
    evidence.misclosures[r] = misclosure(j);
  }
  return evidence;
}

int ReadingTests::testable_count() const {
  return static_cast<int>(std::count_if(readings.begin(), readings.end(),
                                        [](const ReadingTest& t) { return t.testable; }));
}

int ReadingTests::rejected_count() const {
  // An untestable reading is never rejected (test_reading()).
  return static_cast<int>(std::count_if(readings.begin(), readings.end(),
                                        [](const ReadingTest& t) { return t.rejected; }));
}

LocalRows local_rows(const std::vector<LinearisedRow>& rows) {
  LocalRows out;
  out.unknowns = union_of(rows);
  out.design = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(rows.size()),
                                     static_cast<Eigen::Index>(out.unknowns.size()));
  for (std::size_t r = 0; r < rows.size(); ++r)
    for (int k = 0; k < rows[r].size; ++k) {
      const auto at =
          std::lower_bound(out.unknowns.begin(), out.unknowns.end(), rows[r].unknowns[k]) -
          out.unknowns.begin();
      out.design(static_cast<Eigen::Index>(r), at) += rows[r].partials[k];
    }
  return out;
}

Eigen::MatrixXd residual_cofactors(const LocalRows& local, const Eigen::VectorXd& weights,
                                   const std::function<double(int, int)>& cofactor) {
  const std::vector<int>& u = local.unknowns;
  const auto nu = static_cast<Eigen::Index>(u.size());
  Eigen::MatrixXd q(nu, nu);
  for (Eigen::Index a = 0; a < nu; ++a)
    for (Eigen::Index b = a; b < nu; ++b) q(a, b) = q(b, a) = cofactor(u[a], u[b]);
  return residual_cofactors(local, weights, q);
}

Eigen::MatrixXd residual_cofactors(const LocalRows& local, const Eigen::VectorXd& weights,
                                   const Eigen::MatrixXd& q) {
  Eigen::MatrixXd qvv = -(local.design * q * local.design.transpose());
  qvv.diagonal() += weights.cwiseInverse();
  return qvv;
}

std::vector<ReadingLayout> reading_layout(const Network& network,
                                          const std::vector<Observation>& observations) {
  const auto rows = difference_rows(observations, network.legs.size());
  std::vector<ReadingLayout> out;
  for (std::size_t l = 0; l < network.legs.size(); ++l) {
    const std::size_t n = network.legs[l].readings.size();
    if (n < 2) continue;
    for (std::size_t r = 0; r < n; ++r) out.push_back({{l, r}, reading_rows(rows, {l, r}, n)});
  }
  return out;
}

ReadingTest test_reading(const Deck& deck, const ReadingLayout& layout,
                         const std::vector<Observation>& observations,
                         const ReadingEvidence& evidence, const TestedAdjustment& adjustment,
                         const BMethodLevels& levels) {
  const Leg& leg = deck.network.legs[layout.ref.leg];
  const Reading& reading = leg.readings[layout.ref.reading];
  ReadingTest test;
  test.ref = layout.ref;
  test.line = reading.line;
  test.sequence = reading.sequence;
  test.ssn = reading.ssn;
  test.leg_number = leg.number;
  test.observations = layout.rows.observations;
  const Eigen::VectorXd& p = evidence.weights;
  const Eigen::MatrixXd c = blunder_design(deck, observations, layout.ref, layout.rows);
  const Eigen::MatrixXd pc = p.asDiagonal() * c;
  Eigen::Matrix3d m = pc.transpose() * evidence.residual_cofactors * pc;
  m = 0.5 * (m + m.transpose()).eval();
  test.information = m;
  // Testability: M against C'PC, the information the differences alone give on nabla; their
  // ratio is the redundancy of the reading in each direction, between 0 and 1.
  const Eigen::Vector3d cpc = (c.transpose() * pc).diagonal();
  const Eigen::Vector3d root = cpc.cwiseSqrt().cwiseInverse();
  const Eigen::Matrix3d relative = root.asDiagonal() * m * root.asDiagonal();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> redundancy(relative);
  if (!(redundancy.eigenvalues()[0] > kUntestable)) return test;
  test.testable = true;
  const double variance = adjustment.a_priori_variance;
  const Eigen::Vector3d gradient = pc.transpose() * evidence.misclosures;
  const Eigen::Matrix3d m_inverse = m.inverse();
  test.blunder = m_inverse * gradient;
  test.statistic = gradient.dot(test.blunder) / variance;
  test.f_statistic = f_statistic(test.statistic, levels.q, adjustment.vtpv / variance,
                                 adjustment.degrees_of_freedom);
  test.rejected = test.statistic > levels.critical_q;
  if (!adjustment.reliability) return test;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(m);
  test.mdb = std::sqrt(levels.lambda0 * variance / eigen.eigenvalues()[0]);
  Eigen::Vector3d direction = eigen.eigenvectors().col(0);
  Eigen::Index largest = 0;
  direction.cwiseAbs().maxCoeff(&largest);
  if (direction[largest] < 0.0) direction = -direction;  // one sign, for the same output
  test.mdb_vector = test.mdb * direction;
  for (int k = 0; k < 3; ++k)
    test.mdb_extent[k] = std::sqrt(levels.lambda0 * variance * m_inverse(k, k));
  // nabla' M nabla = lambda0 sigma0^2 along the MDB, so C'PC gives the rest of its information.
  const Eigen::Matrix3d cpc_full = c.transpose() * pc;
  const double lambda_x =
      test.mdb_vector.dot(cpc_full * test.mdb_vector) / variance - levels.lambda0;
  test.bias_to_noise = std::sqrt(std::max(0.0, lambda_x));
  return test;
}

ReadingTests test_readings(const Deck& deck, const AdjustmentResult& result,
                           const Cofactors& cofactors, const BMethodLevels& levels) {
  if (result.residuals.size() != result.observations.size())
    throw std::logic_error(
        "reading tests need an adjustment with observation statistics "
        "(AdjustmentOptions::observation_statistics)");
  ReadingTests tests;
  tests.levels = levels;
  const int df = result.degrees_of_freedom;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  tests.tau_critical = df >= 2 ? tau_critical(levels.alpha0, df) : nan;
  tests.f_critical = df > levels.q ? f_critical(levels.alpha_q, levels.q, df) : nan;
  for (const ReadingLayout& layout : reading_layout(deck.network, result.observations))
    tests.readings.push_back(test_one(deck, result, cofactors, levels, layout));
  const double variance = result.a_priori_variance;
  const double posterior = result.variance_of_unit_weight.value_or(nan);
  for (std::size_t i = 0; i < result.observations.size(); ++i) {
    const Observation& o = result.observations[i];
    if (o.kind != ObservationKind::InertialDifference) continue;
    const ObservationResult& r = result.residuals[i];
    DifferenceTest t;
    t.observation = i;
    const Leg& leg = deck.network.legs[o.leg];
    t.leg_number = leg.number;
    t.from_ssn = leg.readings[o.from].ssn;
    t.to_ssn = leg.readings[o.to].ssn;
    t.component = o.component;
    const double sd_metres = std::sqrt(variance / result.weights[i]) * o.metres_per_unit;
    if (r.residual_sd > 0.0 && r.redundancy > kUntestable) {
      t.w = -r.residual / r.residual_sd;
      t.tau = t.w * std::sqrt(variance / posterior);
      t.w_rejected = std::abs(t.w) > levels.critical_w;
      t.tau_rejected = std::abs(t.tau) > tests.tau_critical;
      t.mdb = sd_metres * std::sqrt(levels.lambda0 / r.redundancy);
    } else {
      t.w = t.tau = nan;
      t.mdb = std::numeric_limits<double>::infinity();
    }
    tests.differences.push_back(t);
  }
  return tests;
}

DetectionLevel detection_level(const Options& options, int tested) {
  DetectionLevel level;
  level.mode = options.snoop_level;
  level.tested = tested;
  level.per_reading = b_method(options.alpha0, options.beta0, 3);
  level.in_force = level.per_reading;
  if (options.snoop_level == SnoopLevel::Family && tested > 0) {
    level.alpha_family = options.alpha_family;
    level.in_force =
        b_method_at_level_q(sidak_level(options.alpha_family, tested), options.beta0, 3);
  } else {
    level.alpha_family = family_level(level.per_reading.alpha_q, tested);
  }
  return level;
}

void apply_levels(ReadingTests& tests, const BMethodLevels& levels, int degrees_of_freedom) {
  const double grow = std::sqrt(levels.lambda0 / tests.levels.lambda0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const int df = degrees_of_freedom;
  tests.levels = levels;
  tests.tau_critical = df >= 2 ? tau_critical(levels.alpha0, df) : nan;
  tests.f_critical = df > levels.q ? f_critical(levels.alpha_q, levels.q, df) : nan;
  for (ReadingTest& t : tests.readings) {
    if (!t.testable) continue;
    t.rejected = t.statistic > levels.critical_q;
    t.mdb *= grow;
    t.mdb_vector *= grow;
    t.mdb_extent *= grow;
    // lambda_x = nabla'(C'PC)nabla / sigma0^2 - lambda0 is quadratic in the MDB's length.
    t.bias_to_noise *= grow;
  }
  for (DifferenceTest& d : tests.differences) {
    if (!std::isfinite(d.w)) continue;
    d.w_rejected = std::abs(d.w) > levels.critical_w;
    d.tau_rejected = std::abs(d.tau) > tests.tau_critical;
    d.mdb *= grow;
  }
}

std::vector<double> simulated_largest_statistics(const Deck& deck, const AdjustmentResult& result,
                                                 const Cofactors& cofactors,
                                                 const ReadingTests& tests, int simulations,
                                                 std::uint64_t seed) {
  const auto n_obs = static_cast<Eigen::Index>(result.observations.size());
  const auto n = static_cast<Eigen::Index>(result.unknown_count());
  const double sigma0 = std::sqrt(result.a_priori_variance);
  const std::vector<LinearisedRow> rows = system_at_solution(result).rows;
  // Each testable reading's test as a function of e^ on its rows: T = g' M^-1 g / sigma0^2 with
  // g = (PC)' e^ (test_reading()).
  struct Tested {
    std::vector<std::size_t> rows;
    Eigen::MatrixXd pc;
    Eigen::Matrix3d m_inverse;
  };
  std::vector<Tested> tested;
  for (const ReadingTest& t : tests.readings) {
    if (!t.testable) continue;
    ReadingRows reading_rows_of{t.observations, {}};
    // The signs: +1 in the difference ending at the reading, -1 in the one from it.
    for (std::size_t r = 0; r < t.observations.size(); ++r) {
      const Observation& o = result.observations[t.observations[r]];
      reading_rows_of.signs.push_back(o.to == t.ref.reading ? 1.0 : -1.0);
    }
    Tested x;
    x.rows = t.observations;
    const Eigen::MatrixXd c = blunder_design(deck, result.observations, t.ref, reading_rows_of);
    Eigen::VectorXd p(static_cast<Eigen::Index>(x.rows.size()));
    for (std::size_t r = 0; r < x.rows.size(); ++r)
      p[static_cast<Eigen::Index>(r)] = result.weights[x.rows[r]];
    x.pc = p.asDiagonal() * c;
    x.m_inverse = t.information.inverse();
    tested.push_back(std::move(x));
  }
  // Boost's normal distribution is a ziggurat: several times faster than the standard
  // library's polar method, and the simulation draws one number per observation and deck.
  std::mt19937_64 engine(seed);
  boost::random::normal_distribution<double> normal(0.0, 1.0);
  std::vector<double> largest;
  largest.reserve(static_cast<std::size_t>(std::max(0, simulations)));
  // In blocks of columns: one solve with the factor for many simulated decks.
  constexpr int kBlock = 64;
  for (int done = 0; done < simulations; done += kBlock) {
    const int block = std::min(kBlock, simulations - done);
    Eigen::MatrixXd e(n_obs, block);
    for (Eigen::Index j = 0; j < block; ++j)
      for (Eigen::Index i = 0; i < n_obs; ++i)
        e(i, j) = normal(engine) * sigma0 / std::sqrt(result.weights[static_cast<std::size_t>(i)]);
    Eigen::MatrixXd g = Eigen::MatrixXd::Zero(n, block);
    for (Eigen::Index i = 0; i < n_obs; ++i) {
      const LinearisedRow& row = rows[static_cast<std::size_t>(i)];
      const double w = result.weights[static_cast<std::size_t>(i)];
      for (int a = 0; a < row.size; ++a) g.row(row.unknowns[a]) += (w * row.partials[a]) * e.row(i);
    }
    const Eigen::MatrixXd x = cofactors.solve_columns(g);
    for (Eigen::Index i = 0; i < n_obs; ++i) {
      const LinearisedRow& row = rows[static_cast<std::size_t>(i)];
      for (int a = 0; a < row.size; ++a) e.row(i) -= row.partials[a] * x.row(row.unknowns[a]);
    }
    for (Eigen::Index j = 0; j < block; ++j) {
      double most = 0.0;
      for (const Tested& t : tested) {
        Eigen::Vector3d gradient = Eigen::Vector3d::Zero();
        for (std::size_t r = 0; r < t.rows.size(); ++r)
          gradient += t.pc.row(static_cast<Eigen::Index>(r)).transpose() *
                      e(static_cast<Eigen::Index>(t.rows[r]), j);
        most = std::max(most, gradient.dot(t.m_inverse * gradient) / result.a_priori_variance);
      }
      largest.push_back(most);
    }
  }
  std::sort(largest.begin(), largest.end());
  return largest;
}

DetectionLevel detection_level(const Deck& deck, const AdjustmentResult& result,
                               const Cofactors& cofactors, const ReadingTests& tests) {
  const Options& options = deck.options;
  const int testable = tests.testable_count();
  if (options.snoop_level != SnoopLevel::Simulated || testable == 0)
    return detection_level(options, testable);
  DetectionLevel level = detection_level(options, testable);
  level.mode = SnoopLevel::Simulated;
  level.alpha_family = options.alpha_family;
  level.simulations = options.simulations;
  // A fixed stream: the same deck gives the same critical value, and so the same listing.
  constexpr std::uint64_t kSeed = 19820601;
  level.simulated_largest =
      simulated_largest_statistics(deck, result, cofactors, tests, options.simulations, kSeed);
  // The empirical (1 - ALPHAF) quantile: the smallest value that at most ALPHAF of the
  // simulated decks exceed.
  const auto s = level.simulated_largest.size();
  const auto at = std::min(s - 1, static_cast<std::size_t>(std::ceil((1.0 - options.alpha_family) *
                                                                     static_cast<double>(s))) -
                                      1);
  const double critical = level.simulated_largest[at];
  const double alpha_q = chi_square_p_value(3, critical);
  level.in_force = b_method_at_level_q(alpha_q, options.beta0, 3);
  level.in_force.critical_q = critical;  // the quantile itself, not its round trip
  return level;
}

ReadingTests test_readings(const Deck& deck, const AdjustmentResult& result,
                           const Cofactors& cofactors) {
  return test_readings_at_deck_level(deck, result, cofactors).tests;
}

LevelledReadingTests test_readings_at_deck_level(const Deck& deck, const AdjustmentResult& result,
                                                 const Cofactors& cofactors) {
  LevelledReadingTests out;
  out.tests =
      test_readings(deck, result, cofactors, b_method(deck.options.alpha0, deck.options.beta0, 3));
  out.level = detection_level(deck, result, cofactors, out.tests);
  if (out.level.in_force.alpha_q != out.tests.levels.alpha_q)
    apply_levels(out.tests, out.level.in_force, result.degrees_of_freedom);
  return out;
}

ReadingTests test_readings(const Deck& deck, const AdjustmentResult& result,
                           const BMethodLevels& levels) {
  return test_readings(deck, result, reading_cofactors(result), levels);
}

Eigen::VectorXd blunder_normal_column(const Deck& deck, const AdjustmentResult& result,
                                      const ReadingTest& test, const Eigen::Vector3d& nabla) {
  const Reading& reading = deck.network.legs[test.ref.leg].readings[test.ref.reading];
  const Eigen::Vector3d metres = reading_metres_per_unit(deck, reading);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(result.unknown_count());
  for (std::size_t i : test.observations) {
    const Observation& o = result.observations[i];
    const int k = static_cast<int>(o.component);
    // The difference ending at the reading has it as `to`: +nabla; the next one: -nabla.
    const bool ends_here = o.to == test.ref.reading;
    const double c = (ends_here ? 1.0 : -1.0) * nabla[k] / metres[k];
    const LinearisedRow row = linearise(o, result.values);
    for (int a = 0; a < row.size; ++a)
      b[row.unknowns[a]] += row.partials[a] * result.weights[i] * c;
  }
  return b;
}

bool external_is_exact(ExternalMethod method, int testable) {
  switch (method) {
    case ExternalMethod::Exact:
      return true;
    case ExternalMethod::Bound:
      return false;
    case ExternalMethod::Auto:
      break;
  }
  return testable <= kExactExternalReadings;
}

namespace {

/// The lines of section 9 with the geodesic of their adjusted ends; a line whose ends coincide
/// has no length to shift relative to and is left out, as section 9 leaves it out of the minima.
struct MeasuredLines {
  std::vector<Line> lines;
  std::vector<std::optional<LineGeodesic>> geodesics;
};

MeasuredLines measured_lines(const Deck& deck, const AdjustmentResult& result) {
  MeasuredLines out;
  out.lines = directly_connected_lines(deck.network);
  for (const Line& line : out.lines) {
    const GeodeticPoint from{result.station_value(line.from, Component::Latitude),
                             result.station_value(line.from, Component::Longitude)};
    const GeodeticPoint to{result.station_value(line.to, Component::Latitude),
                           result.station_value(line.to, Component::Longitude)};
    try {
      out.geodesics.push_back(line_geodesic(deck.ellipsoid, from, to));
    } catch (const CoincidentLineEnds&) {
      out.geodesics.push_back(std::nullopt);
    }
  }
  return out;
}

std::vector<double> station_unknown_metres(const Deck& deck, const AdjustmentResult& result) {
  std::vector<double> metres(static_cast<std::size_t>(result.unknowns.station_unknowns()));
  for (int k = 0; k < result.unknowns.station_unknowns(); ++k)
    metres[static_cast<std::size_t>(k)] = station_metres(deck, result, k);
  return metres;
}

/// Keeps in `ext` the largest of `value` over the station unknowns k (metres).
void keep_largest_coordinate(ExternalReliability& ext, const Deck& deck,
                             const AdjustmentResult& result, int k, double value) {
  if (value <= ext.coordinate) return;
  ext.coordinate = value;
  ext.station = result.unknowns[k].station;
  ext.station_ssn = deck.network.stations[ext.station].ssn;
  ext.component = result.unknowns[k].component;
}

/// Keeps in `ext` the largest of `ratio` over the lines l.
void keep_largest_ratio(ExternalReliability& ext, const Deck& deck, const Line& line, std::size_t l,
                        double ratio) {
  if (ext.line && ratio <= ext.length_ratio) return;
  ext.length_ratio = ratio;
  ext.line = l;
  ext.line_from_ssn = deck.network.stations[line.from].ssn;
  ext.line_to_ssn = deck.network.stations[line.to].ssn;
}

/// dx = Q A'P C nabla for each testable reading: every coordinate can move, so each needs a
/// whole solve. They are made for blocks of readings at once, in one supernodal solve each.
std::vector<ExternalReliability> exact_effects(const Deck& deck, const AdjustmentResult& result,
                                               const Cofactors& cofactors,
                                               const ReadingTests& tests) {
  const MeasuredLines measured = measured_lines(deck, result);
  const std::vector<double> metres = station_unknown_metres(deck, result);
  const auto effect = [&](ExternalReliability& ext, const auto& dx) {
    for (int k = 0; k < result.unknowns.station_unknowns(); ++k)
      keep_largest_coordinate(ext, deck, result, k,
                              std::abs(dx[k]) * metres[static_cast<std::size_t>(k)]);
    for (std::size_t l = 0; l < measured.lines.size(); ++l) {
      const auto& geodesic = measured.geodesics[l];
      if (!geodesic) continue;
      const int a = result.unknowns.station(measured.lines[l].from, Component::Latitude);
      const int b = result.unknowns.station(measured.lines[l].to, Component::Latitude);
      const Eigen::Vector4d d{dx[a], dx[a + 1], dx[b], dx[b + 1]};
      keep_largest_ratio(ext, deck, measured.lines[l], l,
                         std::abs(geodesic->gradient.dot(d)) / geodesic->length);
    }
  };
  std::vector<ExternalReliability> out(tests.readings.size());
  std::vector<std::size_t> testable;
  for (std::size_t t = 0; t < tests.readings.size(); ++t)
    if (tests.readings[t].testable) testable.push_back(t);
  constexpr std::size_t kBlock = 32;
  for (std::size_t first = 0; first < testable.size(); first += kBlock) {
    const std::size_t count = std::min(kBlock, testable.size() - first);
    Eigen::MatrixXd b(result.unknown_count(), static_cast<Eigen::Index>(count));
    for (std::size_t c = 0; c < count; ++c) {
      const ReadingTest& test = tests.readings[testable[first + c]];
      b.col(static_cast<Eigen::Index>(c)) =
          blunder_normal_column(deck, result, test, test.mdb_vector);
    }
    const Eigen::MatrixXd dx = cofactors.solve_columns(b);
    for (std::size_t c = 0; c < count; ++c)
      effect(out[testable[first + c]], dx.col(static_cast<Eigen::Index>(c)));
  }
  return out;
}

/// The largest a-priori standard deviations of a station coordinate and of a length over its
/// length, from the adjustment's own cofactors: section 9 put its lines' pairs of stations on
/// their factor's pattern, and Cofactors::block() solves for a column off it should one be.
ExternalReliability largest_standard_deviations(const Deck& deck, const AdjustmentResult& result) {
  const double variance = result.a_priori_variance;
  ExternalReliability out;
  const Eigen::VectorXd q = result.cofactors.diagonal();
  for (int k = 0; k < result.unknowns.station_unknowns(); ++k)
    keep_largest_coordinate(
        out, deck, result, k,
        std::sqrt(variance * std::max(0.0, q[k])) * station_metres(deck, result, k));
  const MeasuredLines measured = measured_lines(deck, result);
  for (std::size_t l = 0; l < measured.lines.size(); ++l) {
    const auto& geodesic = measured.geodesics[l];
    if (!geodesic) continue;
    const int a = result.unknowns.station(measured.lines[l].from, Component::Latitude);
    const int b = result.unknowns.station(measured.lines[l].to, Component::Latitude);
    const std::array<int, 4> u{a, a + 1, b, b + 1};
    const Eigen::Matrix4d block = result.cofactors.block(u);
    const double g_q_g = (geodesic->gradient * block).dot(geodesic->gradient);
    const double sd = std::sqrt(variance * std::max(0.0, g_q_g));
    keep_largest_ratio(out, deck, measured.lines[l], l, sd / geodesic->length);
  }
  return out;
}

}  // namespace

ExternalReliabilities external_reliability(const Deck& deck, const AdjustmentResult& result,
                                           const Cofactors& cofactors, const ReadingTests& tests,
                                           ExternalMethod method) {
  ExternalReliabilities out;
  out.method = method;
  out.testable = tests.testable_count();
  out.exact = external_is_exact(method, out.testable);
  if (out.exact) {
    out.readings = exact_effects(deck, result, cofactors, tests);
    return out;
  }
  out.scale = largest_standard_deviations(deck, result);
  out.readings.resize(tests.readings.size());
  for (std::size_t t = 0; t < tests.readings.size(); ++t) {
    const ReadingTest& test = tests.readings[t];
    if (!test.testable) continue;
    ExternalReliability& ext = out.readings[t];
    ext = out.scale;
    ext.coordinate *= test.bias_to_noise;
    ext.length_ratio *= test.bias_to_noise;
  }
  return out;
}

}  // namespace inertc
