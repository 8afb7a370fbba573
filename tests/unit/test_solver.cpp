#include <Eigen/Dense>
#include <catch2/catch.hpp>
#include <random>

#include "inertc/solver.hpp"

using namespace inertc;

namespace {

// A random sparse SPD matrix: B'B + I with B sparse, returned dense.
Eigen::MatrixXd random_spd(int n, double density, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  std::bernoulli_distribution present(density);
  Eigen::MatrixXd b = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      if (i == j || present(rng)) b(i, j) = value(rng);
  return b.transpose() * b + 0.1 * Eigen::MatrixXd::Identity(n, n);
}

Eigen::SparseMatrix<double> upper_of(const Eigen::MatrixXd& dense) {
  std::vector<Eigen::Triplet<double>> entries;
  for (int j = 0; j < dense.cols(); ++j)
    for (int i = 0; i <= j; ++i)
      if (dense(i, j) != 0.0) entries.emplace_back(i, j, dense(i, j));
  Eigen::SparseMatrix<double> m(dense.rows(), dense.cols());
  m.setFromTriplets(entries.begin(), entries.end());
  m.makeCompressed();
  return m;
}

}  // namespace

TEST_CASE("selected inverse matches the dense inverse on the factor's pattern", "[solver]") {
  for (unsigned seed : {1u, 2u, 3u}) {
    for (bool natural : {false, true}) {
      const int n = 40;
      const Eigen::MatrixXd a = random_spd(n, 0.04, seed);
      const Eigen::MatrixXd inverse = a.inverse();
      CholeskySolver solver;
      const Eigen::SparseMatrix<double> upper = upper_of(a);
      solver.analyse(
          upper, natural ? natural_ordering().permute({n, {}, {}}) : std::optional<Permutation>{});
      REQUIRE(solver.factorise(upper));
      const SelectedInverse z = solver.selected_inverse();
      const Eigen::VectorXd diagonal = z.diagonal();
      int checked = 0;
      for (int i = 0; i < n; ++i) {
        CHECK(diagonal[i] == Approx(inverse(i, i)).epsilon(1e-10));
        for (int j = 0; j < n; ++j) {
          // Every entry of N lies on the factor's pattern, so its inverse entry is available.
          if (a(i, j) != 0.0) REQUIRE(z.entry(i, j).has_value());
          if (const auto e = z.entry(i, j)) {
            CHECK(*e == Approx(inverse(i, j)).margin(1e-10 * inverse.cwiseAbs().maxCoeff()));
            ++checked;
          }
        }
      }
      CHECK(checked > 3 * n);
      // The solution too.
      const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, -1.0, 2.0);
      CHECK((solver.solve(b) - inverse * b).norm() < 1e-10 * (inverse * b).norm());
    }
  }
}

TEST_CASE("pivot ratios are the reduced pivots of a dense LDL' in the same order", "[solver]") {
  const int n = 30;
  const Eigen::MatrixXd a = random_spd(n, 0.08, 7);
  CholeskySolver solver;
  const Eigen::SparseMatrix<double> upper = upper_of(a);
  solver.analyse(upper, std::nullopt);
  REQUIRE(solver.factorise(upper));
  const Permutation perm = solver.permutation();
  Eigen::MatrixXd permuted(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) permuted(i, j) = a(perm[i], perm[j]);
  // Dense LDL' by hand (no pivoting): D_k is the reduced pivot of column k.
  Eigen::MatrixXd w = permuted;
  const Eigen::VectorXd ratios = solver.pivot_ratios();
  for (int k = 0; k < n; ++k) {
    const double d = w(k, k);
    CHECK(ratios[perm[k]] == Approx(d / a(perm[k], perm[k])).epsilon(1e-10));
    for (int i = k + 1; i < n; ++i)
      for (int j = k + 1; j < n; ++j) w(i, j) -= w(i, k) * w(k, j) / d;
  }
}

TEST_CASE("a singular matrix is reported as not positive definite", "[solver]") {
  // x0 and x1 enter only as their sum: a rank-deficient block, plus a regular unknown.
  Eigen::MatrixXd a(3, 3);
  a << 1, 1, 0, 1, 1, 0, 0, 0, 2;
  CholeskySolver solver;
  const Eigen::SparseMatrix<double> upper = upper_of(a);
  solver.analyse(upper, natural_ordering().permute({3, {}, {}}));
  CHECK_FALSE(solver.factorise(upper));
  REQUIRE(solver.failed_unknown().has_value());
  CHECK(*solver.failed_unknown() == 1);

  Eigen::MatrixXd negative(2, 2);
  negative << 1, 2, 2, 1;
  CholeskySolver second;
  second.analyse(upper_of(negative), std::nullopt);
  CHECK_FALSE(second.factorise(upper_of(negative)));
  CHECK(second.failed_unknown().has_value());
}

TEST_CASE("the symbolic analysis is reused for a second factorisation", "[solver]") {
  const int n = 25;
  const Eigen::MatrixXd a = random_spd(n, 0.1, 11);
  const Eigen::MatrixXd a2 = a + 3.0 * Eigen::MatrixXd::Identity(n, n);  // same pattern
  CholeskySolver solver;
  solver.analyse(upper_of(a), std::nullopt);
  const Eigen::VectorXd b = Eigen::VectorXd::Ones(n);
  REQUIRE(solver.factorise(upper_of(a)));
  CHECK((solver.solve(b) - a.ldlt().solve(b)).norm() < 1e-10);
  REQUIRE(solver.factorise(upper_of(a2)));
  CHECK((solver.solve(b) - a2.ldlt().solve(b)).norm() < 1e-10);
  CHECK(solver.analyses() == 1);
  CHECK(solver.factorisations() == 2);
}
