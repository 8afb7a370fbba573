// Entries of Q off the factor's pattern by the Takahashi recurrence along the elimination tree
// (Cofactors::with_pairs(), PairMethod::Recurrence) against two other methods: a dense inverse
// of a small network's N, and the factor with the same pairs put on its pattern as explicit
// zeros (PairMethod::OnPattern), through the reading tests' statistics and MDBs, on every
// shipped deck and a 40 x 40 grid.

#include <Eigen/Dense>
#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "inertc/adjustment/adjustment.hpp"
#include "inertc/deck/deck_reader.hpp"
#include "inertc/quality/reading_tests.hpp"
#include "inertc/simulator/simulator.hpp"
#include "inertc/solve/covariance_factor.hpp"
#include "support/dense_cofactors.hpp"
#include "support/text_files.hpp"
#include "support/truth_decks.hpp"

using namespace inertc;

namespace {

Deck grid(int lines) {
  return test::grid_deck(lines, 5);
}

bool close(double a, double b, double scale) {
  return std::abs(a - b) <= 1e-9 * scale;
}

}  // namespace

TEST_CASE("The recurrence gives a dense inverse's every entry off the factor's pattern",
          "[cofactors]") {
  SimulationOptions options;
  options.seed = 23;
  options.deck_scheme = "DCA";
  const AdjustmentResult result = adjust(simulate(options).deck);
  const int n = result.unknown_count();
  const test::DenseCofactors dense = test::dense_cofactors(result);
  const NormalEquations& normal = dense.normal;
  const Eigen::MatrixXd& q = dense.q;

  // Every pair of unknowns at once: the recurrence then walks every path of the tree.
  std::vector<int> all(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) all[static_cast<std::size_t>(k)] = k;
  const CovarianceFactor factor = covariance_factor(normal, {all}, nullptr, PairMethod::Recurrence);
  REQUIRE_FALSE(factor.failed_unknown);
  CHECK(factor.method == PairMethod::Recurrence);
  const Cofactors& cofactors = factor.cofactors;
  CHECK(cofactors.pairs_beside() > n);  // a real share of the pairs is off the pattern
  CHECK(factor.recurrence_segments > 0);
  CHECK(cofactors.holds(all));
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      CHECK(close(cofactors.at(i, j), q(i, j), std::sqrt(q(i, i) * q(j, j))));
}

TEST_CASE("Reading tests by the recurrence equal those with the pairs on the pattern",
          "[cofactors][reading-tests]") {
  std::vector<std::pair<std::string, Deck>> decks;
  for (const char* name : {"arizona.dat", "arizona-calibration.dat", "arizona-study.dat",
                           "arizona-thesis.dat", "tutorial.dat"})
    decks.emplace_back(name, read_deck(test::read_file(std::string(INERTC_DATA_DIR "/") + name)));
  decks.emplace_back("40 x 40 grid", grid(40));
  for (const auto& [name, deck] : decks) {
    INFO(name);
    const AdjustmentResult result = adjust(deck);
    const Cofactors cliques = reading_cofactors(result, nullptr, PairMethod::OnPattern);
    const Cofactors recurrence = reading_cofactors(result, nullptr, PairMethod::Recurrence);
    long compared = 0;
    for (const std::vector<int>& coupling : reading_couplings(result.observations))
      for (int i : coupling)
        for (int j : coupling) {
          const double scale = std::sqrt(cliques.at(i, i) * cliques.at(j, j));
          if (!close(recurrence.at(i, j), cliques.at(i, j), scale)) {
            FAIL_CHECK("Q_" << i << "," << j << ": " << recurrence.at(i, j) << " against "
                            << cliques.at(i, j));
          }
          ++compared;
        }
    CHECK(compared > 0);
    const ReadingTests a = test_readings(deck, result, cliques);
    const ReadingTests b = test_readings(deck, result, recurrence);
    REQUIRE(a.readings.size() == b.readings.size());
    for (std::size_t r = 0; r < a.readings.size(); ++r) {
      const ReadingTest& x = a.readings[r];
      const ReadingTest& y = b.readings[r];
      INFO("reading " << r);
      REQUIRE(x.testable == y.testable);
      if (!x.testable) continue;
      CHECK(close(y.statistic, x.statistic, std::max(1.0, std::abs(x.statistic))));
      CHECK(close(y.mdb, x.mdb, x.mdb));
      CHECK(close(y.bias_to_noise, x.bias_to_noise, x.bias_to_noise));
      for (int k = 0; k < 3; ++k) {
        CHECK(close(y.blunder[k], x.blunder[k], x.blunder.norm()));
        CHECK(close(y.mdb_extent[k], x.mdb_extent[k], x.mdb_extent.norm()));
      }
      CHECK(y.rejected == x.rejected);
    }
  }
}
