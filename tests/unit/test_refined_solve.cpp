// The Gauss-Newton iterations after the first solved by conjugate gradients with an earlier
// factor (refined_solve.hpp) against a second method: the dense solve of the same system, and
// the same adjustment with every iteration factorised.
#include <Eigen/Dense>
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "inertc/adjustment/adjustment.hpp"
#include "inertc/solve/refined_solve.hpp"
#include "inertc/solve/solver.hpp"
#include "support/truth_decks.hpp"

using namespace inertc;

namespace {

// A sparse SPD matrix of a path of 3 x 3 blocks with entries of very different sizes (as
// radians, metres and drift rates mix in N), perturbed by `perturbation` relative.
Eigen::MatrixXd path_matrix(int blocks, double perturbation, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  const int n = 3 * blocks;
  Eigen::MatrixXd b = Eigen::MatrixXd::Zero(2 * n, n);
  for (int k = 0; k + 1 < blocks; ++k)
    for (int r = 0; r < 6; ++r)
      for (int c = 0; c < 6; ++c) b(6 * k + r, 3 * k + c) = value(rng);
  Eigen::MatrixXd a = b.transpose() * b + 0.05 * Eigen::MatrixXd::Identity(n, n);
  Eigen::MatrixXd change = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      if (a(i, j) != 0.0) change(i, j) = change(j, i) = perturbation * value(rng) * a(i, j);
  a += change;
  Eigen::VectorXd units(n);
  for (int i = 0; i < n; ++i) units[i] = std::pow(10.0, 3 * (i % 3) - 3);  // 1e-3, 1, 1e3
  return units.asDiagonal() * a * units.asDiagonal();
}

Eigen::SparseMatrix<double> scaled_upper(const Eigen::MatrixXd& a, const Eigen::VectorXd& d) {
  const Eigen::MatrixXd s = d.asDiagonal() * a * d.asDiagonal();
  std::vector<Eigen::Triplet<double>> entries;
  for (int j = 0; j < s.cols(); ++j)
    for (int i = 0; i <= j; ++i)
      if (s(i, j) != 0.0) entries.emplace_back(i, j, s(i, j));
  Eigen::SparseMatrix<double> out(s.rows(), s.cols());
  out.setFromTriplets(entries.begin(), entries.end());
  out.makeCompressed();
  return out;
}

Eigen::VectorXd unit_diagonal_scale(const Eigen::MatrixXd& a) {
  return a.diagonal().cwiseSqrt().cwiseInverse();
}

}  // namespace

TEST_CASE("refined_solve solves a nearby system to the dense solve's rounding, or gives up",
          "[refined_solve]") {
  const Eigen::MatrixXd n0 = path_matrix(40, 0.0, 3);
  const Eigen::VectorXd d0 = unit_diagonal_scale(n0);
  const Eigen::SparseMatrix<double> s0 = scaled_upper(n0, d0);
  CholeskySolver factored;
  factored.analyse(s0, std::nullopt);
  REQUIRE(factored.factorise(s0));
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  Eigen::VectorXd rhs(n0.rows());
  for (auto& r : rhs) r = value(rng);

  // N1 differs from N0 by 1e-4 relative in each entry, and so does its scaling.
  const Eigen::MatrixXd n1 = path_matrix(40, 1e-4, 3);
  const Eigen::VectorXd d1 = unit_diagonal_scale(n1);
  const Eigen::VectorXd exact = n1.ldlt().solve(rhs);
  const auto refined = refined_solve(scaled_upper(n1, d1), d1.cwiseProduct(rhs), factored, d1, d0);
  REQUIRE(refined);
  CHECK(refined->steps >= 2);
  CHECK(refined->steps <= 6);
  CHECK(refined->relative_residual <= 1e-14);
  const Eigen::VectorXd x = d1.cwiseProduct(refined->solution);
  // Compared unknown by unknown in units of its own size: the units differ by 1e6.
  for (Eigen::Index i = 0; i < x.size(); ++i)
    CHECK(std::abs(x[i] - exact[i]) <=
          1e-9 * exact.cwiseProduct(d1.cwiseInverse()).cwiseAbs().maxCoeff() * d1[i]);

  // The same matrix as the factor's: one step.
  const auto same_matrix = refined_solve(s0, d0.cwiseProduct(rhs), factored, d0, d0);
  REQUIRE(same_matrix);
  CHECK(same_matrix->steps <= 1);

  // A matrix far from the factor's, given two steps: no answer, and the caller factorises.
  const Eigen::MatrixXd far = path_matrix(40, 0.5, 3);
  const Eigen::VectorXd d_far = unit_diagonal_scale(far);
  CHECK_FALSE(refined_solve(scaled_upper(far, d_far), d_far.cwiseProduct(rhs), factored, d_far, d0,
                            RefinedSolveLimits{1e-14, 2}));
}

namespace {

// The refined adjustment against the factorised one: each unknown to a millionth of its
// standard deviation, V'PV, the standard deviations, residuals and their standard deviations
// and redundancies to 1e-9 relative (or their rounding, below).
void check_same_adjustment(const Deck& deck, int refined_iterations_expected) {
  AdjustmentOptions factorised;
  factorised.refined_iterations = false;
  AdjustmentOptions refined;
  refined.refined_iterations = true;
  const AdjustmentResult a = adjust(deck, factorised);
  const AdjustmentResult b = adjust(deck, refined);
  REQUIRE(a.converged);
  REQUIRE(b.converged);
  REQUIRE(a.iterations.size() == b.iterations.size());
  int refined_count = 0;
  for (std::size_t i = 0; i < a.iterations.size(); ++i) {
    CHECK(a.iterations[i].conjugate_gradient_steps == 0);
    CHECK(a.iterations[i].factor_of_iteration == static_cast<int>(i) + 1);
    if (b.iterations[i].factor_of_iteration != b.iterations[i].number) {
      ++refined_count;
      CHECK(b.iterations[i].factor_of_iteration < b.iterations[i].number);
      CHECK(b.iterations[i].conjugate_gradient_steps > 0);
    }
  }
  CHECK(b.iterations.front().conjugate_gradient_steps == 0);
  CHECK(refined_count == refined_iterations_expected);
  CHECK(b.vtpv == Approx(a.vtpv).epsilon(1e-9));
  for (int k = 0; k < a.unknown_count(); ++k) {
    CHECK(std::abs(b.values[k] - a.values[k]) <= 1e-6 * a.standard_deviations[k]);
    CHECK(b.standard_deviations[k] == Approx(a.standard_deviations[k]).epsilon(1e-9));
  }
  REQUIRE(a.residuals.size() == b.residuals.size());
  for (std::size_t i = 0; i < a.residuals.size(); ++i) {
    const ObservationResult& u = a.residuals[i];
    const ObservationResult& v = b.residuals[i];
    INFO("observation " << i << ": residuals " << u.residual << ", " << v.residual << "; sd "
                        << u.residual_sd << ", " << v.residual_sd << "; redundancy "
                        << u.redundancy);
    // Besides 1e-9 relative, the rounding floors of a reading without redundancy (a held
    // coordinate's): L_a - L_b rounds at eps |L_b|, and sqrt(sigma0^2 (1/p - a Q a')) at
    // sqrt(eps) times the a-priori standard deviation.
    const double eps = std::numeric_limits<double>::epsilon();
    const double a_priori = std::sqrt(a.a_priori_variance / a.weights[i]);
    CHECK(std::abs(v.residual - u.residual) <=
          1e-9 * std::max(std::abs(u.residual), u.residual_sd) +
              4 * eps * std::abs(a.observations[i].observed));
    CHECK(std::abs(v.residual_sd - u.residual_sd) <=
          1e-9 * u.residual_sd + std::sqrt(eps) * a_priori);
    CHECK(std::abs(v.redundancy - u.redundancy) <= 1e-9);
  }
}

}  // namespace

TEST_CASE("Iterations solved with an earlier factor give the factorised iterations' adjustment",
          "[refined_solve]") {
  SECTION("a 24 x 24 grid, scheme AAA: iteration 2 refined") {
    check_same_adjustment(test::grid_deck(24, 1), 1);
  }
  SECTION("data/arizona.dat: every iteration after the first refined") {
    const Deck deck = test::arizona_deck();
    AdjustmentOptions factorised;
    factorised.refined_iterations = false;
    const int iterations = static_cast<int>(adjust(deck, factorised).iterations.size());
    REQUIRE(iterations >= 2);
    check_same_adjustment(deck, iterations - 1);
  }
}

TEST_CASE("By default only networks whose factorisation costs far more than a solve are refined",
          "[refined_solve]") {
  // data/arizona.dat: 32 operations per non-zero of its factor; the 24 x 24 grid: 512.
  for (const IterationRecord& r : adjust(test::arizona_deck()).iterations)
    CHECK(r.conjugate_gradient_steps == 0);
  const AdjustmentResult grid = adjust(test::grid_deck(24, 1));
  REQUIRE(grid.iterations.size() >= 2);
  CHECK(grid.iterations[0].conjugate_gradient_steps == 0);
  CHECK(grid.iterations[1].conjugate_gradient_steps > 0);
}
