// Bounded resources: a deck or table past the documented 512 MiB (kMaxInputBytes) is refused
// with a message and exit 2 instead of being read until memory runs out (`inertc /dev/zero`);
// a gnuplot that never exits is killed after INERTC_GNUPLOT_TIMEOUT seconds (600 by default)
// and the plots are skipped with the reason, instead of hanging inertc for ever. Through the
// executable, each run under timeout(1) so that a hang is a failed check, not a lost test run.
#include <catch2/catch.hpp>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "inertc/program/program.hpp"
#include "support/run_process.hpp"

using inertc::test::has;
using inertc::test::run_process;

namespace {

namespace fs = std::filesystem;
using inertc::test::kExe;

std::string tutorial_path() {
  return std::string("'") + INERTC_DATA_DIR + "/tutorial.dat'";
}

/// A scratch directory, removed at the end.
struct Scratch {
  fs::path dir;
  explicit Scratch(const std::string& name) {
    dir = fs::temp_directory_path() / ("inertc-bounded-" + name + "-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  ~Scratch() { fs::remove_all(dir); }
  /// An executable shell script `name` with `body`.
  [[nodiscard]] std::string script(const std::string& name, const std::string& body) const {
    const fs::path path = dir / name;
    std::ofstream(path) << "#!/bin/sh\n" << body << '\n';
    fs::permissions(path, fs::perms::owner_all);
    return path.string();
  }
};

}  // namespace

TEST_CASE("A deck past the input limit is refused, not read until memory runs out", "[resources]") {
  // /dev/zero never ends: read up to the limit, then refused.
  const auto zero = run_process("timeout 120 " + kExe + " /dev/zero");
  INFO(zero.err);
  CHECK(zero.exit_code == 2);
  CHECK(has(zero.err,
            "inertc: the deck \"/dev/zero\" is not read: it is longer than 536870912 "
            "bytes (512 MiB), the most inertc reads"));
  CHECK(zero.out.empty());
  // Standard input the same way.
  const auto piped = run_process("sh -c \"timeout 120 " + kExe + " < /dev/zero\"");
  CHECK(piped.exit_code == 2);
  CHECK(has(piped.err, "inertc: the deck \"-\" is not read: it is longer than 536870912 bytes"));
  // A regular file is refused by its size, before it is read: a sparse file of 513 MiB.
  Scratch s("big");
  const fs::path big = s.dir / "big.dat";
  { std::ofstream(big) << "x"; }
  fs::resize_file(big, (std::uintmax_t{513}) << 20);
  const auto file = run_process("timeout 120 " + kExe + " '" + big.string() + "'");
  CHECK(file.exit_code == 2);
  CHECK(has(file.err, "is not read: it is longer than 536870912 bytes (512 MiB)"));
  const auto table = run_process("timeout 120 " + kExe + " --compare '" + big.string() + "'");
  CHECK(table.exit_code == 2);
  CHECK(has(table.err, "inertc: the table \"" + big.string() + "\" is not read: it is longer"));
}

TEST_CASE("read_stream stops at its limit", "[resources]") {
  std::istringstream exact(std::string(100, 'x'));
  const auto text = inertc::read_stream(exact, 100);
  REQUIRE(text);
  CHECK(text->size() == 100);
  std::istringstream longer(std::string(101, 'x'));
  CHECK_THROWS_AS(inertc::read_stream(longer, 100), inertc::InputTooLarge);
}

TEST_CASE("A gnuplot that never exits is killed after INERTC_GNUPLOT_TIMEOUT", "[resources]") {
  Scratch s("gnuplot");
  // One that sleeps with its output open, one that closes it first, one whose child holds it.
  for (const std::string& body :
       {std::string("exec sleep 1000"), std::string("exec >/dev/null 2>&1; exec sleep 1000"),
        std::string("sleep 1000 & wait")}) {
    INFO(body);
    const std::string fake = s.script("gnuplot-" + std::to_string(body.size()), body);
    const auto start = std::chrono::steady_clock::now();
    const auto r =
        run_process("INERTC_GNUPLOT_TIMEOUT=1 timeout 120 " + kExe + " --plots '" +
                    (s.dir / "plots").string() + "' --gnuplot '" + fake + "' " + tutorial_path());
    const auto seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start);
    INFO(r.err);
    CHECK(r.exit_code == 0);
    CHECK(seconds.count() < 60);
    CHECK(has(r.err, "had not finished after 1 s and was killed (INERTC_GNUPLOT_TIMEOUT)"));
    CHECK(has(r.out, "PLOTS SKIPPED: " + fake + " had not finished after 1 s"));
  }
}

TEST_CASE("A bad INERTC_GNUPLOT_TIMEOUT is a usage error with --plots only", "[resources]") {
  Scratch s("timeout");
  for (const std::string value : {"0", "-1", "nan", "inf", "1e7", "soon"}) {
    INFO(value);
    const auto r = run_process("INERTC_GNUPLOT_TIMEOUT=" + value + " timeout 120 " + kExe +
                               " --plots '" + (s.dir / "plots").string() + "' " + tutorial_path());
    CHECK(r.exit_code == 64);
    CHECK(has(r.err,
              "INERTC_GNUPLOT_TIMEOUT: expected the seconds gnuplot may run, a number > 0 "
              "up to 1e6, found \"" +
                  value + "\""));
    CHECK(r.out.empty());
  }
  const auto without_plots = run_process("INERTC_GNUPLOT_TIMEOUT=soon timeout 120 " + kExe +
                                         " --check " + tutorial_path());
  CHECK(without_plots.exit_code == 0);
}
