// The allocation search's confidence set (confidence_set.hpp) against independent computations:
// membership of sampled schemes by their own rigorous adjustments and the F-test written out,
// the preferred member's parameter count from the allocations, the calibration on simulated
// decks with planted nine-letter truths (the truth from the simulator, never from the search),
// SEARCH's one F-test, and the README's GNU parallel recipe for `--shard` merged by --compare.

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <set>
#include <sstream>

#include "inertc/adjustment/adjustment.hpp"
#include "inertc/deck/deck_reader.hpp"
#include "inertc/deck/deck_writer.hpp"
#include "inertc/simulator/simulator.hpp"
#include "inertc/study/allocation_search.hpp"
#include "inertc/study/study.hpp"
#include "support/run_process.hpp"
#include "support/truth_decks.hpp"

using namespace inertc;

namespace {

namespace fs = std::filesystem;

std::vector<double> stations_of(const Deck& deck) {
  const auto stations = inertc::test::adjusted_stations(deck);
  REQUIRE(stations);
  return *stations;
}

using inertc::test::drawn_truth;
using inertc::test::simulated_course;

// The F-test of §3.3.1 written out: F = ((V'PV2 - V'PV1) / (DF2 - DF1)) / (V'PV1 / DF1) against
// the F(DF2 - DF1, DF1) quantile, the quantile found by bisection of f_test's probability (its
// distribution function), so that the bound is not the rule's own.
bool rejected_by_hand(double v1, int d1, double v2, int d2, double alpha) {
  const double f = ((v2 - v1) / (d2 - d1)) / (v1 / d1);
  double lo = 0.0, hi = 1e6;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    // f_test's probability is the distribution function at the statistic of (v1, d1, v2', d2)
    // with v2' chosen to give the statistic `mid`.
    const double v2_mid = v1 + mid * (d2 - d1) * v1 / d1;
    (f_test(v1, d1, v2_mid, d2, alpha).probability < 1.0 - alpha ? lo : hi) = mid;
  }
  return f > 0.5 * (lo + hi);
}

// EXHAUSTIVE over all 6^9 schemes, its ranking not adjusted rigorously (the set is).
AllocationSearch exhaustive_search(const Deck& deck, const AllocationScreen& screen) {
  SearchRequest request;
  request.mode = SearchMode::Exhaustive;
  request.exact = 0;
  return run_allocation_search(deck, screen, request);
}

}  // namespace

TEST_CASE("EXHAUSTIVE's confidence set holds every sampled scheme its own F-test accepts",
          "[confidence-set]") {
  const Deck deck = simulated_course("tutorial", 7, "BAFCABFFA", "BBB");
  const AllocationScreen screen(deck, stations_of(deck));
  const AllocationSearch search = exhaustive_search(deck, screen);
  REQUIRE(search.confidence_set);
  const ConfidenceSet& set = *search.confidence_set;
  REQUIRE(set.count == set.members.size());
  REQUIRE(set.count > 0);
  const std::set<std::uint32_t> members(set.members.begin(), set.members.end());
  const AdjustmentResult finest = adjust(scheme_deck(deck, *SchemeCode::parse("AAAAAAAAA")));
  REQUIRE(finest.converged);
  // The same adjustment up to the ordering of the unknowns (rounding).
  CHECK(set.rule.finest_vtpv == Approx(finest.vtpv).epsilon(1e-9));
  // 400 schemes drawn over the whole space, and the 40 members and 40 non-members nearest the
  // bound (where the screen alone could be wrong), each adjusted rigorously here.
  std::mt19937_64 random(34);
  std::vector<std::uint64_t> sample;
  for (int i = 0; i < 400; ++i) sample.push_back(random() % kSearchSpaceSize);
  for (const SearchRow& m : set.parsimonious) sample.push_back(search_index(m.scheme));
  int in_sample = 0, checked = 0;
  for (const std::uint64_t index : sample) {
    const SchemeCode scheme = scheme_at(index);
    const AdjustmentResult r = adjust(scheme_deck(deck, scheme));
    if (!r.converged || r.degrees_of_freedom <= 0) {
      CHECK(members.count(static_cast<std::uint32_t>(index)) == 0);
      continue;
    }
    const bool inside = r.degrees_of_freedom <= finest.degrees_of_freedom ||
                        !rejected_by_hand(finest.vtpv, finest.degrees_of_freedom, r.vtpv,
                                          r.degrees_of_freedom, deck.options.alpha);
    INFO(nine_letter_code(scheme) << " exact V'PV " << r.vtpv << " DF " << r.degrees_of_freedom);
    CHECK(inside == (members.count(static_cast<std::uint32_t>(index)) == 1));
    CHECK(inside == in_confidence_set(deck, screen, set.rule, scheme));
    in_sample += inside ? 1 : 0;
    ++checked;
  }
  WARN(checked << " schemes checked, " << in_sample << " members; the set has " << set.count);
  CHECK(in_sample > 0);
  CHECK(in_sample < checked);
  // The letter table counts the members.
  for (const auto& row : set.letters) {
    std::uint64_t sum = 0;
    for (std::uint64_t n : row) sum += n;
    CHECK(sum == set.count);
  }
  // The preferred member has the fewest parameters of all members (counted from the
  // allocations: a scheme's parameters are the sum of its letters' sets, category by category).
  std::array<std::array<int, 6>, 9> sets{};
  for (int l = 0; l < 6; ++l) {
    SchemeCode u;
    u.letters.fill(static_cast<AllocationLetter>(l));
    const Allocation a = allocate(u, deck.network);
    for (int c = 0; c < 9; ++c) sets[c][l] = a.count(c);
  }
  int fewest = 1 << 30;
  for (std::uint32_t index : set.members) {
    int parameters = 0;
    for (int c = 8; c >= 0; --c, index /= 6) parameters += sets[c][index % 6];
    fewest = std::min(fewest, parameters);
  }
  REQUIRE(!set.parsimonious.empty());
  CHECK(set.parsimonious.front().parameters == fewest);
  CHECK(members.count(static_cast<std::uint32_t>(search_index(set.parsimonious.front().scheme))));
  for (std::size_t i = 1; i < set.parsimonious.size(); ++i)
    CHECK(set.parsimonious[i - 1].parameters <= set.parsimonious[i].parameters);
  // The BIC ranking ranks members only.
  for (const SearchRow& row : search.ranking)
    CHECK(members.count(static_cast<std::uint32_t>(search_index(row.scheme))));
}

TEST_CASE("the confidence set holds the planted truth at 1 - ALPHA (40 simulated decks)",
          "[confidence-set]") {
  // Arizona decks, a different nine-letter truth each. Under H0 the truth's test rejects with
  // probability ALPHA = 0.05: in 40 decks, P(7 or more out) = 0.003 (binomial). The 200-deck
  // calibration with its +-3 % is bench_confidence_set's.
  int outside = 0, decks = 0;
  for (std::uint64_t seed = 3401; decks < 40; ++seed) {
    const std::string truth = drawn_truth(seed);
    const Deck deck = simulated_course("arizona", seed, truth, "DCA");
    const AllocationScreen screen(deck, stations_of(deck));
    const SchemeCode t = *SchemeCode::parse(truth);
    if (screen.screen(t).singular) continue;  // the truth must be determined to be tested
    std::string failure;
    const auto rule = make_confidence_rule(deck, screen, 0.05, 0, failure);
    REQUIRE(rule);
    const bool in = in_confidence_set(deck, screen, *rule, t);
    // The decision agrees with the rigorous F-test computed here.
    const AdjustmentResult exact = adjust(scheme_deck(deck, t));
    REQUIRE(exact.converged);
    CHECK(in == !rejected_by_hand(rule->finest_vtpv, rule->finest_df, exact.vtpv,
                                  exact.degrees_of_freedom, 0.05));
    outside += in ? 0 : 1;
    ++decks;
  }
  WARN("the truth outside the set in " << outside << " of " << decks << " decks");
  CHECK(outside <= 6);
}

TEST_CASE("SEARCH says whether its best is in the confidence set, by the exact F-test",
          "[confidence-set]") {
  const Deck deck = simulated_course("arizona", 5, "DCBFEADBC", "DCA");
  const AllocationScreen screen(deck, stations_of(deck));
  SearchRequest request;
  request.exact = 0;
  const AllocationSearch search = run_allocation_search(deck, screen, request);
  REQUIRE(search.best);
  REQUIRE(search.best_in_confidence_set);
  const SchemeCode best = search.ranking[*search.best].scheme;
  const AdjustmentResult f = adjust(scheme_deck(deck, *SchemeCode::parse("AAAAAAAAA")));
  const AdjustmentResult b = adjust(scheme_deck(deck, best));
  REQUIRE((f.converged && b.converged));
  REQUIRE(search.best_test);
  CHECK_FALSE(search.best_test_screened);
  CHECK(*search.best_in_confidence_set ==
        !rejected_by_hand(f.vtpv, f.degrees_of_freedom, b.vtpv, b.degrees_of_freedom, 0.05));
  CHECK(search.best_test->statistic ==
        Approx(((b.vtpv - f.vtpv) / (b.degrees_of_freedom - f.degrees_of_freedom)) /
               (f.vtpv / f.degrees_of_freedom))
            .epsilon(1e-9));
}

TEST_CASE("the study marks the schemes in the confidence set of its own finest scheme",
          "[confidence-set]") {
  Deck deck = simulated_course("arizona", 9, "DCBFEADBC", "DCA");
  for (const char* code : {"AAA", "BBB", "DCA", "FFF", "DCBFEADBC"})
    deck.study.push_back(*SchemeCode::parse(code));
  const Study study = run_study(deck, 1);
  REQUIRE(study.finest);
  CHECK(study.rows[*study.finest].code == "AAA");
  REQUIRE(study.in_confidence_set.size() == study.rows.size());
  const StudyRow& fine = study.rows[*study.finest];
  for (std::size_t i = 0; i < study.rows.size(); ++i) {
    const StudyRow& r = study.rows[i];
    INFO(r.code);
    REQUIRE(study.in_confidence_set[i]);  // every scheme is a constraint of AAA
    if (i == *study.finest) {
      CHECK(*study.in_confidence_set[i]);
      continue;
    }
    CHECK(*study.in_confidence_set[i] == !rejected_by_hand(fine.vtpv, fine.degrees_of_freedom,
                                                           r.vtpv, r.degrees_of_freedom, 0.05));
  }
}

namespace {

/// The body of the first ```sh block of the README after `marker`.
std::string readme_sh_block(const std::string& marker, std::size_t which = 0) {
  const std::string readme = test::read_file(fs::path(INERTC_SOURCE_DIR) / "README.md");
  std::size_t at = readme.find(marker);
  REQUIRE(at != std::string::npos);
  for (std::size_t k = 0;; ++k) {
    at = readme.find("```sh\n", at);
    REQUIRE(at != std::string::npos);
    const std::size_t end = readme.find("```\n", at + 6);
    REQUIRE(end != std::string::npos);
    if (k == which) return readme.substr(at + 6, end - at - 6);
    at = end + 4;
  }
}

}  // namespace

TEST_CASE("the README's GNU parallel and Slurm recipes: 3 shards merged give the single run's set",
          "[confidence-set]") {
  if (std::system("parallel --version > /dev/null 2>&1") != 0) FAIL("GNU parallel is missing");
  Deck deck = simulated_course("tutorial", 11, "FAACABFFA", "BBB");
  const fs::path dir =
      fs::temp_directory_path() / ("inertc-confidence-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  {
    std::ofstream out(dir / "deck.dat");
    write_deck(deck, out);
  }
  deck.study_cards.push_back({"EXHAUSTIVE"});
  {
    std::ofstream out(dir / "exhaustive.dat");
    write_deck(deck, out);
  }
  const std::string exe = test::kInertcCommand;
  const std::string d = "'" + dir.string() + "'";
  // The recipe as the README gives it: one job per shard, each its table, then one merge.
  const test::ProcessResult shards = test::run_process(
      "cd " + d + " && parallel -j 3 " + exe + " --shard {}/3 deck.dat '>' shard-{}.txt ::: 1 2 3");
  REQUIRE(shards.exit_code == 0);
  const test::ProcessResult merged =
      test::run_process("cd " + d + " && " + exe +
                        " --compare shard-1.txt shard-2.txt shard-3.txt --json merged.json");
  INFO(merged.err);
  REQUIRE(merged.exit_code == 0);
  CHECK(test::has(merged.out, "CONFIDENCE SET AT ALPHA = 0.05"));
  const test::ProcessResult single =
      test::run_process("cd " + d + " && " + exe + " exhaustive.dat --json single.json");
  INFO(single.err);
  REQUIRE(single.exit_code == 0);
  // The Slurm recipe, read from the README and run as a job array of 3 tasks would (no cluster
  // here: sbatch's part is to start shard.sh once per task with these two variables set, in the
  // submission directory, with inertc on the PATH). Its tables must be the GNU parallel ones,
  // byte for byte, and the merge its --wrap gives must print the same listing.
  const std::string job = readme_sh_block("as a Slurm job array");
  REQUIRE(test::has(job, "SLURM_ARRAY_TASK_ID"));
  const std::string merge = readme_sh_block("as a Slurm job array", 1);
  const std::size_t wrap = merge.find("--wrap '");
  REQUIRE(wrap != std::string::npos);
  const std::string merge_command = merge.substr(wrap + 8, merge.find('\'', wrap + 8) - (wrap + 8));
  REQUIRE(test::has(merge_command, "--compare"));
  fs::create_directories(dir / "slurm" / "bin");
  fs::create_symlink(fs::absolute(INERTC_EXE), dir / "slurm" / "bin" / "inertc");
  fs::copy_file(dir / "deck.dat", dir / "slurm" / "deck.dat");
  {
    std::ofstream out(dir / "slurm" / "shard.sh");
    out << job;
  }
  const std::string s = "'" + (dir / "slurm").string() + "'";
  const std::string path = "PATH=" + s + "/bin:\"$PATH\" SOURCE_DATE_EPOCH=0 ";
  for (int task = 1; task <= 3; ++task) {
    const test::ProcessResult run = test::run_process(
        "cd " + s + " && " + path + "SLURM_ARRAY_TASK_ID=" + std::to_string(task) +
        " SLURM_ARRAY_TASK_COUNT=3 sh shard.sh");
    INFO(run.err);
    REQUIRE(run.exit_code == 0);
    const std::string name = "shard-" + std::to_string(task) + ".txt";
    CHECK(test::read_file(dir / "slurm" / name) == test::read_file(dir / name));
  }
  const test::ProcessResult slurm_merge =
      test::run_process("cd " + s + " && (" + path + merge_command + ")");
  INFO(slurm_merge.err);
  REQUIRE(slurm_merge.exit_code == 0);
  const test::ProcessResult parallel_merge =
      test::run_process("cd " + d + " && SOURCE_DATE_EPOCH=0 " + exe +
                        " --compare shard-1.txt shard-2.txt shard-3.txt");
  REQUIRE(parallel_merge.exit_code == 0);
  CHECK(test::read_file(dir / "slurm" / "search.txt") == parallel_merge.out);

  const auto a =
      nlohmann::json::parse(test::read_file(dir / "merged.json")).at("search").at("confidence_set");
  const auto b =
      nlohmann::json::parse(test::read_file(dir / "single.json")).at("search").at("confidence_set");
  fs::remove_all(dir);
  REQUIRE(a.at("count").get<std::uint64_t>() > 0);
  CHECK(a.at("count") == b.at("count"));
  CHECK(a.at("preferred") == b.at("preferred"));
  CHECK(a.at("letters") == b.at("letters"));
  CHECK(a.at("truncated") == b.at("truncated"));
  const auto& sa = a.at("schemes");
  const auto& sb = b.at("schemes");
  REQUIRE(sa.size() == sb.size());
  std::size_t differ = 0;
  for (std::size_t i = 0; i < sa.size(); ++i) differ += sa[i] != sb[i] ? 1 : 0;
  CHECK(differ == 0);  // member for member
  REQUIRE(a.at("parsimonious").size() == b.at("parsimonious").size());
  for (std::size_t i = 0; i < a.at("parsimonious").size(); ++i) {
    CHECK(a.at("parsimonious")[i].at("code") == b.at("parsimonious")[i].at("code"));
    CHECK(a.at("parsimonious")[i].at("exact_vtpv") == b.at("parsimonious")[i].at("exact_vtpv"));
  }

  // The single run's listing says what its JSON says: the summary page's line and 9 x 6 table,
  // section 11's members and preferred, the parsimonious table's codes in order. A category's
  // word is counted here from the table: one letter with members is DECIDED, more are OPEN.
  const std::string count = std::to_string(b.at("count").get<std::uint64_t>());
  const std::string preferred = b.at("preferred").get<std::string>();
  CHECK(test::has(single.out, "CONFIDENCE SET OF THE ALLOCATION (ALPHA = 0.05): " + count +
                                  " SCHEMES, PREFERRED " + preferred));
  CHECK(test::has(single.out,
                  "MEMBERS: " + count +
                      "   PREFERRED (FEWEST PARAMETERS, THEN THE SMALLER VTPV): " + preferred));
  REQUIRE(b.at("letters").size() == 9);
  for (const auto& row : b.at("letters")) {
    const std::string category = row.at("category").get<std::string>();
    std::string line = "   " + category + std::string(4 - category.size(), ' ');
    std::vector<char> with_members;
    for (const char* letter : {"A", "B", "C", "D", "E", "F"}) {
      const std::string n = std::to_string(row.at(letter).get<std::uint64_t>());
      line += std::string(11 - n.size(), ' ') + n;
      if (row.at(letter).get<std::uint64_t>() > 0) with_members.push_back(letter[0]);
    }
    line += with_members.size() == 1
                ? std::string("   DECIDED: ") + with_members.front()
                : "   OPEN: " + std::to_string(with_members.size()) + " LETTERS";
    INFO(line);
    CHECK(test::has(single.out, line + "\n"));
  }
  std::size_t at = single.out.find("THE 20 MOST PARSIMONIOUS MEMBERS, PREFERRED FIRST");
  REQUIRE(at != std::string::npos);
  for (const auto& member : b.at("parsimonious")) {
    at = single.out.find(" " + member.at("code").get<std::string>() + " ", at);
    INFO(member.at("code"));
    REQUIRE(at != std::string::npos);  // present, and after the one before it
  }
}

TEST_CASE("EXHAUSTIVE decides as the exact F-test the schemes the probes' allowance misjudged",
          "[confidence-set]") {
  // The tutorial deck, where the screen errs by up to 2e-3 near the bound against the probes'
  // allowance of 3.5e-4: schemes whose screened V'PV lies beyond that allowance on the wrong
  // side of the bound were decided by the screen alone, and wrongly (e.g. AFBACBBAF: screened
  // 1.4e-3 above the bound, exact below it). Every sampled scheme near the bound is adjusted
  // rigorously here and its F-test written out; the set must agree with each.
  const Deck deck = read_deck(test::read_file(fs::path(INERTC_DATA_DIR) / "tutorial.dat"));
  const AllocationScreen screen(deck, stations_of(deck));
  std::string failure;
  const auto probes = make_confidence_rule(deck, screen, 0.05, 0, failure);
  REQUIRE(probes);
  const AllocationSearch search = exhaustive_search(deck, screen);
  REQUIRE(search.confidence_set);
  const ConfidenceSet& set = *search.confidence_set;
  const std::set<std::uint32_t> members(set.members.begin(), set.members.end());
  const AdjustmentResult finest = adjust(scheme_deck(deck, *SchemeCode::parse("AAAAAAAAA")));
  REQUIRE(finest.converged);
  // Schemes the probes' rule decides by the screen alone, within 2e-3 of the bound: every
  // 80th of them in index order.
  std::vector<SchemeCode> near;
  std::uint64_t seen = 0;
  screen.screen_all({}, [&](const ScreenedScheme& s) {
    if (s.singular || s.degrees_of_freedom <= probes->finest_df) return;
    const double r = s.vtpv / probes->bound[static_cast<std::size_t>(s.degrees_of_freedom)] - 1;
    if (std::abs(r) > probes->screen_error && std::abs(r) < 2e-3 && seen++ % 80 == 0)
      near.push_back(s.scheme);
  });
  int misjudged = 0;
  for (const SchemeCode& scheme : near) {
    // V'PV only: the residuals' statistics do not change it.
    const AdjustmentResult r =
        adjust(scheme_deck(deck, scheme), {.observation_statistics = false, .covariances = false});
    REQUIRE(r.converged);
    const bool inside = !rejected_by_hand(finest.vtpv, finest.degrees_of_freedom, r.vtpv,
                                          r.degrees_of_freedom, 0.05);
    const ScreenedScheme s = screen.screen(scheme);
    misjudged += (probes->screened(s.degrees_of_freedom, s.vtpv) ==
                  ConfidenceRule::Verdict::Inside) != inside
                     ? 1
                     : 0;
    INFO(nine_letter_code(scheme) << " screened " << s.vtpv << " exact " << r.vtpv << " DF "
                                  << r.degrees_of_freedom);
    CHECK(inside == (members.count(static_cast<std::uint32_t>(search_index(scheme))) == 1));
    CHECK(inside == in_confidence_set(deck, screen, *probes, scheme));
  }
  WARN(near.size() << " schemes near the bound checked; the probes' allowance "
                   << probes->screen_error << " misjudged " << misjudged << "; EXHAUSTIVE's "
                   << set.rule.screen_error << ", largest error seen " << set.largest_error);
  // The old rule's defect is present in the sample, and the widened allowance covers what the
  // adjustments measured.
  CHECK(misjudged > 0);
  CHECK(set.largest_error <= set.rule.screen_error);
  // AFBACBBAF, the first found: the screen puts it out, its rigorous adjustment in.
  const SchemeCode afbac = *SchemeCode::parse("AFBACBBAF");
  const AdjustmentResult a = adjust(scheme_deck(deck, afbac));
  REQUIRE(a.converged);
  const ScreenedScheme sa = screen.screen(afbac);
  CHECK(probes->screened(sa.degrees_of_freedom, sa.vtpv) == ConfidenceRule::Verdict::Outside);
  CHECK_FALSE(
      rejected_by_hand(finest.vtpv, finest.degrees_of_freedom, a.vtpv, a.degrees_of_freedom, 0.05));
  CHECK(members.count(static_cast<std::uint32_t>(search_index(afbac))) == 1);
}
