#include <Eigen/Dense>
#include <catch2/catch.hpp>

#include "inertc/solve/normal_equations.hpp"
#include "network_builder.hpp"

using namespace inertc;
using namespace inertc::test;

TEST_CASE("sparse N = A'PA and -A'PL match a dense computation; scaling gives a unit diagonal",
          "[normal]") {
  Deck deck;
  deck.network.stations = {make_station(1, 0.57, -1.98, 350.0),
                           make_station(2, 0.571, -1.978, 420.0),
                           make_station(3, 0.5725, -1.9795, 380.0)};
  // All three held, so that the 18 unknowns are determined (19 observations).
  deck.network.held = {make_held(1), make_held(2), make_held(3)};
  Leg leg;
  leg.number = 1;
  leg.run = 1;
  leg.date = {1981, 3, 10};
  leg.readings = {make_reading(ReadingKind::Update, 1, 0.0, 0.57, -1.98, 350.0),
                  make_reading(ReadingKind::Mark, 2, 900.0, 0.5710001, -1.9780002, 420.3),
                  make_reading(ReadingKind::Mark, 3, 1500.0, 0.5725003, -1.9794996, 380.1),
                  make_reading(ReadingKind::Update, 1, 2400.0, 0.5700003, -1.9799996, 349.1)};
  deck.network.legs = {leg};
  build_runs(deck.network);
  deck.allocation = per_leg_allocation(1, kAllOn);
  deck.weights.push_back({0, 1, 1e-5, 1e-4, 0, 9});
  const UnknownIndex index(deck.network.stations.size(), deck.allocation);
  const auto obs = observations(deck, index);
  Eigen::VectorXd x = initial_values(deck.network, index);
  const double s[9] = {2e-5, -3e-5, 4e-13, -1e-5, 5e-5, -2e-13, 12.0, -7.0, 3e-4};
  for (int c = 0; c < 9; ++c) x[index.parameter(c, 1)] = s[c];

  const int n = static_cast<int>(obs.size()), u = index.size();
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, u);
  Eigen::VectorXd l(n), p(n);
  std::vector<LinearisedRow> rows;
  std::vector<double> weights;
  for (int i = 0; i < n; ++i) {
    rows.push_back(linearise(obs[i], x));
    for (int k = 0; k < rows[i].size; ++k) a(i, rows[i].unknowns[k]) += rows[i].partials[k];
    l[i] = rows[i].value - obs[i].observed;
    p[i] = weight(obs[i], 1.5);
    weights.push_back(p[i]);
  }
  const Eigen::MatrixXd dense = a.transpose() * p.asDiagonal() * a;
  const Eigen::VectorXd rhs = -a.transpose() * p.asDiagonal() * l;

  NormalEquations normal(obs, u);
  normal.assemble(rows, weights, l);
  const Eigen::MatrixXd sparse = Eigen::MatrixXd(normal.matrix());
  for (int i = 0; i < u; ++i)
    for (int j = i; j < u; ++j)
      CHECK(sparse(i, j) ==
            Approx(dense(i, j)).margin(1e-12 * std::sqrt(dense(i, i) * dense(j, j))));
  for (int i = 0; i < u; ++i)
    CHECK(normal.rhs()[i] == Approx(rhs[i]).margin(1e-9 * rhs.cwiseAbs().maxCoeff()));
  // Only the upper triangle is stored.
  CHECK(Eigen::MatrixXd(normal.matrix())
            .triangularView<Eigen::StrictlyLower>()
            .toDenseMatrix()
            .isZero());
  const Eigen::MatrixXd scaled = Eigen::MatrixXd(normal.scaled_matrix());
  for (int i = 0; i < u; ++i) CHECK(scaled(i, i) == Approx(1.0).epsilon(1e-14));
  // The scaled system solves the least squares problem: compare with Householder QR of the
  // weighted design matrix (no normal equations), both in the scaled unknowns x~ = X / D.
  const Eigen::MatrixXd full_scaled = scaled.selfadjointView<Eigen::Upper>();
  const Eigen::VectorXd x_normal = full_scaled.ldlt().solve(normal.scaled_rhs());
  const Eigen::VectorXd sqrt_p = p.cwiseSqrt();
  const Eigen::MatrixXd weighted = sqrt_p.asDiagonal() * a * normal.scale().asDiagonal();
  const Eigen::VectorXd x_qr = weighted.colPivHouseholderQr().solve(-sqrt_p.cwiseProduct(l));
  CHECK((x_normal - x_qr).cwiseAbs().maxCoeff() < 1e-8 * x_qr.cwiseAbs().maxCoeff());
  // Refilling keeps the pattern: a second assembly at other values has the same non-zeros.
  const auto nonzeros = normal.matrix().nonZeros();
  x[index.parameter(1, 1)] = 0.0;  // S2 = 0 makes some partials zero, not the pattern smaller
  for (int i = 0; i < n; ++i) rows[i] = linearise(obs[i], x);
  normal.assemble(rows, weights, l);
  CHECK(normal.matrix().nonZeros() == nonzeros);
  CHECK(normal.zero_diagonal().empty());
}
