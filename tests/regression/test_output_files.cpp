// Outputs never touch inputs, and a file written is whole: every output option aimed at the
// deck (by its name, through a link, as standard input) or at a `--compare` table is a usage
// error before anything is computed, with the input unchanged byte for byte; two outputs aimed
// at one file are too; a write that fails (/dev/full) is reported, not exit 0; a file written
// replaces the old one whole (output_file.hpp). Through the executable, as a user meets it.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "inertc/report/output_file.hpp"
#include "support/run_process.hpp"

using inertc::test::has;
using inertc::test::read_file;
using inertc::test::run_process;

namespace {

namespace fs = std::filesystem;
using inertc::test::kExe;

/// A scratch directory with a copy of the tutorial deck as `deck.dat`, removed at the end.
struct Scratch {
  fs::path dir;
  fs::path deck;
  std::string deck_text;
  Scratch() {
    dir = fs::temp_directory_path() / ("inertc-output-files-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    deck = dir / "deck.dat";
    fs::copy_file(fs::path(INERTC_DATA_DIR) / "tutorial.dat", deck);
    deck_text = read_file(deck);
  }
  ~Scratch() { fs::remove_all(dir); }
  [[nodiscard]] std::string q(const fs::path& p) const {
    return std::string("'") + p.string() + "'";
  }
};

}  // namespace

TEST_CASE("An output given the deck's own path is a usage error; the deck is unchanged",
          "[outputs]") {
  Scratch s;
  fs::create_symlink(s.deck, s.dir / "link.dat");
  fs::create_hard_link(s.deck, s.dir / "hard.dat");
  for (const std::string flag : {"--json", "--bluebook", "--geojson", "--kml", "--csv", "--html"}) {
    for (const fs::path& target :
         {s.deck, s.dir / "link.dat", s.dir / "hard.dat", s.dir / "." / "deck.dat"}) {
      INFO(flag << " " << target);
      const auto r = run_process(kExe + " " + flag + " " + s.q(target) + " " + s.q(s.deck));
      CHECK(r.exit_code == 64);
      CHECK(r.out.empty());
      CHECK(has(r.err, flag + " \"" + target.string() + "\" and DECK \"" + s.deck.string() + "\""));
      CHECK(has(r.err, "an output would replace an input"));
      CHECK(read_file(s.deck) == s.deck_text);
      CHECK(fs::is_symlink(s.dir / "link.dat"));
    }
  }
  // The deck on standard input, redirected from the file that --json names.
  const auto r =
      run_process("sh -c \"" + kExe + " --json " + s.q(s.deck) + " < " + s.q(s.deck) + "\"");
  CHECK(r.exit_code == 64);
  CHECK(has(r.err, "--json \"" + s.deck.string() + "\" and standard input"));
  CHECK(read_file(s.deck) == s.deck_text);
}

TEST_CASE("An output given a --compare table's path is a usage error", "[outputs]") {
  Scratch s;
  const fs::path table = s.dir / "appendix1.txt";
  fs::copy_file(fs::path(INERTC_TEST_DATA_DIR) / "appendix1.txt", table);
  const std::string before = read_file(table);
  const auto r = run_process(kExe + " --compare " + s.q(table) + " --json " + s.q(table));
  CHECK(r.exit_code == 64);
  CHECK(has(r.err, "--json \"" + table.string() + "\" and --compare \"" + table.string() + "\""));
  CHECK(read_file(table) == before);
}

TEST_CASE("Two outputs aimed at one file are a usage error", "[outputs]") {
  Scratch s;
  const fs::path out = s.dir / "out.txt";
  // Neither exists yet: the same path once resolved.
  const auto r = run_process(kExe + " --json " + s.q(out) + " --csv " +
                             s.q(s.dir / "." / "out.txt") + " " + s.q(s.deck));
  CHECK(r.exit_code == 64);
  CHECK(has(r.err, "--json \"" + out.string() + "\" and --csv"));
  CHECK(has(r.err, "the second output would replace the first"));
  CHECK_FALSE(fs::exists(out));
  // It exists, and the second names it through a link.
  { std::ofstream(out) << "old\n"; }
  fs::create_symlink(out, s.dir / "out-link.txt");
  const auto linked = run_process(kExe + " --kml " + s.q(out) + " --geojson " +
                                  s.q(s.dir / "out-link.txt") + " " + s.q(s.deck));
  CHECK(linked.exit_code == 64);
  CHECK(has(linked.err, "--geojson \"" + (s.dir / "out-link.txt").string() + "\" and --kml \"" +
                            out.string() + "\""));
  CHECK(read_file(out) == "old\n");
  // Different files are fine, and a link is followed: the file it names is replaced, the link
  // stays.
  const auto fine = run_process(kExe + " --json " + s.q(s.dir / "out-link.txt") + " --csv " +
                                s.q(s.dir / "stations.csv") + " " + s.q(s.deck));
  CHECK(fine.exit_code == 0);
  CHECK(fs::is_symlink(s.dir / "out-link.txt"));
  CHECK(read_file(out).starts_with("{"));
  CHECK(read_file(s.dir / "stations.csv").starts_with("ssn,"));
  // No temporary file is left beside the outputs: the deck, the two outputs and the link.
  CHECK(std::distance(fs::directory_iterator(s.dir), fs::directory_iterator()) == 4);
}

TEST_CASE("An output that cannot be written is an error with a message, not exit 0", "[outputs]") {
  Scratch s;
  for (const std::string flag : {"--json", "--bluebook", "--geojson", "--kml", "--csv", "--html"}) {
    INFO(flag);
    const auto r = run_process(kExe + " " + flag + " /dev/full " + s.q(s.deck));
    CHECK(r.exit_code == 64);
    CHECK(has(r.err, "\"/dev/full\": No space left on device"));
  }
  const auto compare = run_process(kExe + " --compare '" + INERTC_TEST_DATA_DIR +
                                   "/appendix1.txt' --json /dev/full");
  CHECK(compare.exit_code == 64);
  CHECK(has(compare.err, "cannot write the JSON file \"/dev/full\": No space left on device"));
}

TEST_CASE("write_output_file replaces a file whole, or leaves it as it was", "[outputs]") {
  Scratch s;
  const fs::path file = s.dir / "out.json";
  CHECK_FALSE(inertc::write_output_file(file.string(), "first\n"));
  CHECK(read_file(file) == "first\n");
  CHECK_FALSE(inertc::write_output_file(file.string(), "second\n"));
  CHECK(read_file(file) == "second\n");
  // A directory that does not exist: the reason, and nothing written.
  const auto missing = inertc::write_output_file((s.dir / "no" / "out.json").string(), "x");
  REQUIRE(missing);
  CHECK(has(*missing, "No such file or directory"));
  // A directory as the target: refused, the directory untouched.
  const auto directory = inertc::write_output_file(s.dir.string(), "x");
  REQUIRE(directory);
  CHECK(fs::is_directory(s.dir));
  CHECK(read_file(file) == "second\n");
}

TEST_CASE("inertc-sim reports a deck or a truth file that cannot be written", "[outputs]") {
  const std::string sim = std::string("'") + INERTC_SIM_EXE + "' --course tutorial";
  // Standard output on /dev/full: it used to exit 1 without a word.
  const auto deck = run_process("sh -c \"" + sim + " > /dev/full\"");
  // An output that cannot be written is a usage error (64), as in inertc.
  CHECK(deck.exit_code == 64);
  CHECK(has(deck.err, "inertc-sim: cannot write the deck to standard output"));
  // The truth JSON on /dev/full: checked once the file is closed, so that its last bytes count;
  // the system's reason is said (ENOSPC).
  const auto truth = run_process(sim + " --truth /dev/full");
  CHECK(truth.exit_code == 64);
  CHECK(has(truth.err,
            "inertc-sim: cannot write the truth file \"/dev/full\": No space left on device"));
}

TEST_CASE("Output options that --check, --shard and --compare would not write are refused",
          "[outputs]") {
  // They used to ignore them: no file, and exit 0. Refused before anything is read.
  const Scratch s;
  const std::string deck = " '" + s.deck.string() + "'";
  const std::string file = " '" + (s.dir / "out").string() + "'";
  for (const std::string output :
       {"--json", "--bluebook", "--geojson", "--kml", "--csv", "--html", "--plots"}) {
    INFO(output);
    const auto check = run_process(kExe + " --check " + output + file + deck);
    CHECK(check.exit_code == 64);
    CHECK(has(check.err, "give one of --check and " + output));
    CHECK(check.out.empty());
    const auto shard = run_process(kExe + " --shard 1/1000 " + output + file + deck);
    CHECK(shard.exit_code == 64);
    CHECK(has(shard.err, "give one of --shard and " + output));
    CHECK(shard.out.empty());
    CHECK_FALSE(fs::exists(s.dir / "out"));
  }
  for (const std::string output :
       {"--bluebook", "--geojson", "--kml", "--csv", "--html", "--plots"}) {
    INFO(output);
    const auto compare = run_process(kExe + " --compare '" + INERTC_TEST_DATA_DIR +
                                     "/appendix1.txt' " + output + file);
    CHECK(compare.exit_code == 64);
    CHECK(has(compare.err, "give one of --compare and " + output));
  }
  // --crs projects the adjusted positions: none with --check, --shard, --compare or --plan
  // (maps' note: it was silently ignored with them).
  for (const std::string use : {"--check", "--shard 1/1000", "--plan"}) {
    INFO(use);
    const auto r = run_process(kExe + " " + use + " --crs EPSG:26912" + deck);
    CHECK(r.exit_code == 64);
    CHECK(has(r.err, "--crs"));
    CHECK(r.out.empty());
  }
  const auto crs = run_process(kExe + " --compare '" + INERTC_TEST_DATA_DIR +
                               "/appendix1.txt' --crs EPSG:26912");
  CHECK(crs.exit_code == 64);
  CHECK(has(crs.err, "give one of --compare and --crs"));
  // --gnuplot names the gnuplot --plots runs: without --plots it was ignored, exit 0 and no
  // figures. Now refused, naming both; with --plots it is taken.
  const std::vector<std::string> uses = {"", "--check ",
                                         "--json '" + (s.dir / "j.json").string() + "' "};
  for (const std::string& use : uses) {
    INFO(use);
    const auto r = run_process(kExe + " " + use + "--gnuplot /nonexistent/gnuplot" + deck);
    CHECK(r.exit_code == 64);
    CHECK(has(r.err,
              "--gnuplot names the gnuplot that --plots runs: without --plots nothing is "
              "drawn; give --plots DIR too, or leave --gnuplot out"));
    CHECK(r.out.empty());
  }
  CHECK_FALSE(fs::exists(s.dir / "j.json"));
  const auto plots =
      run_process(kExe + " --check --gnuplot /nonexistent/gnuplot --plots" + file + deck);
  CHECK(plots.exit_code == 64);
  CHECK(has(plots.err, "give one of --check and --plots"));  // the plots' own refusal
  // --compare --json is written, as before.
  const auto json =
      run_process(kExe + " --compare '" + INERTC_TEST_DATA_DIR + "/appendix1.txt' --json" + file);
  CHECK(json.exit_code == 0);
  CHECK(fs::exists(s.dir / "out"));
}
