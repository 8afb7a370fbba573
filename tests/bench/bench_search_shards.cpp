// The allocation search over the whole 6^9 space through the command line, as a user runs it:
// `inertc --shard K/N` for N = 1, 4 and 7, each set merged by `inertc --compare`, must give
// the identical ranking (codes, V'PV and BIC bit for bit, verdicts). Then the best 20 are
// re-adjusted rigorously: the screened V'PV against the exact one (the linearisation's
// effect), and whether the ranking by the exact values is the same. The deck is simulated with
// a planted nine-letter truth (inertc-sim --truth-scheme DCBFEADBC --seed 4). Prints the wall
// time of each set of shards; the shards run one after another, each on every core.

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "inertc/adjustment/adjustment.hpp"
#include "inertc/deck/deck_reader.hpp"
#include "inertc/program/program.hpp"
#include "inertc/study/allocation_search.hpp"
#include "inertc/study/study.hpp"

using namespace inertc;

namespace {

double wall() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

bool run(const std::string& command) {
  if (std::system(command.c_str()) == 0) return true;
  std::fprintf(stderr, "failed: %s\n", command.c_str());
  return false;
}

}  // namespace

int main() {
  const char* tmp = std::getenv("TMPDIR");
  const std::string dir = std::string(tmp ? tmp : "/tmp") + "/inertc-bench-shards";
  const std::string deck_path = dir + "/deck.dat";
  if (!run("mkdir -p '" + dir + "'") ||
      !run(std::string(INERTC_SIM_EXE) + " --truth-scheme DCBFEADBC --scheme DCA --seed 4 > '" +
           deck_path + "'"))
    return 1;
  bool ok = true;
  std::vector<nlohmann::json> searches;
  for (int n : {1, 4, 7}) {
    const double t0 = wall();
    std::string tables;
    for (int k = 1; k <= n; ++k) {
      const std::string table = dir + "/shard-" + std::to_string(n) + "-" + std::to_string(k);
      ok = ok && run(std::string(INERTC_EXE) + " --shard " + std::to_string(k) + "/" +
                     std::to_string(n) + " '" + deck_path + "' > '" + table + "'");
      tables += " '" + table + "'";
    }
    const std::string json = dir + "/merged-" + std::to_string(n) + ".json";
    ok = ok && run("SOURCE_DATE_EPOCH=0 " + std::string(INERTC_EXE) + " --compare" + tables +
                   " --json '" + json + "' > /dev/null");
    if (!ok) return 1;
    const std::optional<std::string> merged = read_text_file(json);
    if (!merged) return 1;
    searches.push_back(nlohmann::json::parse(*merged).at("search"));
    std::printf("N = %d: %d shards screened and merged in %.1f s wall\n", n, n, wall() - t0);
  }
  const nlohmann::json& one = searches.front();
  std::printf("schemes screened %llu, singular %llu, best %s\n",
              one.at("schemes_screened").get<unsigned long long>(),
              one.at("singular").get<unsigned long long>(),
              one.at("best").get<std::string>().c_str());
  for (std::size_t s = 1; s < searches.size(); ++s) {
    const nlohmann::json& other = searches[s];
    bool same = other.at("schemes_screened") == one.at("schemes_screened") &&
                other.at("best") == one.at("best") &&
                other.at("ranking").size() == one.at("ranking").size();
    for (std::size_t i = 0; same && i < one.at("ranking").size(); ++i)
      for (const char* key : {"code", "df", "vtpv", "bic", "rejected"})
        same = same && other.at("ranking")[i].at(key) == one.at("ranking")[i].at(key);
    std::printf("N = %s against N = 1: %s\n", s == 1 ? "4" : "7",
                same ? "identical ranking" : "RANKINGS DIFFER");
    ok = ok && same;
  }

  // The best 20 re-adjusted rigorously, ranked again by BIC with the exact V'PV.
  const std::optional<std::string> deck_text = read_text_file(deck_path);
  if (!deck_text) return 1;
  const Deck deck = read_deck(*deck_text);
  const AdjustmentResult main = adjust(deck);
  const AllocationScreen screen(
      deck, {main.values.data(), main.values.data() + main.unknowns.station_unknowns()});
  struct Row {
    std::string code;
    double screened_bic = 0.0, exact_bic = 0.0;
  };
  std::vector<Row> rows;
  double worst = 0.0;
  for (const nlohmann::json& r : one.at("ranking")) {
    const SchemeCode scheme = *SchemeCode::parse(r.at("code").get<std::string>());
    const ScreenedScheme s = screen.screen(scheme);
    const AdjustmentResult exact =
        adjust(scheme_deck(deck, scheme), {.ordering = ordering_for(OrderingMethod::Amd),
                                           .observation_statistics = false,
                                           .ordering_figures = false});
    if (!exact.converged) {
      std::printf("%s: the rigorous adjustment did not converge\n",
                  r.at("code").get<std::string>().c_str());
      return 1;
    }
    worst = std::max(worst, std::abs(s.vtpv - exact.vtpv) / exact.vtpv);
    rows.push_back({r.at("code").get<std::string>(),
                    bic(s.vtpv, s.observations, s.degrees_of_freedom),
                    bic(exact.vtpv, s.observations, s.degrees_of_freedom)});
  }
  std::vector<Row> by_exact = rows;
  std::stable_sort(by_exact.begin(), by_exact.end(),
                   [](const Row& a, const Row& b) { return a.exact_bic < b.exact_bic; });
  int moved = 0;
  for (std::size_t i = 0; i < rows.size(); ++i) moved += rows[i].code != by_exact[i].code ? 1 : 0;
  std::printf(
      "best %zu re-adjusted: screened V'PV within %.2e of the exact (relative); "
      "%d of them change place when ranked by the exact BIC\n",
      rows.size(), worst, moved);
  for (std::size_t i = 0; i < rows.size(); ++i)
    if (rows[i].code != by_exact[i].code)
      std::printf("  place %zu: screened %s (BIC %.6f), exact %s (BIC %.6f)\n", i + 1,
                  rows[i].code.c_str(), rows[i].screened_bic, by_exact[i].code.c_str(),
                  by_exact[i].exact_bic);
  ok = ok && moved == 0;
  run("rm -rf '" + dir + "'");
  std::printf("%s\n", ok ? "targets met" : "TARGETS MISSED");
  return ok ? 0 : 1;
}
