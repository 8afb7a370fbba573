// The allocation search on simulated Arizona decks with a planted nine-letter truth (different
// letters per category, not by group): the truth comes from the simulator, never from the
// search under test. Also the F-test's false-alarm rate for the truth against the finest
// scheme, the shard tables' merge, and the `*ST*SEARCH` run end to end.

#include <catch2/catch.hpp>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "inertc/adjustment/adjustment.hpp"
#include "inertc/deck/deck_reader.hpp"
#include "inertc/deck/deck_writer.hpp"
#include "inertc/simulator/simulator.hpp"
#include "inertc/study/allocation_search.hpp"
#include "inertc/study/prior_results.hpp"
#include "inertc/study/study.hpp"
#include "support/run_in_process.hpp"

using namespace inertc;

namespace {

constexpr const char* kTruth = "DCBFEADBC";

Deck simulated(std::uint64_t seed, const char* truth = kTruth) {
  SimulationOptions o;
  o.seed = seed;
  o.noise = 0.1;
  o.truth_scheme = *SchemeCode::parse(truth);
  o.truth_scheme_text = truth;
  o.deck_scheme = "DCA";  // the deck's own allocation need not be the truth
  return simulate(o).deck;
}

std::vector<double> stations_of(const Deck& deck) {
  const AdjustmentResult r = adjust(deck);
  REQUIRE(r.converged);
  return {r.values.data(), r.values.data() + r.unknowns.station_unknowns()};
}

}  // namespace

TEST_CASE("SEARCH finds a planted nine-letter truth or one the F-tests cannot tell from it",
          "[search]") {
  const SchemeCode truth = *SchemeCode::parse(kTruth);
  int found = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const Deck deck = simulated(seed);
    const AllocationScreen screen(deck, stations_of(deck));
    SearchRequest request;
    request.exact = 0;
    const AllocationSearch search = run_allocation_search(deck, screen, request);
    REQUIRE(search.best);
    const SchemeCode best = search.ranking[*search.best].scheme;
    const bool ok =
        best == truth || f_tests_cannot_tell_apart(screen, deck.network, truth, best, 0.05);
    INFO("seed " << seed << " best " << nine_letter_code(best));
    found += ok ? 1 : 0;
    WARN("seed " << seed << ": SEARCH " << nine_letter_code(best)
                 << (ok ? " (truth or indistinguishable)" : " (DISTINGUISHABLE)"));
  }
  // The target is 9 of 10; the stepwise rule reaches 7 of these 10 seeds (the misses: a
  // category kept finer, or coarser, than the truth where the F-test of the truth against the
  // scheme found rejects it). Held here so that a change of the rule cannot lose ground. The
  // rate over fresh seeds, and why a test at ALPHA against a refinement the search chose is
  // not a test at ALPHA, are bench_search_truth's.
  CHECK(found >= 7);
}

TEST_CASE("the truth's F-test against the finest scheme rejects at about ALPHA", "[search]") {
  // Under H0 (the truth's constraints hold) the test rejects with probability ALPHA = 0.05;
  // in 40 seeds P(7 or more rejections) = 0.003.
  const SchemeCode truth = *SchemeCode::parse(kTruth);
  const SchemeCode finest = *SchemeCode::parse("AAAAAAAAA");
  int rejected = 0;
  for (std::uint64_t seed = 101; seed <= 140; ++seed) {
    const Deck deck = simulated(seed);
    const AllocationScreen screen(deck, stations_of(deck));
    const ScreenedScheme f = screen.screen(finest);
    const ScreenedScheme t = screen.screen(truth);
    rejected +=
        f_test(f.vtpv, f.degrees_of_freedom, t.vtpv, t.degrees_of_freedom, 0.05).rejected ? 1 : 0;
  }
  CHECK(rejected <= 6);
}

TEST_CASE("EXHAUSTIVE ranks the truth among the schemes it cannot reject", "[search]") {
  const SchemeCode truth = *SchemeCode::parse(kTruth);
  const Deck deck = simulated(3);
  const AllocationScreen screen(deck, stations_of(deck));
  // The 6^4 schemes that share the truth's first five letters (the full space is the bench's).
  const std::uint64_t index = search_index(truth);
  SearchRequest request;
  request.mode = SearchMode::Exhaustive;
  request.slice = {index - index % 1296, index - index % 1296 + 1296};
  request.keep = 1296;
  request.exact = 0;
  const AllocationSearch search = run_allocation_search(deck, screen, request);
  CHECK(search.schemes_screened == 1296);
  const auto row = std::find_if(search.ranking.begin(), search.ranking.end(),
                                [&](const SearchRow& r) { return r.scheme == truth; });
  REQUIRE(row != search.ranking.end());
  CHECK_FALSE(row->rejected);
  // Ranked by BIC, best first.
  for (std::size_t i = 1; i < search.ranking.size(); ++i)
    CHECK(search.ranking[i - 1].bic <= search.ranking[i].bic);
}

TEST_CASE("shard tables merged give the ranking of one process", "[search]") {
  const Deck deck = simulated(4);
  const AllocationScreen screen(deck, stations_of(deck));
  const SearchSlice whole{3000000, 3000000 + 20000};
  SearchRequest request;
  request.mode = SearchMode::Exhaustive;
  request.exact = 0;
  request.slice = whole;
  const AllocationSearch one = run_allocation_search(deck, screen, request);
  for (int n : {1, 4, 7}) {
    std::vector<std::string> tables;
    for (int k = n; k >= 1; --k) {  // in reverse: the merge orders them
      request.slice = {whole.first + (whole.last - whole.first) * (k - 1) / n,
                       whole.first + (whole.last - whole.first) * k / n};
      tables.push_back(shard_table(run_allocation_search(deck, screen, request)));
    }
    const AllocationSearch merged = merge_shard_tables(tables);
    INFO("N = " << n);
    CHECK(merged.schemes_screened == one.schemes_screened);
    REQUIRE(merged.ranking.size() == one.ranking.size());
    for (std::size_t i = 0; i < one.ranking.size(); ++i) {
      CHECK(merged.ranking[i].code == one.ranking[i].code);
      CHECK(merged.ranking[i].vtpv == one.ranking[i].vtpv);  // bit for bit
      CHECK(merged.ranking[i].bic == one.ranking[i].bic);
      CHECK(merged.ranking[i].rejected == one.ranking[i].rejected);
    }
    CHECK(merged.indistinguishable.size() <= one.ranking.size());
  }
  // Overlapping shards are refused.
  request.slice = whole;
  const std::string t = shard_table(run_allocation_search(deck, screen, request));
  CHECK_THROWS_AS(merge_shard_tables({t, t}), std::invalid_argument);
}

TEST_CASE("a bad shard table is refused with its line and column", "[search]") {
  const std::string table =
      "#! search EXHAUSTIVE first=0 last=10 screened=10 singular=0 alpha=0.05 keep=20\n"
      "#! row AAAAAAAAA 324 1410\n"
      "AAAAAAAAA 1008 1000.5 0.99\n"
      "#! row AAAAAAAAB 300 1410\n"
      "AAAAAAAAB 10x2 1000.5 0.99\n";
  try {
    (void)merge_shard_tables({table});
    FAIL("no error");
  } catch (const PriorResultsError& e) {
    CHECK(e.line() == 5);
    CHECK(e.column() == 11);
    CHECK(std::string(e.what()).find("DF") != std::string::npos);
  }
}

TEST_CASE("*ST*SEARCH runs end to end: listing section and JSON", "[search]") {
  Deck deck = simulated(5);
  deck.study_cards.push_back({"SEARCH"});
  std::ostringstream card_text;
  write_deck(deck, card_text);
  const std::string text = card_text.str();
  const std::string json_path =
      (std::filesystem::temp_directory_path() / "inertc-search-test.json").string();
  const test::ProcessResult r = test::run_in_process(text, test::json_request(json_path));
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.find("ALLOCATION SEARCH: SEARCH") != std::string::npos);
  const auto j = nlohmann::json::parse(test::read_file(json_path));
  std::filesystem::remove(json_path);
  const auto& s = j.at("search");
  CHECK(s.at("mode") == "SEARCH");
  CHECK(s.at("best").get<std::string>().size() == 9);
  CHECK(s.at("schemes_screened").get<int>() > 9);
  const auto& ranking = s.at("ranking");
  REQUIRE(!ranking.empty());
  for (const char* key : {"code", "df", "vtpv", "variance_of_unit_weight", "bic", "f_probability",
                          "rejected", "exact_vtpv"})
    CHECK(ranking.back().contains(key));
  // The best is re-adjusted rigorously; on the linear part they agree to 1e-6.
  const double screened = ranking.back().at("vtpv").get<double>();
  const double exact = ranking.back().at("exact_vtpv").get<double>();
  // Eq. 3.2 is not linear: the screened value is one Gauss-Newton step of the linearised model
  // (equal to the scheme's own linearised normal equations to 1e-8, test_allocation_search),
  // the rigorous one iterates; on these decks they differ by about 1e-6.
  CHECK(std::abs(screened - exact) <= 1e-5 * exact);
  CHECK(s.at("indistinguishable").is_array());
}
