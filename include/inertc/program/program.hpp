#pragma once
/// \file program.hpp
/// What `inertc` does with a deck once its command line is parsed: read the deck, compute its
/// results once (run_results.hpp), write the listing, the JSON and the plots from them, and
/// map the outcome to the exit status. In the library, so that main() only parses the command line
/// and so that the whole run can be tested without a process.

#include <cstddef>
#include <functional>
#include <istream>
#include <optional>
#include <ostream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "inertc/deck/command_line.hpp"
#include "inertc/report/plots.hpp"
#include "inertc/report/run_time.hpp"
#include "inertc/results/run_results.hpp"
#include "inertc/results/survey_plan.hpp"
#include "inertc/solve/progress.hpp"

namespace inertc {

// The exit statuses (kExitSuccess, kExitAdjustmentFailed, kExitDeckErrors, kExitUsage) are
// those of both programs: command_line.hpp.

/// The end of `inertc --help`: the exit statuses and where the documentation is.
inline constexpr const char* kHelpFooter =
    "Exit status: 0 success; 1 the adjustment failed (the message names the stations and\n"
    "parameters); 2 the deck has errors, or a table (each with its line and columns, no\n"
    "listing); 64 usage error (command line, a file that cannot be read or written, including\n"
    "the listing on standard output): the same scheme as inertc-sim's.\n"
    "A DECK or TABLE of - is standard input, an output FILE of - standard output (instead of\n"
    "the listing). The listing goes to standard output, messages to standard error. The\n"
    "program and its options: inertc(1), README.md; how to write a deck: inertc-deck(5),\n"
    "data/DECK-FORMAT.md (the deck guide).";

/// Which of the options that go together a command line gave.
struct CommandLineUse {
  bool compare = false;       ///< --compare TABLE
  bool deck = false;          ///< a DECK argument
  bool alpha = false;         ///< --alpha
  bool check = false;         ///< --check
  bool plan = false;          ///< --plan
  bool plan_options = false;  ///< --simulate, --errors or --seed
  bool shard = false;         ///< --shard K/N
  bool progress = false;      ///< --progress
  bool quiet = false;         ///< --quiet
  bool gnuplot = false;       ///< --gnuplot PROGRAM
  /// The output options given, by name ("--json", "--bluebook", "--geojson", "--kml",
  /// "--csv", "--html", "--plots", then "--crs", which adds to the results as they do), in
  /// that order.
  std::vector<std::string> outputs;
};

/// What is wrong with a command line that CLI11 parsed (`--compare` with a deck, `--alpha`
/// without `--compare`, `--plan` with `--check`, `--simulate` without `--plan`, an output
/// option with `--check` or `--shard`, which have no results to write, or with `--compare`
/// other than `--json`, `--gnuplot` without `--plots`, `--progress` with `--quiet`), in
/// words, naming both options;
/// nothing when it is fine. Checked after parsing so that --help shows no CLI11 relations.
[[nodiscard]] std::optional<std::string> command_line_conflict(const CommandLineUse& use);

/// The largest deck or table inertc reads, bytes (README: "Exit status"): 512 MiB, above the
/// 324 MB of the largest deck inertc-sim writes (a 1000 x 1000 grid; the 316 x 316 grid's is
/// 32 MB), so that `inertc /dev/zero` is refused instead of reading until memory runs out.
inline constexpr std::size_t kMaxInputBytes = std::size_t{512} << 20;

/// An input longer than the limit read_text_file and read_stream were given.
class InputTooLarge : public std::runtime_error {
 public:
  explicit InputTooLarge(std::size_t limit);
};

/// The whole content of a file (of standard input for "-"); nothing when it cannot be opened
/// or read (missing, no permission, a directory). Throws InputTooLarge past `limit` bytes (a
/// regular file's size is looked at before anything is read).
[[nodiscard]] std::optional<std::string> read_text_file(const std::string& path,
                                                        std::size_t limit = kMaxInputBytes);
/// The whole content of a stream; nothing when reading it fails. Throws InputTooLarge past
/// `limit` bytes, having read no more than that.
[[nodiscard]] std::optional<std::string> read_stream(std::istream& in,
                                                     std::size_t limit = kMaxInputBytes);
/// Why `path` cannot be read, in words: "it is a directory", or the system's reason
/// (strerror: "No such file or directory", "Permission denied").
[[nodiscard]] std::string unreadable_reason(const std::string& path);
/// Whether `path` names a directory (for the message of a deck that is one).
[[nodiscard]] bool is_directory(const std::string& path);

/// Where `--plots` draws and with what program; an empty `dir`: no plots.
struct PlotsRequest {
  std::string dir;
  std::string gnuplot = "gnuplot";            ///< a name looked up in `search_path`, or a path
  std::string search_path = "/usr/bin:/bin";  ///< the PATH in which to look for it
  double timeout_seconds = kGnuplotTimeoutSeconds;  ///< then gnuplot is killed (plots.hpp)
};

/// The plots' defaults from the environment's values, as the executable reads them: `path`
/// ($PATH) is where gnuplot is looked for, `gnuplot` ($INERTC_GNUPLOT) the program, `timeout`
/// ($INERTC_GNUPLOT_TIMEOUT) the seconds it may run (a number > 0 up to 1e6; else throws
/// std::invalid_argument saying so). A null or empty value keeps PlotsRequest's default. The
/// directory is left empty (not asked for).
[[nodiscard]] PlotsRequest plots_from_environment(const char* path, const char* gnuplot,
                                                  const char* timeout = nullptr);

/// The files of adjusted positions a run writes; an empty path: not asked for.
struct ExportRequest {
  std::string bluebook_path;  ///< --bluebook FILE: `*80*` cards (bluebook_writer.hpp)
  std::string geojson_path;   ///< --geojson FILE: RFC 7946 (geojson_writer.hpp)
  std::string kml_path;       ///< --kml FILE: KML 2.2 (kml_writer.hpp)
  std::string csv_path;       ///< --csv FILE: the stations (stations_csv.hpp)
  std::string html_path;      ///< --html FILE: the page for a browser (html_report.hpp)
};

/// What the command line asks of one deck.
struct AdjustmentRequest {
  bool check_only = false;  ///< --check: read and check, print sections 1, 2 and the end
  std::string json_path;    ///< --json FILE; empty: none
  PlotsRequest plots;       ///< --plots DIR
  ExportRequest exports;    ///< --bluebook, --geojson, --kml, --csv
  /// --crs EPSG:NNNN: the adjusted positions also in this projected CRS (map_datum.hpp), in
  /// section 6 and the JSON; empty: none.
  std::string crs;
  std::optional<PlanRequest> plan;  ///< --plan: plan the survey instead of adjusting it
  /// --shard K/N: screen the K-th of N slices of the 6^9 allocations (EXHAUSTIVE) and write
  /// its table (shard_table in allocation_search.hpp) to the output instead of a listing;
  /// 0/0: none.
  int shard = 0;
  int shards = 0;
  /// --progress: where the run's phases are reported (progress_printer()); empty: nowhere.
  ProgressSink progress;
  /// The threads of inertc's own pools: the study, the allocation search and each --shard, the
  /// snooping's tests and --plan's simulated surveys' (--threads N, else OMP_NUM_THREADS, else
  /// the processors of the CPU affinity, as parse_command_line resolves it); 0:
  /// available_threads(). None of them changes a result.
  unsigned threads = 0;
};

/// The receiver of --progress: writes each phase to `err` as one line, "inertc:   12.3 s
/// iteration 2 of 10 (MAXITER)", with the seconds `elapsed` gives (by default the steady
/// clock's since this call), and flushes it. Lines from several threads do not mix.
[[nodiscard]] ProgressSink progress_printer(std::ostream& err,
                                            std::function<double()> elapsed = {});

/// Whether one of the request's output files is standard output ("-"), which then holds that
/// file instead of the listing.
[[nodiscard]] bool file_on_standard_output(const AdjustmentRequest& request);

/// The process-wide settings, made once by main() before anything runs (and by the benchmarks,
/// to run as inertc runs): one solver thread on the calling thread (use_one_solver_thread); a
/// heap that keeps freed blocks of up to 32 MiB for the next factorisation instead of handing
/// them back to the kernel; and transparent huge pages for CHOLMOD's large blocks
/// (use_huge_pages). None of them changes a result. The threads of inertc's own pools are not
/// among them: they go down with the request (AdjustmentRequest::threads).
void configure_process();

/// Reads the deck `text`, then checks or adjusts it as `request` says: the listing goes to
/// `out`, messages to `err`. A deck with errors or an adjustment that fails writes nothing to
/// `out`. Returns the exit status. The calling thread solves on one solver thread while it runs
/// (OneSolverThread), whatever its caller set, so that the results do not depend on the caller;
/// nothing of the process is changed after it returns.
[[nodiscard]] int run_deck(std::string_view text, const AdjustmentRequest& request,
                           const RunTime& when, std::ostream& out, std::ostream& err);

/// What run_deck does with a deck's results once they are computed (compute_results): the
/// plots, the listing on `out`, the JSON file, messages on `err`; all of them only print
/// `results`. Returns the exit status (1 for an adjustment that did not converge).
[[nodiscard]] int write_outputs(const Deck& deck, std::string_view text, const RunResults& results,
                                const AdjustmentRequest& request, const RunTime& when,
                                std::ostream& out, std::ostream& err);

/// One table of `--compare`, already read.
struct TableText {
  std::string name;  ///< its path as given: the messages and the listing's title name it
  std::string text;
};

/// The first job of `--compare`: the F-test tables of one table of prior results (no deck:
/// nesting is judged by the letters of Figure 2). The listing goes to `out` (or the JSON, for a
/// `json_path` of "-"), messages to `err`. Returns the exit status: 2 for a table with errors
/// (the message names the table, the line and the column).
[[nodiscard]] int compare_prior_results_table(const TableText& table, const std::string& json_path,
                                              double alpha, const RunTime& when, std::ostream& out,
                                              std::ostream& err);

/// The second job of `--compare`: the merged ranking of the shard tables of an allocation
/// search (`--shard`, merge_shard_tables), the same as one process over the whole space would
/// give. Output as compare_prior_results_table's. Returns the exit status: 64 for a table that
/// is no shard table, 2 for one with errors or tables that do not cover the 6^9 schemes once.
[[nodiscard]] int merge_shard_table_files(const std::vector<TableText>& tables,
                                          const std::string& json_path, const RunTime& when,
                                          std::ostream& out, std::ostream& err);

/// What `--compare` does with its tables once they are read: one table that is not a shard
/// table is compared (compare_prior_results_table), shard tables, or several tables, are
/// merged (merge_shard_table_files). In memory, so that the fuzz target
/// (tests/fuzz/fuzz_tables.cpp) runs what the command line runs.
[[nodiscard]] int compare_tables(const std::vector<TableText>& tables, const std::string& json_path,
                                 double alpha, const RunTime& when, std::ostream& out,
                                 std::ostream& err);

/// `--compare TABLE...`: reads the tables, then compare_tables().
[[nodiscard]] int run_compare(const std::vector<std::string>& table_paths,
                              const std::string& json_path, double alpha, const RunTime& when,
                              std::ostream& out, std::ostream& err);

}  // namespace inertc
