// --progress (README, the options of `inertc`): one line per phase on standard error, in the order
// the run makes them, with the seconds elapsed; the listing the same with it as without; off when
// standard error is not a terminal, on when it is, and --quiet silences it.
#include <catch2/catch.hpp>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "inertc/adjustment/adjustment.hpp"
#include "inertc/deck/deck_reader.hpp"
#include "inertc/program/program.hpp"
#include "inertc/quality/data_snooping.hpp"
#include "support/deck_edits.hpp"
#include "support/run_in_process.hpp"
#include "support/run_process.hpp"

using inertc::test::has;
using inertc::test::read_file;
using inertc::test::run_in_process;
using inertc::test::run_process;

namespace {

using inertc::test::kExe;

// The phases a run reports, in order, heard by a receiver that keeps them.
struct Heard {
  std::vector<std::string> phases;
  [[nodiscard]] inertc::ProgressSink sink() {
    return [this](const std::string& phase) { phases.push_back(phase); };
  }
  // The index of the first phase from `from` on that begins with `start`; phases.size() if none.
  [[nodiscard]] std::size_t find(const std::string& start, std::size_t from = 0) const {
    for (std::size_t i = from; i < phases.size(); ++i)
      if (phases[i].rfind(start, 0) == 0) return i;
    return phases.size();
  }
  [[nodiscard]] std::size_t count(const std::string& start) const {
    std::size_t n = 0;
    for (const std::string& p : phases) n += p.rfind(start, 0) == 0 ? 1 : 0;
    return n;
  }
};

// `value` to four significant digits, as printf's %.4g writes it.
std::string four_digits(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", value);
  return text;
}

std::string deck_text(const char* name) {
  return read_file(std::string(INERTC_DATA_DIR) + "/" + name);
}

}  // namespace

TEST_CASE("The phases of a run are reported in the order it makes them", "[progress]") {
  const std::string text = deck_text("tutorial.dat");
  // What the phases must say, from the deck and an adjustment made here without a receiver.
  const inertc::Deck deck = inertc::read_deck(text);
  const inertc::AdjustmentResult adjusted = inertc::adjust(deck);
  REQUIRE(adjusted.converged);
  const int iterations = static_cast<int>(adjusted.iterations.size());
  const int maxiter = deck.options.max_iterations;
  REQUIRE(iterations >= 2);

  Heard heard;
  inertc::AdjustmentRequest request;
  request.progress = heard.sink();
  const auto run = run_in_process(text, request);
  REQUIRE(run.exit_code == 0);
  const auto& p = heard.phases;
  INFO(inertc::test::joined(p));

  CHECK(p.front().rfind("reading the deck (" + std::to_string(text.size()) + " bytes", 0) == 0);
  const std::size_t checking = heard.find("checking the deck");
  const std::size_t adjustment =
      heard.find("adjustment: " + std::to_string(deck.network.stations.size()) + " stations, " +
                 std::to_string(deck.network.legs.size()) + " legs");
  const std::size_t ordering =
      heard.find("ordering " + std::to_string(adjusted.unknown_count()) + " unknowns (ORDER=");
  CHECK(checking < adjustment);
  CHECK(adjustment < ordering);
  // One line per Gauss-Newton iteration, numbered, each after the ordering; from the second
  // on with the correction of the one before (IterationRecord, made above).
  std::size_t at = ordering;
  for (int k = 1; k <= iterations; ++k) {
    const std::string words =
        "iteration " + std::to_string(k) + " of " + std::to_string(maxiter) + " (MAXITER)";
    const std::size_t line = heard.find(words, at);
    REQUIRE(line < p.size());
    if (k > 1)
      CHECK(has(p[line],
                "up to " + four_digits(adjusted.iterations[k - 2].largest_correction) + " m"));
    at = line;
  }
  CHECK(heard.count("iteration ") == static_cast<std::size_t>(iterations));
  const std::size_t covariances = heard.find("covariances:", at);
  const std::size_t tests = heard.find("reading tests:", covariances);
  const std::size_t round = heard.find("data snooping round 1 ", tests);
  const std::size_t accuracy = heard.find("accuracy:", round);
  const std::size_t listing = heard.find("writing the listing", accuracy);
  CHECK(covariances < p.size());
  CHECK(tests < p.size());
  CHECK(round < p.size());
  CHECK(accuracy < p.size());
  CHECK(listing < p.size());
  CHECK(p.back() == "done: exit status 0");

  // The listing does not depend on whether anyone listens.
  CHECK(run.out == run_in_process(text).out);
}

TEST_CASE("Each round of data snooping is reported", "[progress]") {
  // At the per-reading level data/arizona.dat names suspects (test_data_snooping.cpp): as
  // many rounds begin as suspects are found, and one more, which finds none.
  const std::string text =
      inertc::test::with_options(deck_text("arizona.dat"), "SNOOPLEVEL=READING");
  const inertc::Deck deck = inertc::read_deck(text);
  const inertc::AdjustmentResult adjusted = inertc::adjust(deck);
  const inertc::SnoopingResult snooped = inertc::snoop(deck, adjusted);
  const std::size_t suspects = snooped.suspects.size();
  REQUIRE(suspects >= 1);
  REQUIRE(static_cast<int>(suspects) < snooped.suspect_limit);

  Heard heard;
  inertc::AdjustmentRequest request;
  request.progress = heard.sink();
  REQUIRE(run_in_process(text, request).exit_code == 0);
  INFO(inertc::test::joined(heard.phases));
  std::size_t at = 0;
  for (std::size_t r = 1; r <= suspects + 1; ++r) {
    at = heard.find("data snooping round " + std::to_string(r) + " (at most " +
                        std::to_string(snooped.suspect_limit) + " suspects)",
                    at);
    CHECK(at < heard.phases.size());
  }
  CHECK(heard.count("data snooping round " + std::to_string(suspects + 2) + " ") == 0);
  // The rounds end with the adjustment without the suspects.
  CHECK(heard.find("data snooping: the adjustment without the " + std::to_string(suspects) +
                   " suspect readings") < heard.phases.size());
}

TEST_CASE("A progress line carries the seconds elapsed and the phase", "[progress]") {
  std::ostringstream err;
  double now = 0.0;
  const inertc::ProgressSink sink = inertc::progress_printer(err, [&now] { return now; });
  sink("reading the deck");
  now = 12.345;
  sink("iteration 2 of 10 (MAXITER)");
  now = 4321.06;
  sink("done: exit status 0");
  CHECK(err.str() ==
        "inertc:      0.0 s  reading the deck\n"
        "inertc:     12.3 s  iteration 2 of 10 (MAXITER)\n"
        "inertc:   4321.1 s  done: exit status 0\n");
}

TEST_CASE("Progress lines from several threads do not mix", "[progress]") {
  std::ostringstream err;
  const inertc::ProgressSink sink = inertc::progress_printer(err, [] { return 1.0; });
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&sink, t] {
      for (int i = 0; i < 500; ++i)
        sink("thread " + std::to_string(t) + " phase " + std::to_string(i));
    });
  for (std::thread& t : threads) t.join();
  const std::regex line(R"(inertc:      1\.0 s  thread [0-3] phase [0-9]+)");
  std::istringstream in(err.str());
  int lines = 0;
  for (std::string l; std::getline(in, l); ++lines) CHECK(std::regex_match(l, line));
  CHECK(lines == 2000);
}

TEST_CASE("inertc --progress writes the phases to standard error only", "[progress][cli]") {
  const std::string deck = std::string(INERTC_DATA_DIR) + "/tutorial.dat";
  const auto plain = run_process("SOURCE_DATE_EPOCH=0 " + kExe + " '" + deck + "'", "");
  const auto shown = run_process("SOURCE_DATE_EPOCH=0 " + kExe + " --progress '" + deck + "'", "");
  REQUIRE(plain.exit_code == 0);
  REQUIRE(shown.exit_code == 0);
  // Standard error is a pipe here, not a terminal: no progress without --progress.
  CHECK(plain.err.empty());
  CHECK(shown.out == plain.out);
  const std::regex line(R"(inertc: +[0-9]+\.[0-9] s  [a-z].*)");
  std::istringstream in(shown.err);
  int lines = 0;
  for (std::string l; std::getline(in, l); ++lines) CHECK(std::regex_match(l, line));
  CHECK(lines >= 10);
  CHECK(has(shown.err, "s  done: exit status 0\n"));

  const auto both = run_process(kExe + " --progress --quiet '" + deck + "'", "");
  CHECK(both.exit_code == 64);
  CHECK(has(both.err, "--quiet"));
  CHECK(both.out.empty());
}

TEST_CASE("On a terminal the progress is on by default, and --quiet silences it",
          "[progress][cli]") {
  // script(1) (util-linux, in every Debian) runs the command with a pseudo-terminal as its
  // standard error; the listing goes to a file.
  if (std::system("command -v script > /dev/null 2>&1") != 0) {
    WARN("no script(1): the terminal default is not checked");
    return;
  }
  const std::string deck = std::string(INERTC_DATA_DIR) + "/tutorial.dat";
  const std::string listing = std::filesystem::temp_directory_path() / "inertc-progress.lst";
  const auto on_tty = [&](const std::string& options) {
    return run_process(
        "script -qec \"" + kExe + options + " '" + deck + "' > '" + listing + "'\" /dev/null", "");
  };
  const auto shown = on_tty("");
  REQUIRE(shown.exit_code == 0);
  CHECK(has(shown.out, "iteration 1 of "));
  CHECK(has(shown.out, "done: exit status 0"));
  const auto quiet = on_tty(" --quiet");
  REQUIRE(quiet.exit_code == 0);
  CHECK_FALSE(has(quiet.out, "inertc:"));
  std::remove(listing.c_str());
}
