// The orderings inside the adjustment: every ORDER factors the same normal equations,
// so the adjusted coordinates, parameters and V'PV agree; the permutation CHOLMOD factors is
// the one the ordering computed; and on the real normal matrices of the Arizona decks Banker's
// profile is no worse than reverse Cuthill-McKee's.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "inertc/adjustment/adjustment.hpp"
#include "inertc/deck/deck_reader.hpp"
#include "inertc/simulator/simulator.hpp"
#include "inertc/solve/normal_equations.hpp"
#include "inertc/solve/profile_ordering.hpp"
#include "inertc/solve/solver.hpp"
#include "inertc/solve/unknown_graph.hpp"

using namespace inertc;

namespace {

Deck shipped(const std::string& name) {
  std::ifstream in(std::string(INERTC_DATA_DIR) + "/" + name, std::ios::binary);
  REQUIRE(in);
  std::stringstream text;
  text << in.rdbuf();
  return read_deck(text.str());
}

/// The same deck under another allocation scheme.
Deck with_scheme(Deck deck, const char* code) {
  deck.scheme = *SchemeCode::parse(code);
  deck.scheme_text = code;
  deck.allocation_source = AllocationSource::Scheme;
  deck.allocation = allocate(deck.scheme, deck.network);
  return deck;
}

/// A small grid course (6 x 6 stations, 12 lines) under scheme AAA: another course and scheme.
Deck simulated_grid() {
  SimulationOptions options;
  options.course = "grid";
  options.grid_lines = 6;
  options.seed = 4;
  options.deck_scheme = "AAA";
  return simulate(options).deck;
}

/// The graph of the deck's normal matrix, as the adjustment builds it.
UnknownGraph normal_graph(const Deck& deck) {
  const UnknownIndex index(deck.network.stations.size(), deck.allocation);
  const NormalEquations normal(observations(deck, index), index.size());
  return graph_of(normal.pattern());
}

std::vector<Ordering> every_ordering() {
  return {ordering_for(OrderingMethod::Natural), ordering_for(OrderingMethod::Banker),
          ordering_for(OrderingMethod::ReverseCuthillMcKee), ordering_for(OrderingMethod::Amd),
          ordering_for(OrderingMethod::Metis)};
}

void check_same_solution(const AdjustmentResult& a, const AdjustmentResult& b) {
  REQUIRE(a.unknown_count() == b.unknown_count());
  for (int k = 0; k < a.unknown_count(); ++k) {
    INFO("unknown " << k);
    // The adjusted values to 1e-9 of their size, and the corrections X = Xa - X0 to 1e-9 of
    // their size or of the unknown's standard deviation (a parameter near zero).
    CHECK(std::abs(a.values[k] - b.values[k]) <= 1e-9 * std::abs(a.values[k]) + 1e-300);
    const double xa = a.values[k] - a.initial[k];
    const double xb = b.values[k] - b.initial[k];
    CHECK(std::abs(xa - xb) <= 1e-9 * std::max(std::abs(xa), a.standard_deviations[k]));
    CHECK(std::abs(a.standard_deviations[k] - b.standard_deviations[k]) <=
          1e-9 * a.standard_deviations[k]);
  }
  CHECK(std::abs(a.vtpv - b.vtpv) <= 1e-9 * a.vtpv);
}

}  // namespace

TEST_CASE("ordering_for: each ORDER is its own method, no longer AMD in disguise", "[ordering]") {
  CHECK(ordering_for(OrderingMethod::Banker).name == "BANKER");
  CHECK(ordering_for(OrderingMethod::ReverseCuthillMcKee).name == "RCM");
  CHECK(ordering_for(OrderingMethod::Amd).name == "AMD");
  CHECK(ordering_for(OrderingMethod::Natural).name == "NATURAL");
  CHECK(ordering_for(OrderingMethod::Metis).name == "METIS");
  CHECK(ordering_for(OrderingMethod::Metis).cholmod == CholmodOrdering::Metis);
}

TEST_CASE("every ORDER gives the same adjustment of the shipped and a simulated deck",
          "[ordering][adjustment]") {
  const std::vector<std::pair<std::string, Deck>> decks{
      {"arizona.dat (DCA)", shipped("arizona.dat")},
      {"arizona-calibration.dat (DCA)", shipped("arizona-calibration.dat")},
      {"grid 6 x 6 (AAA)", simulated_grid()}};
  for (const auto& [name, deck] : decks) {
    INFO(name);
    const AdjustmentResult reference = adjust(deck, {.ordering = natural_ordering()});
    REQUIRE(reference.converged);
    for (const Ordering& ordering : every_ordering()) {
      INFO(ordering.name);
      const AdjustmentResult result = adjust(deck, {.ordering = ordering});
      REQUIRE(result.converged);
      CHECK(result.ordering_report.method == ordering.name);
      check_same_solution(reference, result);
    }
    // ORDER=AUTO: one of its candidates, the same results.
    const AdjustmentResult automatic = adjust(deck, {.ordering = automatic_ordering()});
    REQUIRE(automatic.converged);
    check_same_solution(reference, automatic);
  }
}

TEST_CASE("ORDER=AUTO factors with the candidate whose factor takes the fewest operations",
          "[ordering][adjustment]") {
  const std::vector<std::pair<std::string, Deck>> decks{
      {"arizona.dat (DCA)", shipped("arizona.dat")}, {"grid 6 x 6 (AAA)", simulated_grid()}};
  for (const auto& [name, deck] : decks) {
    INFO(name);
    CHECK(deck.options.ordering == OrderingMethod::Auto);  // the default
    const AdjustmentResult result = adjust(deck);
    const OrderingReport& r = result.ordering_report;
    CHECK(r.requested == "AUTO");
    REQUIRE(r.candidates.size() == 3);
    CHECK(r.candidates[0].name == "AMD");
    CHECK(r.candidates[1].name == "METIS");
    CHECK(r.candidates[2].name == "BANKER");
    // Each candidate's figures are those of its own analysis, made here separately.
    const UnknownIndex index(deck.network.stations.size(), deck.allocation);
    const NormalEquations normal(observations(deck, index), index.size());
    double fewest = 1e300;
    std::string cheapest;
    for (const OrderingCandidate& c : r.candidates) {
      const Ordering o = c.name == "AMD"     ? cholmod_amd_ordering()
                         : c.name == "METIS" ? cholmod_metis_ordering()
                                             : banker_profile_ordering();
      CholeskySolver solver;
      solver.analyse(normal.matrix(), o.permute(graph_of(normal.pattern())), o.cholmod);
      CHECK(c.flops == solver.costs().front().flops);
      CHECK(c.factor_nonzeros == solver.costs().front().nonzeros);
      if (c.flops < fewest) {
        fewest = c.flops;
        cheapest = c.name;
      }
    }
    CHECK(r.method == cheapest);
    // Banker's profile figures beside it, those of Banker's own permutation.
    const UnknownGraph graph = normal_graph(deck);
    REQUIRE(r.profile_banker.has_value());
    CHECK(*r.profile_banker == profile(graph, banker_ordering(graph)));
    CHECK(*r.bandwidth_banker == half_bandwidth(graph, banker_ordering(graph)));
  }
}

TEST_CASE("CHOLMOD factors the permutation the ordering asked for", "[ordering][solver]") {
  const Deck deck = shipped("arizona.dat");
  const UnknownIndex index(deck.network.stations.size(), deck.allocation);
  const std::vector<Observation> obs = observations(deck, index);
  const NormalEquations normal(obs, index.size());
  const UnknownGraph graph = normal_graph(deck);
  for (const auto& [ordering, expected] :
       {std::pair{ordering_for(OrderingMethod::Banker), banker_ordering(graph)},
        std::pair{ordering_for(OrderingMethod::ReverseCuthillMcKee),
                  reverse_cuthill_mckee_ordering(graph)},
        std::pair{ordering_for(OrderingMethod::Natural), natural_ordering(graph.size())}}) {
    INFO(ordering.name);
    CholeskySolver solver;
    solver.analyse(normal.matrix(), ordering.permute(graph_of(normal.pattern())), ordering.cholmod);
    CHECK(solver.permutation() == expected);
    // And the adjustment reports the profile of that permutation (computed here directly).
    const AdjustmentResult result = adjust(deck, {.ordering = ordering});
    CHECK(result.ordering_report.profile_after == profile(graph, expected));
    CHECK(result.ordering_report.bandwidth_after == half_bandwidth(graph, expected));
    CHECK(result.ordering_report.profile_before == profile(graph, natural_ordering(graph.size())));
    CHECK(result.ordering_report.unknowns == graph.size());
    CHECK(result.ordering_report.nonzeros == graph.size() + graph.edge_count());
    CHECK(result.ordering_report.factor_nonzeros >= result.ordering_report.nonzeros);
  }
  // AMD and METIS: CHOLMOD's own permutations, each a permutation of all unknowns.
  for (const Ordering& ordering : {cholmod_amd_ordering(), cholmod_metis_ordering()}) {
    CholeskySolver solver;
    solver.analyse(normal.matrix(), ordering.permute(graph_of(normal.pattern())), ordering.cholmod);
    CHECK(is_permutation(solver.permutation()));
    CHECK(static_cast<int>(solver.permutation().size()) == graph.size());
  }
}

TEST_CASE("Banker's profile is no worse than RCM's on the Arizona normal matrices (AAA, DCA)",
          "[ordering]") {
  const Deck arizona = shipped("arizona.dat");
  for (const char* code : {"AAA", "DCA"}) {
    INFO(code);
    const UnknownGraph graph = normal_graph(with_scheme(arizona, code));
    const Permutation banker = banker_ordering(graph);
    const Permutation rcm = reverse_cuthill_mckee_ordering(graph);
    REQUIRE(is_permutation(banker));
    CHECK(profile(graph, banker) <= profile(graph, rcm));
    CHECK(2 * profile(graph, banker) < profile(graph, natural_ordering(graph.size())));
    // The envelope holds every edge of the lower triangle.
    CHECK(profile(graph, banker) >= graph.edge_count());
  }
}

TEST_CASE("the poorly determined unknowns do not depend on the ordering",
          "[ordering][adjustment]") {
  // The determinacy 1/(N_kk Q_kk) is the pivot ratio of unknown k eliminated last: 1 - R^2 of
  // k on all the others. Eliminated anywhere else its pivot ratio is 1 - R^2 on fewer unknowns,
  // never smaller; so every unknown some order gives a pivot ratio below the threshold is
  // listed, whatever the order in hand.
  SimulationOptions aaa;
  aaa.truth_scheme = *SchemeCode::parse("AAA");
  aaa.truth_scheme_text = "AAA";
  aaa.deck_scheme = "AAA";
  aaa.seed = 11;
  const std::vector<std::pair<std::string, Deck>> decks{
      {"arizona.dat (DCA)", shipped("arizona.dat")},
      {"simulated Arizona (AAA)", simulate(aaa).deck}};
  for (const auto& [name, deck] : decks) {
    INFO(name);
    const AdjustmentResult reference = adjust(deck, {.ordering = natural_ordering()});
    for (const Ordering& ordering : every_ordering()) {
      INFO(ordering.name);
      const AdjustmentResult result = adjust(deck, {.ordering = ordering});
      REQUIRE(result.poorly_determined.size() == reference.poorly_determined.size());
      for (std::size_t i = 0; i < result.poorly_determined.size(); ++i) {
        const PoorlyDetermined& p = result.poorly_determined[i];
        CHECK(p.unknown == reference.poorly_determined[i].unknown);
        CHECK(p.description == reference.poorly_determined[i].description);
        CHECK(p.determinacy == Approx(reference.poorly_determined[i].determinacy).epsilon(1e-6));
        CHECK(p.pivot_ratio == result.pivot_ratios[p.unknown]);
      }
      for (int k = 0; k < result.unknown_count(); ++k) {
        INFO("unknown " << k);
        CHECK(result.determinacies[k] <= result.pivot_ratios[k] * (1 + 1e-9));
        if (result.pivot_ratios[k] < kPoorDeterminacy)
          CHECK(result.determinacies[k] < kPoorDeterminacy);
      }
    }
  }
}

TEST_CASE("On a large network the selected inverse agrees with column solves",
          "[ordering][solver]") {
  // The adjustment of a 24 x 24 AAA grid (2,496 unknowns, too many for a dense inverse in a
  // unit test). The second method is a forward and back substitution per column
  // (Cofactors::column), which shares only the factor with the supernodal Takahashi
  // recursion. Entries are compared on the scale of their correlation, sqrt(Q_ii Q_jj): the
  // unknowns' units differ by twenty orders.
  SimulationOptions options;
  options.course = "grid";
  options.grid_lines = 24;
  options.seed = 4;
  options.deck_scheme = "AAA";
  const Deck deck = simulate(options).deck;
  for (const Ordering& ordering : {cholmod_amd_ordering(), cholmod_metis_ordering()}) {
    INFO(ordering.name);
    const AdjustmentResult result =
        adjust(deck, {.ordering = ordering, .observation_statistics = false});
    const int n = result.unknown_count();
    REQUIRE(n > 2000);
    const Eigen::VectorXd q = result.cofactors.diagonal();
    double worst = 0.0;
    long checked = 0;
    for (int j = 0; j < n; j += 37) {
      const Eigen::VectorXd column = result.cofactors.column(j);
      for (int i = 0; i < n; ++i)
        if (const auto e = result.cofactors.entry(i, j)) {
          worst = std::max(worst, std::abs(*e - column[i]) / std::sqrt(q[i] * q[j]));
          ++checked;
        }
    }
    CHECK(checked > 20 * (n / 37));
    CHECK(worst < 1e-10);
  }
}
