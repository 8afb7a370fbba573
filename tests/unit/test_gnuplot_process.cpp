// How --plots runs gnuplot (gnuplot_process.hpp), with fake programs: small shell scripts
// written into a temporary directory stand for gnuplot, so that every outcome the plots must
// report (drawn, failed with a status, not found, not runnable) is produced on purpose.
#include <stdlib.h>
#include <sys/stat.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "inertc/program/program.hpp"
#include "inertc/report/gnuplot_process.hpp"

using inertc::find_program;
using inertc::run_program;

namespace {

namespace fs = std::filesystem;

// A fresh directory, removed with everything in it at the end of the test.
class TemporaryDirectory {
 public:
  TemporaryDirectory() {
    std::string pattern = (fs::temp_directory_path() / "inertc_process_XXXXXX").string();
    REQUIRE(::mkdtemp(pattern.data()) != nullptr);
    path_ = pattern;
  }
  ~TemporaryDirectory() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  TemporaryDirectory(const TemporaryDirectory&) = delete;
  TemporaryDirectory& operator=(const TemporaryDirectory&) = delete;
  [[nodiscard]] const fs::path& path() const { return path_; }

  // Writes `dir/name` as a /bin/sh script with `body`, executable or not.
  std::string program(const std::string& name, const std::string& body, bool executable = true) {
    const fs::path file = path_ / name;
    std::ofstream(file) << "#!/bin/sh\n" << body << "\n";
    ::chmod(file.c_str(), executable ? 0755 : 0644);
    return file.string();
  }

 private:
  fs::path path_;
};

}  // namespace

TEST_CASE("find_program looks a name up on the path, a path as it is", "[gnuplot_process]") {
  CHECK(find_program("sh", "/nonexistent-dir:/bin:/usr/bin") == "/bin/sh");
  CHECK(find_program("sh", "/nonexistent-dir") == std::nullopt);
  CHECK(find_program("/bin/sh", "") == "/bin/sh");
  CHECK(find_program("/nonexistent-dir/gnuplot", "/bin") == std::nullopt);
  CHECK(find_program("", "/bin") == std::nullopt);
}

TEST_CASE("find_program: the first executable file on the path", "[gnuplot_process]") {
  TemporaryDirectory first;
  TemporaryDirectory second;
  const std::string path = first.path().string() + ":" + second.path().string();
  const std::string found = second.program("fake-gnuplot", "exit 0");
  CHECK(find_program("fake-gnuplot", path) == found);
  // Not executable: skipped, as a shell would, for the next entry of the path.
  (void)first.program("fake-gnuplot", "exit 0", false);
  CHECK(find_program("fake-gnuplot", path) == found);
  CHECK(find_program("missing-gnuplot", path) == std::nullopt);
  CHECK(find_program(first.path().string() + "/fake-gnuplot", "") == std::nullopt);
  // A directory of that name is no program.
  fs::create_directory(first.path() / "a-directory");
  CHECK(find_program("a-directory", first.path().string()) == std::nullopt);
}

TEST_CASE("run_program: arguments as given, in the directory, standard input empty",
          "[gnuplot_process]") {
  TemporaryDirectory dir;
  const std::string program = dir.program(
      "succeeds", "printf '[%s]' \"$@\"; printf '%s\\n' \"$(pwd -P)\"; cat; echo err >&2");
  const auto run = run_program(program, {"a b.gp", "it's.gp", "$HOME"}, dir.path().string());
  REQUIRE(run.has_value());
  CHECK(run->exit_status == 0);
  CHECK(run->output == "[a b.gp][it's.gp][$HOME]" + fs::canonical(dir.path()).string() + "\nerr\n");
}

TEST_CASE("run_program: a failing program's status and what it wrote", "[gnuplot_process]") {
  TemporaryDirectory dir;
  const std::string program = dir.program("exits-3",
                                          "echo 'line 1: undefined variable' >&2\n"
                                          "echo more >&2\nexit 3");
  const auto run = run_program(program, {}, dir.path().string());
  REQUIRE(run.has_value());
  CHECK(run->exit_status == 3);
  CHECK(run->output == "line 1: undefined variable\nmore\n");
}

TEST_CASE("run_program: a program that cannot be executed exits 127", "[gnuplot_process]") {
  TemporaryDirectory dir;
  const std::string not_executable = dir.program("not-executable", "exit 0", false);
  const auto refused = run_program(not_executable, {}, dir.path().string());
  REQUIRE(refused.has_value());
  CHECK(refused->exit_status == 127);
  CHECK(refused->output.empty());

  const auto missing = run_program((dir.path() / "missing").string(), {}, dir.path().string());
  REQUIRE(missing.has_value());
  CHECK(missing->exit_status == 127);

  const std::string fine = dir.program("succeeds", "exit 0");
  const auto no_directory = run_program(fine, {}, (dir.path() / "no-such-dir").string());
  REQUIRE(no_directory.has_value());
  CHECK(no_directory->exit_status == 127);
}

TEST_CASE("run_program: a program ended by a signal has no exit status", "[gnuplot_process]") {
  TemporaryDirectory dir;
  const std::string program = dir.program("killed", "echo before\nkill -KILL $$");
  const auto run = run_program(program, {}, dir.path().string());
  REQUIRE(run.has_value());
  CHECK(run->exit_status == -1);
  CHECK(run->output == "before\n");
}

TEST_CASE("the plots' gnuplot and search path come from the environment's values", "[plots]") {
  const inertc::PlotsRequest defaults;
  const inertc::PlotsRequest unset = inertc::plots_from_environment(nullptr, nullptr);
  CHECK(unset.gnuplot == defaults.gnuplot);
  CHECK(unset.search_path == defaults.search_path);
  CHECK(unset.dir.empty());
  const inertc::PlotsRequest empty = inertc::plots_from_environment("", "");
  CHECK(empty.gnuplot == "gnuplot");
  CHECK(empty.search_path == "/usr/bin:/bin");
  const inertc::PlotsRequest set =
      inertc::plots_from_environment("/opt/x/bin:/usr/bin", "/opt/x/bin/gnuplot5");
  CHECK(set.search_path == "/opt/x/bin:/usr/bin");
  CHECK(set.gnuplot == "/opt/x/bin/gnuplot5");
}
