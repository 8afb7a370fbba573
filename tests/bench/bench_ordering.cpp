// bench_ordering: profile, half-bandwidth, factor non-zeros and factorisation time of the normal
// matrix under every ordering, for data/arizona.dat under schemes AAA and DCA and for
// a large simulated network (the grid course, 50 x 50 stations, scheme AAA). The matrix is the
// adjustment's own scaled normal matrix at the preliminary values.
//   usage: bench_ordering [grid lines, default 50]
//
// The figures behind Banker's rule as profile_ordering.hpp describes it (profiles; Banker,
// RCM, natural order), from this bench when the rule was chosen (the AAA and DCA lines are
// unchanged at `bench_ordering 10` on 2026-12-16; FFF is the same deck with *AL*FFF):
//   data/arizona.dat AAA   12,912 against RCM's 26,087
//   data/arizona.dat DCA    8,000 against RCM's 14,660
//   data/arizona.dat FFF    2,310 against RCM's 1,809 and the natural order's 1,071
//   grid 50 x 50 AAA (9,300 unknowns)  26.2e6 against RCM's 13.9e6, natural 12.9e6
// and a rule that looked at the front alone was up to 28 % above RCM's on the Arizona decks.
#include <fmt/format.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "bench_grid.hpp"
#include "inertc/deck/deck_reader.hpp"
#include "inertc/program/program.hpp"
#include "inertc/simulator/simulator.hpp"
#include "inertc/solve/normal_equations.hpp"
#include "inertc/solve/observation_equations.hpp"
#include "inertc/solve/ordering.hpp"
#include "inertc/solve/ordering_report.hpp"
#include "inertc/solve/solver.hpp"

using namespace inertc;

namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

Deck shipped(const std::string& name, const char* scheme) {
  std::ifstream in(std::string(INERTC_DATA_DIR) + "/" + name, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  Deck deck = read_deck(text.str());
  deck.scheme = *SchemeCode::parse(scheme);
  deck.allocation = allocate(deck.scheme, deck.network);
  return deck;
}

void measure(const std::string& name, const Deck& deck) {
  const UnknownIndex index(deck.network.stations.size(), deck.allocation);
  const NormalEquations normal = bench::preliminary_normal_equations(deck, index);
  const UnknownGraph graph = graph_of(normal.pattern());
  std::cout << fmt::format("{}: {} stations, {} observations\n", name, deck.network.stations.size(),
                           observations(deck, index).size());
  std::cout << fmt::format("  {:<8} {:>8} {:>10} {:>12} {:>9} {:>12} {:>10} {:>10}\n", "ORDER",
                           "UNKNOWNS", "NONZEROS", "PROFILE", "BANDWIDTH", "FACTOR NNZ", "ORDER S",
                           "FACTOR S");
  for (const Ordering& ordering :
       {ordering_for(OrderingMethod::Natural), ordering_for(OrderingMethod::Banker),
        ordering_for(OrderingMethod::ReverseCuthillMcKee), ordering_for(OrderingMethod::Amd),
        ordering_for(OrderingMethod::Metis)}) {
    CholeskySolver solver;
    const auto start = std::chrono::steady_clock::now();
    solver.analyse(normal.scaled_matrix(), ordering.permute(graph), ordering.cholmod);
    const double analyse_seconds = seconds_since(start);
    // Best of three numeric factorisations (the machine is shared), or one when it is slow.
    double factor_seconds = 1e300;
    for (int repeat = 0; repeat < 3 && (repeat == 0 || factor_seconds < 1.0); ++repeat) {
      const auto f = std::chrono::steady_clock::now();
      if (!solver.factorise(normal.scaled_matrix())) {
        std::cout << "  " << ordering.name << ": factorisation failed\n";
        break;
      }
      factor_seconds = std::min(factor_seconds, seconds_since(f));
    }
    const OrderingReport r = ordering_report(graph, solver.permutation(), ordering.name);
    std::cout << fmt::format("  {:<8} {:>8} {:>10} {:>12} {:>9} {:>12} {:>10.4f} {:>10.4f}\n",
                             r.method, r.unknowns, r.nonzeros, r.profile_after, r.bandwidth_after,
                             solver.factor_nonzeros(), analyse_seconds, factor_seconds)
              << std::flush;
  }
  std::cout << '\n';
}

}  // namespace

int main(int argc, char** argv) {
  inertc::configure_process();  // as inertc itself runs (program.hpp)
  const int lines = argc > 1 ? std::atoi(argv[1]) : 50;
  std::cout << "PROFILE and BANDWIDTH: lower triangle of P N P' (row i from its first non-zero);\n"
               "FACTOR NNZ: CHOLMOD supernodal L; ORDER S: ordering + symbolic analysis;\n"
               "FACTOR S: numeric factorisation, best of 3 (one when over 1 s). Natural order = "
               "the deck's.\n\n";
  measure("data/arizona.dat, scheme AAA", shipped("arizona.dat", "AAA"));
  measure("data/arizona.dat, scheme DCA", shipped("arizona.dat", "DCA"));
  measure(fmt::format("grid course {0} x {0}, scheme AAA", lines), bench::grid(lines));
  return 0;
}
