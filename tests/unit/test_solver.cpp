#include <Eigen/Dense>
#include <catch2/catch.hpp>
#include <optional>
#include <random>
#include <utility>

#include "../src/solve/selected_inverse.hpp"  // the solve stage's own, tested here as a unit
#include "inertc/solve/solver.hpp"
#include "inertc/solve/supernodal_layout.hpp"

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
      solver.analyse(upper, natural ? natural_ordering().permute(UnknownGraph(n, {}))
                                    : std::optional<Permutation>{});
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
  solver.analyse(upper, natural_ordering().permute(UnknownGraph(3, {})));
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

namespace {

// The normal matrix of a 2-D grid of `side` x `side` nodes with `block` unknowns per node,
// coupled between neighbours and within a node: wide supernodes under nested dissection and
// AMD, many supernodes under the natural order. Returned dense (small enough for a dense
// inverse).
Eigen::MatrixXd grid_spd(int side, int block, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  const int n = side * side * block;
  Eigen::MatrixXd b = Eigen::MatrixXd::Zero(2 * n, n);
  int row = 0;
  const auto couple = [&](int p, int q) {
    for (int u = 0; u < block; ++u) {
      for (int v = 0; v < block; ++v) {
        b(row, p * block + v) += value(rng);
        b(row, q * block + v) += value(rng);
      }
      ++row;
      if (row == 2 * n) row = 0;
    }
  };
  for (int i = 0; i < side; ++i)
    for (int j = 0; j < side; ++j) {
      if (i + 1 < side) couple(i * side + j, (i + 1) * side + j);
      if (j + 1 < side) couple(i * side + j, i * side + j + 1);
    }
  return b.transpose() * b + 0.5 * Eigen::MatrixXd::Identity(n, n);
}

}  // namespace

TEST_CASE("supernodal selected inverse: every entry on the pattern equals the dense inverse's",
          "[solver]") {
  // 12 x 12 nodes of 3 unknowns: 432 unknowns, supernodes of several columns.
  const Eigen::MatrixXd a = grid_spd(12, 3, 5);
  const int n = static_cast<int>(a.rows());
  const Eigen::MatrixXd inverse = a.inverse();
  const double scale = inverse.cwiseAbs().maxCoeff();
  const Eigen::SparseMatrix<double> upper = upper_of(a);
  for (const Ordering& ordering :
       {cholmod_amd_ordering(), cholmod_metis_ordering(), natural_ordering()}) {
    INFO(ordering.name);
    CholeskySolver solver;
    solver.analyse(upper, ordering.permute(UnknownGraph(n, {})), ordering.cholmod);
    REQUIRE(solver.factorise(upper));
    const SelectedInverse z = solver.selected_inverse();
    double worst = 0.0;
    long checked = 0;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        if (a(i, j) != 0.0) REQUIRE(z.entry(i, j).has_value());
        if (const auto e = z.entry(i, j)) {
          worst = std::max(worst, std::abs(*e - inverse(i, j)));
          ++checked;
        }
      }
    CHECK(worst < 1e-10 * scale);
    CHECK(checked >= upper.nonZeros());
    // The batched column solve gives the entries off the pattern as well.
    const int js[] = {0, n / 2, n - 1};
    const Eigen::MatrixXd columns = z.columns(js);
    for (int c = 0; c < 3; ++c)
      CHECK((columns.col(c) - inverse.col(js[c])).cwiseAbs().maxCoeff() < 1e-10 * scale);
  }
}

TEST_CASE("selected inverse: entries between unconnected unknowns are exactly zero", "[solver]") {
  // Two independent blocks, interleaved: unknowns 0, 2, 4, ... and 1, 3, 5, ...
  const Eigen::MatrixXd one = random_spd(20, 0.2, 3);
  const Eigen::MatrixXd two = random_spd(20, 0.2, 4);
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(40, 40);
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 20; ++j) {
      a(2 * i, 2 * j) = one(i, j);
      a(2 * i + 1, 2 * j + 1) = two(i, j);
    }
  CholeskySolver solver;
  const Eigen::SparseMatrix<double> upper = upper_of(a);
  solver.analyse(upper, std::nullopt);
  REQUIRE(solver.factorise(upper));
  const SelectedInverse z = solver.selected_inverse();
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 40; ++j)
      if ((i + j) % 2 == 1) {
        REQUIRE(z.entry(i, j).has_value());
        CHECK(*z.entry(i, j) == 0.0);
      }
}

TEST_CASE("a selected inverse keeps its factor when the solver factors again", "[solver]") {
  const int n = 30;
  const Eigen::MatrixXd a = random_spd(n, 0.1, 21);
  const Eigen::MatrixXd a2 = a + 2.0 * Eigen::MatrixXd::Identity(n, n);
  CholeskySolver solver;
  solver.analyse(upper_of(a), std::nullopt);
  REQUIRE(solver.factorise(upper_of(a)));
  const SelectedInverse z = solver.selected_inverse();
  REQUIRE(solver.factorise(upper_of(a2)));
  const Eigen::MatrixXd inverse = a.inverse();
  CHECK((z.column(3) - inverse.col(3)).norm() < 1e-10 * inverse.col(3).norm());
  CHECK(
      (solver.solve(Eigen::VectorXd::Ones(n)) - a2.ldlt().solve(Eigen::VectorXd::Ones(n))).norm() <
      1e-10);
}

TEST_CASE("A selected inverse made in the factor's storage is the one made beside it", "[solver]") {
  // A 2-D grid of 3 x 3 blocks: supernodes of several columns with ancestors of several.
  const Eigen::MatrixXd a = grid_spd(12, 3, 17);
  const int n = static_cast<int>(a.rows());
  const Eigen::SparseMatrix<double> upper = upper_of(a);
  CholeskySolver beside, in_place;
  beside.analyse(upper, std::nullopt);
  in_place.analyse(upper, std::nullopt);
  REQUIRE(beside.factorise(upper));
  REQUIRE(in_place.factorise(upper));
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, -1.0, 2.0);
  const Eigen::VectorXd x = beside.solve(b);
  const SelectedInverse z = beside.selected_inverse();
  const SelectedInverse taken = in_place.take_selected_inverse(upper);
  // The same arithmetic in the same order: equal to the last bit, entry for entry.
  int on_pattern = 0;
  std::optional<std::pair<int, int>> off;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j <= i; ++j) {
      const auto e = z.entry(i, j);
      REQUIRE(taken.entry(i, j).has_value() == e.has_value());
      if (e) {
        CHECK(*taken.entry(i, j) == *e);
        ++on_pattern;
      } else {
        off = std::pair{i, j};
      }
    }
  CHECK(on_pattern > 4 * n);
  REQUIRE(off);
  // Its solves make the factor again, which is the first, value for value.
  const int js[] = {0, n / 2, n - 1};
  CHECK(taken.columns(js) == z.columns(js));
  CHECK(taken.solve(b) == z.solve(b));
  // And the dense inverse, as a second method.
  const Eigen::MatrixXd inverse = a.inverse();
  CHECK((taken.column(n / 3) - inverse.col(n / 3)).norm() < 1e-10 * inverse.col(n / 3).norm());
  // The solver gave its factor's values up: it solves nothing until it factorises again, and
  // then works on a copy, leaving the inverse's values as they were.
  CHECK_THROWS_AS(in_place.solve(b), std::logic_error);
  REQUIRE(in_place.factorise(upper));
  CHECK(in_place.solve(b) == x);
  CHECK(*taken.entry(n - 1, n - 1) == *z.entry(n - 1, n - 1));
  // Entries off the pattern read L, which is gone; a factor shared with another inverse is not
  // overwritten.
  const std::pair<int, int> pairs[] = {*off};
  CHECK(z.entries(pairs).size() == 1);
  CHECK_THROWS_AS(taken.entries(pairs), std::logic_error);
  CHECK_THROWS_AS(beside.take_selected_inverse(upper), std::logic_error);
}

TEST_CASE("analyse_cheapest keeps the ordering with the fewest operations", "[solver]") {
  const Eigen::MatrixXd a = grid_spd(10, 2, 9);
  const int n = static_cast<int>(a.rows());
  const Eigen::SparseMatrix<double> upper = upper_of(a);
  std::vector<CholeskySolver::Candidate> candidates{
      {natural_ordering().permute(UnknownGraph(n, {})), CholmodOrdering::Amd},
      {std::nullopt, CholmodOrdering::Amd},
      {std::nullopt, CholmodOrdering::Metis}};
  // Each candidate's figures, analysed alone.
  std::vector<FactorCost> alone;
  for (const auto& c : candidates) {
    CholeskySolver s;
    s.analyse(upper, c.permutation, c.fallback);
    alone.push_back(s.costs().front());
  }
  CholeskySolver solver;
  const std::size_t chosen = solver.analyse_cheapest(upper, candidates);
  REQUIRE(solver.costs().size() == 3);
  for (std::size_t c = 0; c < 3; ++c) {
    CHECK(solver.costs()[c].flops == alone[c].flops);
    CHECK(solver.costs()[chosen].flops <= alone[c].flops);
  }
  CHECK(chosen != 0);  // the natural order of a grid is never the cheapest
  CHECK(solver.analyses() == 1);
  REQUIRE(solver.factorise(upper));
  const Eigen::VectorXd b = Eigen::VectorXd::Ones(n);
  CHECK((solver.solve(b) - a.ldlt().solve(b)).norm() < 1e-9 * a.ldlt().solve(b).norm());
}

TEST_CASE("Analysed with_cliques, the factor's pattern holds the pairs; the factor is still N's",
          "[solver]") {
  const Eigen::MatrixXd a = grid_spd(8, 1, 13);  // a 2-D grid: many pairs off the pattern
  const int n = static_cast<int>(a.rows());
  const Eigen::MatrixXd inverse = a.inverse();
  const Eigen::SparseMatrix<double> upper = upper_of(a);
  CholeskySolver solver;
  solver.analyse(upper, std::nullopt);
  REQUIRE(solver.factorise(upper));
  std::vector<std::vector<int>> wanted;  // pairs: cliques of two
  {
    const SelectedInverse before = solver.selected_inverse();
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j)
        if (!before.entry(i, j) && (i * 7 + j) % 5 == 0) wanted.push_back({i, j});
  }
  REQUIRE(wanted.size() > 20);
  const long nonzeros_before = solver.factor_nonzeros();
  solver.analyse(with_cliques(upper, wanted), std::nullopt);
  CHECK(solver.factor_nonzeros() > nonzeros_before);
  REQUIRE(solver.factorise(upper));
  const SelectedInverse z = solver.selected_inverse();
  const double scale = inverse.cwiseAbs().maxCoeff();
  for (const auto& pair : wanted) {
    const int i = pair[0], j = pair[1];
    REQUIRE(z.entry(i, j).has_value());
    CHECK(std::abs(*z.entry(i, j) - inverse(i, j)) < 1e-10 * scale);
  }
  for (int i = 0; i < n; ++i) CHECK(std::abs(*z.entry(i, i) - inverse(i, i)) < 1e-10 * scale);
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, -1.0, 1.0);
  CHECK((solver.solve(b) - inverse * b).norm() < 1e-10 * (inverse * b).norm());
}

TEST_CASE("Supernodal layout: where an entry of L + L' lies, and which unknowns are connected",
          "[solver]") {
  // By hand: 4 columns of L in three supernodes. Supernode 0 = column 0, rows {0, 2};
  // supernode 1 = columns 1-2, rows {1, 2}; supernode 2 = column 3, rows {3} (a component of its
  // own). Positions: perm = {2, 0, 1, 3}, so original unknown 2 is eliminated first.
  const std::vector<int> super{0, 1, 3, 4}, row_starts{0, 2, 4, 5}, value_starts{0, 2, 6, 7};
  const std::vector<int> rows{0, 2, 1, 2, 3};
  const SupernodalFactor factor{
      4, 3, super.data(), row_starts.data(), value_starts.data(), rows.data(), nullptr};
  const SupernodalLayout layout(factor, {2, 0, 1, 3});
  CHECK(layout.size() == 4);
  CHECK(layout.supernodes() == 3);
  CHECK(layout.position(2) == 0);
  CHECK(layout.position(3) == 3);
  // Original (2, 1) is permuted (0, 2): supernode 0, its column 0, row 1 of its list.
  for (const auto& [i, j] : {std::pair{2, 1}, std::pair{1, 2}}) {
    const auto at = layout.locate(i, j);
    REQUIRE(at.has_value());
    CHECK(at->supernode == 0);
    CHECK(at->column == 0);
    CHECK(at->row == 1);
  }
  // Original (1, 0) is permuted (2, 1): supernode 1, column 0, row 1.
  const auto lower = layout.locate(1, 0);
  REQUIRE(lower.has_value());
  CHECK((lower->supernode == 1 && lower->column == 0 && lower->row == 1));
  // Permuted (1, 0), original (0, 2): not on the pattern, though in the same tree.
  CHECK_FALSE(layout.locate(0, 2).has_value());
  CHECK(layout.connected(0, 2));
  CHECK_FALSE(layout.connected(2, 3));
  CHECK_FALSE(layout.locate(3, 0).has_value());
  CHECK(layout.locate(3, 3).has_value());
  CHECK_THROWS_AS(SupernodalLayout(factor, {0, 1, 2}), std::logic_error);
}

TEST_CASE("with_cliques adds a clique's connected pairs as explicit zeros, and nothing else",
          "[solver]") {
  // Two components: unknowns 0-1-2 (a path) and 3-4 (a pair). N's values stay.
  Eigen::SparseMatrix<double> upper(5, 5);
  std::vector<Eigen::Triplet<double>> t{{0, 0, 4.0}, {1, 1, 4.0}, {2, 2, 4.0}, {3, 3, 4.0},
                                        {4, 4, 4.0}, {0, 1, 1.0}, {1, 2, 1.0}, {3, 4, 1.0}};
  upper.setFromTriplets(t.begin(), t.end());
  upper.makeCompressed();
  const Eigen::SparseMatrix<double> covered = with_cliques(upper, {{2, 0, 3}, {1, 0}});
  // (0, 2) is added; (0, 3) and (2, 3) join the components and are not; (0, 1) is N's own.
  CHECK(covered.nonZeros() == upper.nonZeros() + 1);
  CHECK(covered.coeff(0, 2) == 0.0);
  CHECK(covered.coeff(0, 1) == 1.0);
  CHECK(covered.coeff(1, 1) == 4.0);
  CHECK(covered.coeff(0, 3) == 0.0);
  bool found = false;
  for (Eigen::SparseMatrix<double>::InnerIterator it(covered, 2); it; ++it)
    found = found || it.row() == 0;
  CHECK(found);
  for (Eigen::SparseMatrix<double>::InnerIterator it(covered, 3); it; ++it) CHECK(it.row() >= 3);
  // Analysed in place of N, the factor's pattern holds the pair; N itself factors on it.
  CholeskySolver solver;
  solver.analyse(covered, std::nullopt);
  REQUIRE(solver.factorise(upper));
  const SelectedInverse z = solver.selected_inverse();
  const Eigen::MatrixXd triangle(upper);
  const Eigen::MatrixXd dense =
      triangle + triangle.transpose() - Eigen::MatrixXd(triangle.diagonal().asDiagonal());
  const Eigen::MatrixXd inverse = dense.inverse();
  REQUIRE(z.entry(0, 2).has_value());
  CHECK(*z.entry(0, 2) == Approx(inverse(0, 2)).epsilon(1e-12));
  CHECK(*z.entry(0, 3) == 0.0);
}

TEST_CASE("The huge-page allocator changes no value of a factorisation or a solve", "[solver]") {
  const Eigen::MatrixXd a = grid_spd(40, 1, 17);  // 1,600 unknowns: blocks above 4 MiB
  const Eigen::SparseMatrix<double> upper = upper_of(a);
  const Eigen::MatrixXd b = Eigen::MatrixXd::Identity(a.rows(), 400);
  const auto solve = [&] {
    CholeskySolver solver;
    solver.analyse(upper, std::nullopt);
    REQUIRE(solver.factorise(upper));
    return std::pair{solver.solve_columns(b), solver.selected_inverse().diagonal()};
  };
  const auto before = solve();
  use_huge_pages();
  use_huge_pages();  // twice: nothing more
  const auto after = solve();
  CHECK(after.first == before.first);  // bit for bit
  CHECK(after.second == before.second);
  std::vector<double> block(1 << 20, 1.0);  // 8 MiB, advised after it was touched: harmless
  advise_huge_pages(block.data(), block.size() * sizeof(double));
  advise_huge_pages(nullptr, 1 << 24);
  CHECK(block[12345] == 1.0);
}
