// The accuracy analysis of an adjustment: line covariances from the selected inverse checked
// against a dense inverse of the normal matrix and a finite-difference Jacobian, the shifts of
// noise-free and noisy simulations, and the correlations of the system parameters.
#include <Eigen/Dense>
#include <GeographicLib/Geodesic.hpp>
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <vector>

#include "inertc/adjustment/accuracy.hpp"
#include "inertc/adjustment/adjustment.hpp"
#include "inertc/adjustment/correlations.hpp"
#include "inertc/simulator/simulator.hpp"
#include "inertc/solve/cofactors.hpp"

using namespace inertc;

namespace {

// The free Arizona deck adjusted with the scheme its truth was drawn with.
Simulation simulated_arizona(std::uint64_t seed, double noise = 0.1, bool disturb = true) {
  SimulationOptions o;
  o.seed = seed;
  o.noise = noise;
  o.disturb_control = disturb;
  o.deck_scheme = o.truth_scheme_text;
  return simulate(o);
}

// Q = (A'PA)^-1 formed densely from the adjustment's final linearisation: a second method that
// shares nothing with the factor, the selected inverse or the column solves.
Eigen::MatrixXd dense_cofactors(const AdjustmentResult& result) {
  const int u = result.unknown_count();
  Eigen::MatrixXd n = Eigen::MatrixXd::Zero(u, u);
  for (const Observation& o : result.observations) {
    const LinearisedRow row = linearise(o, result.values);
    const double p = weight(o, result.a_priori_variance);
    for (int a = 0; a < row.size; ++a)
      for (int b = 0; b < row.size; ++b)
        n(row.unknowns[a], row.unknowns[b]) += p * row.partials[a] * row.partials[b];
  }
  // Equilibrate before inverting: N mixes radians, metres and drift rates over 30 decades.
  const Eigen::VectorXd d = n.diagonal().cwiseSqrt().cwiseInverse();
  const Eigen::MatrixXd scaled = d.asDiagonal() * n * d.asDiagonal();
  const Eigen::MatrixXd inverse = scaled.ldlt().solve(Eigen::MatrixXd::Identity(u, u));
  return d.asDiagonal() * inverse * d.asDiagonal();
}

// ds/d(phi1, lambda1, phi2, lambda2) by central differences of GeographicLib's inverse.
Eigen::RowVector4d numerical_gradient(const Ellipsoid& e, Eigen::Vector4d x) {
  const GeographicLib::Geodesic geodesic(e.a(), e.flattening());
  const auto length = [&](const Eigen::Vector4d& p) {
    constexpr double deg = 180.0 / std::numbers::pi;
    double s = 0.0;
    geodesic.Inverse(p[0] * deg, p[1] * deg, p[2] * deg, p[3] * deg, s);
    return s;
  };
  Eigen::RowVector4d g;
  const double h = 1e-7;  // radians: 0.6 m, where the length is still linear to 1e-9
  for (int k = 0; k < 4; ++k) {
    Eigen::Vector4d up = x, down = x;
    up[k] += h;
    down[k] -= h;
    g[k] = (length(up) - length(down)) / (2 * h);
  }
  return g;
}

double rms_normalised_shift(std::uint64_t first_seed, int seeds) {
  double sum = 0.0;
  int count = 0;
  for (std::uint64_t seed = first_seed; seed < first_seed + seeds; ++seed) {
    const Simulation sim = simulated_arizona(seed);
    const AdjustmentResult result = adjust(sim.deck);
    for (const LineResult& line : analyse_accuracy(sim.deck, result).lines) {
      const double z = line.accuracy.shift / line.accuracy.sd;
      sum += z * z;
      ++count;
    }
  }
  return std::sqrt(sum / count);
}

}  // namespace

TEST_CASE("Sigma of a line agrees with a dense inverse and a numerical Jacobian", "[accwire]") {
  const Simulation sim = simulated_arizona(7);
  const AdjustmentResult result = adjust(sim.deck);
  REQUIRE(result.converged);
  const Eigen::MatrixXd q = dense_cofactors(result);
  const AccuracyAnalysis analysis = analyse_accuracy(sim.deck, result);
  REQUIRE(analysis.lines.size() > 5);
  CHECK(analysis.columns_solved == 0);  // consecutive stations share rows: on the pattern
  for (const std::size_t k : {std::size_t{0}, analysis.lines.size() / 2}) {
    const LineResult& line = analysis.lines[k];
    const int u[4] = {result.unknowns.station(line.line.from, Component::Latitude),
                      result.unknowns.station(line.line.from, Component::Longitude),
                      result.unknowns.station(line.line.to, Component::Latitude),
                      result.unknowns.station(line.line.to, Component::Longitude)};
    Eigen::Matrix4d sigma;
    Eigen::Vector4d x;
    for (int a = 0; a < 4; ++a) {
      x[a] = result.values[u[a]];
      for (int b = 0; b < 4; ++b) sigma(a, b) = result.a_priori_variance * q(u[a], u[b]);
    }
    const Eigen::RowVector4d g = numerical_gradient(sim.deck.ellipsoid, x);
    const double sd = std::sqrt((g * sigma * g.transpose())(0, 0));
    CHECK(line.accuracy.sd == Approx(sd).epsilon(1e-6));
    CHECK(line.accuracy.sd > 0.001);  // a real propagated value, not the held stations' 1 mm
    const double factor = std::sqrt(*result.variance_of_unit_weight / result.a_priori_variance);
    CHECK(line.accuracy.three_sigma == Approx(3 * sd * factor).epsilon(1e-6));
  }
}

TEST_CASE("Off-pattern cofactors come from column solves and match the dense inverse",
          "[accwire]") {
  const Simulation sim = simulated_arizona(3);
  const AdjustmentResult result = adjust(sim.deck);
  const Eigen::MatrixXd q = dense_cofactors(result);
  // Every station's latitude and the last parameter: far apart stations are not coupled.
  std::vector<int> unknowns;
  for (std::size_t s = 0; s < sim.deck.network.stations.size(); ++s)
    unknowns.push_back(result.unknowns.station(s, Component::Latitude));
  unknowns.push_back(result.unknown_count() - 1);
  int solved = 0;
  const Eigen::MatrixXd block = result.cofactors.block(unknowns, &solved);
  CHECK(solved > 0);
  for (std::size_t a = 0; a < unknowns.size(); ++a)
    for (std::size_t b = 0; b < unknowns.size(); ++b) {
      const double expected = q(unknowns[a], unknowns[b]);
      const double scale = std::sqrt(q(unknowns[a], unknowns[a]) * q(unknowns[b], unknowns[b]));
      CHECK(std::abs(block(a, b) - expected) <= 1e-9 * scale);
    }
}

TEST_CASE("Noise-free simulation: every length shift is below 1 mm", "[accwire]") {
  const Simulation sim = simulated_arizona(11, 0.0, false);
  const AdjustmentResult result = adjust(sim.deck);
  REQUIRE(result.converged);
  const AccuracyAnalysis analysis = analyse_accuracy(sim.deck, result);
  REQUIRE(analysis.lines.size() > 5);
  for (const LineResult& line : analysis.lines) CHECK(std::abs(line.accuracy.shift) < 0.001);
}

TEST_CASE("Noisy simulations: shift over sigma has unit RMS over 20 seeds", "[accwire]") {
  const double rms = rms_normalised_shift(100, 20);
  INFO("RMS of shift / sigma_s: " << rms);
  CHECK(rms > 0.8);
  CHECK(rms < 1.25);
}

TEST_CASE("Summary: the minima are the smallest ratios and name their lines", "[accwire]") {
  const Simulation sim = simulated_arizona(5);
  const AccuracyAnalysis analysis = analyse_accuracy(sim.deck, adjust(sim.deck));
  REQUIRE(analysis.summary);
  double smallest = INFINITY;
  for (const LineResult& line : analysis.lines)
    smallest = std::min(smallest, line.accuracy.length / line.accuracy.sd);
  const MinimumAccuracy& m = analysis.summary->propagated;
  CHECK(m.accuracy.denominator == Approx(smallest).epsilon(1e-12));
  CHECK(m.fgcc == FgccClass::of(m.accuracy));
}

TEST_CASE("Correlations: symmetric, unit diagonal, equal to a dense computation", "[accwire]") {
  const Simulation sim = simulated_arizona(9);
  const AdjustmentResult result = adjust(sim.deck);
  const Eigen::MatrixXd q = dense_cofactors(result);
  const int first = result.unknowns.station_unknowns();
  const int count = result.unknowns.parameter_unknowns();
  REQUIRE(count > 0);
  const auto check_block = [&](const CorrelationBlock& block) {
    const auto n = static_cast<Eigen::Index>(block.unknowns.size());
    REQUIRE(block.matrix.rows() == n);
    for (Eigen::Index a = 0; a < n; ++a) {
      CHECK(block.matrix(a, a) == 1.0);
      for (Eigen::Index b = 0; b < n; ++b) {
        const int i = block.unknowns[a], j = block.unknowns[b];
        CHECK(block.matrix(a, b) == block.matrix(b, a));
        CHECK(std::abs(block.matrix(a, b) - q(i, j) / std::sqrt(q(i, i) * q(j, j))) < 1e-9);
      }
    }
  };
  SECTION("the full matrix") {
    const ParameterCorrelations full = parameter_correlations(sim.deck, result, count);
    REQUIRE(full.full);
    REQUIRE(full.blocks.size() == 1);
    REQUIRE(full.blocks[0].unknowns.front() == first);
    REQUIRE(static_cast<int>(full.blocks[0].unknowns.size()) == count);
    check_block(full.blocks[0]);
  }
  SECTION("per parameter set") {
    const ParameterCorrelations sets = parameter_correlations(sim.deck, result, count - 1);
    REQUIRE_FALSE(sets.full);
    REQUIRE(!sets.blocks.empty());
    std::size_t legs = 0;
    for (const CorrelationBlock& block : sets.blocks) {
      check_block(block);
      legs += block.legs.size();
    }
    CHECK(legs == sim.deck.network.legs.size());
  }
}
