// The allocation study against the thesis and against simulated truths:
// --compare on Appendix 1 reproduces Appendices 2 and 3; the Arizona study's degrees of freedom
// follow Appendix 1; on decks simulated with truth DCA the preferred allocation is DCA.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "inertc/deck/deck_reader.hpp"
#include "inertc/simulator/simulator.hpp"
#include "inertc/study/study.hpp"
#include "support/numeric_text.hpp"
#include "support/run_in_process.hpp"
#include "support/thesis_tables.hpp"
#include "support/truth_decks.hpp"

using inertc::test::json_request;
using inertc::test::lines_of;
using inertc::test::read_file;
using inertc::test::run_in_process;
using inertc::test::run_process;

namespace {

using inertc::test::kExe;

using inertc::test::arizona_study_deck;

std::vector<inertc::SchemeCode> schemes(std::initializer_list<const char*> codes) {
  std::vector<inertc::SchemeCode> out;
  for (const char* c : codes) out.push_back(*inertc::SchemeCode::parse(c));
  return out;
}

}  // namespace

TEST_CASE("inertc --compare on Appendix 1 reproduces the 432 probabilities of Appendices 2 and 3",
          "[study][thesis]") {
  const auto json_path = std::filesystem::temp_directory_path() / "inertc_compare_appendix1.json";
  const auto run = run_process("SOURCE_DATE_EPOCH=0 " + kExe +
                               " --compare '" INERTC_TEST_DATA_DIR "/appendix1.txt' --json '" +
                               json_path.string() + "'");
  REQUIRE(run.exit_code == 0);
  CHECK(run.out.find("11. ALLOCATION STUDY") != std::string::npos);
  CHECK(run.out.find("APPENDIX 3 TABLE 3") != std::string::npos);
  const auto json = nlohmann::json::parse(read_file(json_path));
  std::filesystem::remove(json_path);
  std::map<std::pair<std::string, std::string>, double> probability;
  for (const auto& t : json["study"]["f_tests"])
    probability[{t["fine"].get<std::string>(), t["coarse"].get<std::string>()}] =
        t["probability"].get<double>();

  int cells = 0;
  for (const char* file : {"appendix2.txt", "appendix3.txt"})
    for (const inertc::test::FTestCell& cell : inertc::test::read_ftest_appendix(file)) {
      INFO(file << " table " << cell.table << " " << cell.fine << " : " << cell.coarse);
      const auto found = probability.find({cell.fine, cell.coarse});
      REQUIRE(found != probability.end());
      CHECK(found->second == Approx(cell.probability).margin(0.001));
      ++cells;
    }
  CHECK(cells == 432);
}

TEST_CASE("inertc --compare: a bad table is exit 2 with line and column, a missing one 64",
          "[study]") {
  const auto path = std::filesystem::temp_directory_path() / "inertc_compare_bad.txt";
  {
    std::ofstream out(path);
    out << "AAA 954 3.09\nBAA nine 3.18\n";
  }
  const auto bad = run_process(kExe + " --compare '" + path.string() + "'");
  std::filesystem::remove(path);
  CHECK(bad.exit_code == 2);
  CHECK(bad.err.find("line 2, column 5") != std::string::npos);
  CHECK(run_process(kExe + " --compare /nonexistent/table.txt").exit_code == 64);
  CHECK(run_process(kExe + " --compare x.txt deck.dat").exit_code == 64);
}

TEST_CASE("Arizona study (ALL96): DF(scheme) - DF(FFF) as in Appendix 1", "[study][thesis]") {
  const inertc::Deck deck = arizona_study_deck();
  REQUIRE(deck.study.size() == 96);
  const inertc::Study study = inertc::run_study(deck);
  std::map<std::string, int> df;
  for (const inertc::StudyRow& row : study.rows) {
    INFO(row.code << ": " << row.failure);
    CHECK_FALSE(row.failed);
    df[row.code] = row.degrees_of_freedom;
  }
  const auto thesis = inertc::test::read_appendix1();
  REQUIRE(thesis.size() == 96);
  int thesis_fff = 0;
  for (const auto& r : thesis)
    if (r.code == "FFF") thesis_fff = r.df;
  REQUIRE(df.count("FFF") == 1);
  for (const auto& r : thesis) {
    INFO(r.code);
    REQUIRE(df.count(r.code) == 1);
    CHECK(df[r.code] - df["FFF"] == r.df - thesis_fff);
  }
  // Every printed cell of Appendices 2 and 3 is a nested pair on this network too.
  for (const inertc::FTestTable& table : study.tables)
    for (const auto& cells : table.cells)
      for (const inertc::FTestCell& cell : cells)
        CHECK(cell.status == inertc::FTestCell::Status::Tested);
}

TEST_CASE("run_study: the same rows whatever the number of threads", "[study]") {
  inertc::Deck deck = arizona_study_deck();
  deck.study = schemes({"AAA", "DCA", "FFF", "BDB", "CCE"});
  const inertc::Study one = inertc::run_study(deck, 1);
  const inertc::Study two = inertc::run_study(deck, 2);
  REQUIRE(one.rows.size() == two.rows.size());
  for (std::size_t i = 0; i < one.rows.size(); ++i) {
    CHECK(one.rows[i].code == two.rows[i].code);
    CHECK(one.rows[i].vtpv == two.rows[i].vtpv);
    CHECK(one.rows[i].min_shift->shift == two.rows[i].min_shift->shift);
  }
  CHECK(one.comparisons.size() == two.comparisons.size());
}

TEST_CASE("run_study: a scheme whose adjustment fails is reported with the reason", "[study]") {
  inertc::Deck deck = arizona_study_deck();
  deck.options.max_iterations = 1;  // every scheme needs two or more Gauss-Newton iterations
  deck.study = schemes({"AAA", "DCA"});
  const inertc::Study study = inertc::run_study(deck);
  REQUIRE(study.rows.size() == 2);
  for (const inertc::StudyRow& row : study.rows) {
    CHECK(row.failed);
    CHECK(row.failure.find("did not converge") != std::string::npos);
  }
  CHECK(study.comparisons.empty());
  CHECK_FALSE(study.preferred.scheme);
}

// Ten simulated surveys of the Arizona course whose truth is DCA (scale per day, misalignment
// per direction per day, drift per leg), seeds 1-10. The schemes: every scheme one group away
// from AAA and from DCA (30). The rule only ever compares the current scheme's one-group
// coarsenings and the finest scheme, so on a path AAA -> DAA -> DCA these are all the schemes it
// looks at, and the ones it would turn to if a test went the other way; with ALL216 the ten
// seeds give the same choices (checked when the rule was written), at seven times the run time.
TEST_CASE("Simulated decks with truth DCA: the preferred allocation is DCA", "[study][sim]") {
  const auto list = schemes({"AAA", "BAA", "CAA", "DAA", "EAA", "FAA", "ABA", "ACA", "ADA", "AEA",
                             "AFA", "AAB", "AAC", "AAD", "AAE", "AAF", "BCA", "CCA", "DCA", "ECA",
                             "FCA", "DBA", "DDA", "DEA", "DFA", "DCB", "DCC", "DCD", "DCE", "DCF"});
  int found = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    inertc::SimulationOptions options;
    options.truth_scheme = *inertc::SchemeCode::parse("DCA");
    options.seed = seed;
    options.deck_scheme = "DCA";
    inertc::Deck deck = inertc::simulate(options).deck;
    deck.study = list;
    const inertc::Study study = inertc::run_study(deck);
    REQUIRE(study.preferred.scheme);
    const std::string preferred = study.rows[*study.preferred.scheme].code;
    bool indistinguishable = false;
    for (std::size_t i : study.preferred.indistinguishable)
      indistinguishable = indistinguishable || study.rows[i].code == "DCA";
    UNSCOPED_INFO("seed " << seed << ": preferred " << preferred
                          << (indistinguishable ? ", DCA indistinguishable" : ""));
    if (preferred == "DCA" || indistinguishable) ++found;
  }
  CHECK(found >= 9);
}

TEST_CASE("inertc on the Arizona study deck: section 11 and the study JSON", "[study]") {
  const auto json_path = std::filesystem::temp_directory_path() / "inertc_arizona_study.json";
  const auto run = run_in_process(read_file(std::string(INERTC_DATA_DIR) + "/arizona-study.dat"),
                                  json_request(json_path.string()));
  REQUIRE(run.exit_code == 0);
  const auto json = nlohmann::json::parse(read_file(json_path));
  std::filesystem::remove(json_path);
  const auto& study = json["study"];
  REQUIRE(study["schemes"].size() == 96);
  CHECK(run.out.find("11. ALLOCATION STUDY") != std::string::npos);
  CHECK(run.out.find("ADJUSTMENTS RUN                                   97") != std::string::npos);
  // Every scheme of the JSON has its Appendix 1 line in the listing, with its DF.
  for (const auto& s : study["schemes"]) {
    const std::string code = s["scheme"].get<std::string>();
    INFO(code);
    CHECK(s["chi_square_accepted"].is_boolean());
    CHECK(s["min_ratio_shift"].get<double>() > 0.0);
    CHECK(run.out.find(" " + code + " ") != std::string::npos);
  }
  // Each F-test of the JSON is the statistic of §3.3.1 on the two schemes' V'PV and DF.
  std::map<std::string, std::pair<double, int>> fit;
  for (const auto& s : study["schemes"])
    fit[s["scheme"].get<std::string>()] = {s["vtpv"].get<double>(),
                                           s["degrees_of_freedom"].get<int>()};
  for (const auto& t : study["f_tests"]) {
    const auto [v1, d1] = fit.at(t["fine"].get<std::string>());
    const auto [v2, d2] = fit.at(t["coarse"].get<std::string>());
    CHECK(t["statistic"].get<double>() == Approx(((v2 - v1) / (d2 - d1)) / (v1 / d1)));
  }
  const std::string preferred = study["preferred"].get<std::string>();
  CHECK(run.out.find("PREFERRED ALLOCATION: " + preferred) != std::string::npos);
  // No line is a stray continuation of punctuation (a line that overflowed the page width by
  // its full stop); only the rules under headings are punctuation, and they are dashes or
  // equals signs. The preferred allocation and its reasons are in capitals like the rest.
  bool in_preferred = false;
  for (std::string line : lines_of(run.out)) {
    if (!line.empty() && line.front() == '\f') line.erase(0, 1);
    INFO(line);
    const bool rule = line.find_first_not_of(" -") == std::string::npos ||
                      line.find_first_not_of(" =") == std::string::npos;
    const bool punctuation_only =
        std::none_of(line.begin(), line.end(), [](unsigned char c) { return std::isalnum(c); });
    CHECK((rule || !punctuation_only));
    if (line.rfind(" PREFERRED ALLOCATION:", 0) == 0) in_preferred = true;
    if (in_preferred && line.empty()) in_preferred = false;
    if (in_preferred)
      CHECK(
          std::none_of(line.begin(), line.end(), [](unsigned char c) { return std::islower(c); }));
  }
}
