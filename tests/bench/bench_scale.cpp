// Whole runs of `inertc` against their floor, on the grid course from 24 x 24 to 316 x 316. The
// floor of an adjustment with covariances is one factorisation of the Gauss-Newton normal matrix
// and the selected inverse from it (bench_factor, on one thread): no run can be cheaper, whatever
// else is made faster, and a ratio to it does not change with the machine's speed. For each grid
// (`inertc-sim --course grid --lines N --scheme AAA --seed 1`, the deck bench_factor builds) two
// child processes are run and timed: `OMP_NUM_THREADS=1 bench_factor N`, whose own table gives
// the floor's processor and wall time (factorisation plus selected inverse) and whose peak
// resident memory is the floor's; and the whole default run, `inertc --json FILE DECK` with the
// listing to a file and every option the deck's default, whose processor time (user + system,
// every thread's) and peak resident memory come from wait4(). The run inherits the environment
// (OMP_NUM_THREADS included). Each run is reported as multiples of its floor, and the exponents
// of time and memory against stations are fitted to both.
//
// The targets are judged on processor time, which a machine shared with other work changes
// less than wall time (both are printed): the 100 x 100 grid's run within 3 times its floor's
// time and 1.6 times its peak memory; the 316 x 316 one completes within 3.5 times its floor's
// time and 12 GiB. A grid that is not asked for is not judged.
//
// A virtual machine's speed drifts by tens of per cent over minutes (the 100 x 100 floor has
// measured 2.57 s and 4.81 s an hour apart), which a ratio of two runs made minutes apart
// inherits. `--repeat R` makes the floor and the run R times each, alternated, and keeps the
// least processor and wall time of each (the peak memory does not drift; its largest is kept).
//
// Usage: bench_scale [--repeat R] [LINES...] (default R 1; grids 24 32 50 70 100 141 200 316).
// Exit status 1 when a target judged is missed or a child fails.

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace {

struct Run {
  double cpu_s = 0.0;
  double wall_s = 0.0;
  double peak_mib = 0.0;
  int status = -1;
};

// Runs `command` with /bin/sh, stdout to `out_path`; processor time and peak RSS of the child.
// The shell execs the command, so the figures are the command's and not a shell's.
Run run(const std::string& command, const std::string& out_path) {
  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid == 0) {
    const std::string full = "exec " + command + " > '" + out_path + "'";
    execl("/bin/sh", "sh", "-c", full.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  rusage usage{};
  wait4(pid, &status, 0, &usage);
  Run r;
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.cpu_s = static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
            1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
  r.peak_mib = static_cast<double>(usage.ru_maxrss) / 1024.0;  // KiB on Linux
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

// Least-squares slope of log y on log x.
double exponent(const std::vector<double>& x, const std::vector<double>& y) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double n = static_cast<double>(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double lx = std::log(x[i]), ly = std::log(y[i]);
    sx += lx;
    sy += ly;
    sxx += lx * lx;
    sxy += lx * ly;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

struct Floor {
  long unknowns = 0;
  double flops = 0.0;
  double wall_s = 0.0;  // factorisation + selected inverse
  double cpu_s = 0.0;
  Run process;
};

// bench_factor's row for the grid of `lines` lines, from its table (bench_factor.cpp's columns).
std::optional<Floor> floor_of(int lines, const std::string& dir, int& status) {
  const std::string out = dir + "/factor.txt";
  Floor f;
  f.process = run(
      "env OMP_NUM_THREADS=1 " + std::string(BENCH_FACTOR_EXE) + " " + std::to_string(lines), out);
  status = f.process.status;
  std::ifstream in(out);
  for (std::string line; std::getline(in, line);) {
    std::istringstream row(line);
    int a = 0, b = 0;
    std::string by;
    long stations = 0;
    double nonzeros = 0, factor_s = 0, rate = 0, inverse_s = 0, ratio = 0, peak = 0;
    if (row >> a >> by >> b >> stations >> f.unknowns >> nonzeros >> f.flops >> factor_s >> rate >>
            inverse_s >> ratio >> f.wall_s >> f.cpu_s >> peak &&
        a == lines && b == lines && by == "x")
      return f;
  }
  return std::nullopt;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<int> lines;
  int repeats = 1;
  for (int a = 1; a < argc; ++a) {
    if (std::string(argv[a]) == "--repeat" && a + 1 < argc)
      repeats = std::max(1, std::atoi(argv[++a]));
    else
      lines.push_back(std::atoi(argv[a]));
  }
  if (lines.empty()) lines = {24, 32, 50, 70, 100, 141, 200, 316};
  const std::string dir = "/tmp/inertc-bench-scale-" + std::to_string(getpid());
  std::system(("mkdir -p '" + dir + "'").c_str());
  std::vector<double> stations, floor_cpu, floor_memory, run_cpu, run_memory;
  bool ok = true;
  const char* threads = std::getenv("OMP_NUM_THREADS");
  std::printf(
      "grid course, scheme AAA, seed 1; floor: OMP_NUM_THREADS=1 bench_factor; run: inertc "
      "--json, OMP_NUM_THREADS=%s; least of %d alternated\n",
      threads ? threads : "(unset)", repeats);
  std::printf("%-11s %8s %8s | %-26s | %-26s | %-18s\n", "", "", "", "floor (factor + selinv)",
              "whole run", "run / floor");
  std::printf("%-11s %8s %8s | %8s %8s %8s | %8s %8s %8s | %5s %5s %6s\n", "grid", "STATNS",
              "UNKNOWNS", "CPU S", "WALL S", "PEAK MIB", "CPU S", "WALL S", "PEAK MIB", "CPU",
              "WALL", "MEMORY");
  for (int n : lines) {
    const std::string deck = dir + "/grid" + std::to_string(n) + ".dat";
    const std::string json = dir + "/grid" + std::to_string(n) + ".json";
    const Run sim = run(std::string(INERTC_SIM_EXE) +
                            " --course grid --scheme AAA --seed 1 --lines " + std::to_string(n),
                        deck);
    if (sim.status != 0) {
      std::printf("%4d x %-4d inertc-sim failed (status %d)\n", n, n, sim.status);
      ok = false;
      continue;
    }
    int factor_status = 0;
    std::optional<Floor> f;
    Run adj;
    for (int repeat = 0; repeat < repeats; ++repeat) {
      const std::optional<Floor> floor = floor_of(n, dir, factor_status);
      if (!floor) {
        f.reset();
        break;
      }
      const Run whole = run("env SOURCE_DATE_EPOCH=0 " + std::string(INERTC_EXE) + " --json '" +
                                json + "' '" + deck + "'",
                            dir + "/listing.txt");
      if (repeat == 0) {
        f = floor;
        adj = whole;
        continue;
      }
      f->cpu_s = std::min(f->cpu_s, floor->cpu_s);
      f->wall_s = std::min(f->wall_s, floor->wall_s);
      f->process.peak_mib = std::max(f->process.peak_mib, floor->process.peak_mib);
      if (whole.status != 0) adj.status = whole.status;
      adj.cpu_s = std::min(adj.cpu_s, whole.cpu_s);
      adj.wall_s = std::min(adj.wall_s, whole.wall_s);
      adj.peak_mib = std::max(adj.peak_mib, whole.peak_mib);
    }
    if (!f) {
      std::printf("%4d x %-4d bench_factor gave no row (status %d)\n", n, n, factor_status);
      ok = false;
      continue;
    }
    std::remove(deck.c_str());
    std::remove(json.c_str());
    std::remove((dir + "/listing.txt").c_str());
    if (adj.status != 0) {
      std::printf(
          "%4d x %-4d %8d %8ld | %8.2f %8.2f %8.0f | inertc failed (status %d) after %.1f s, "
          "%.0f MiB\n",
          n, n, n * n, f->unknowns, f->cpu_s, f->wall_s, f->process.peak_mib, adj.status, adj.cpu_s,
          adj.peak_mib);
      ok = false;
      continue;
    }
    const double cpu_ratio = adj.cpu_s / f->cpu_s;
    const double memory_ratio = adj.peak_mib / f->process.peak_mib;
    std::printf("%4d x %-4d %8d %8ld | %8.2f %8.2f %8.0f | %8.2f %8.2f %8.0f | %5.2f %5.2f %6.2f\n",
                n, n, n * n, f->unknowns, f->cpu_s, f->wall_s, f->process.peak_mib, adj.cpu_s,
                adj.wall_s, adj.peak_mib, cpu_ratio, adj.wall_s / f->wall_s, memory_ratio);
    std::fflush(stdout);
    stations.push_back(n * n);
    floor_cpu.push_back(f->cpu_s);
    floor_memory.push_back(f->process.peak_mib);
    run_cpu.push_back(adj.cpu_s);
    run_memory.push_back(adj.peak_mib);
    if (n == 100 && (cpu_ratio > 3.0 || memory_ratio > 1.6)) {
      std::printf("  target missed: 100 x 100 within 3 x the floor's time and 1.6 x its memory\n");
      ok = false;
    }
    if (n == 316 && (cpu_ratio > 3.5 || adj.peak_mib > 12.0 * 1024.0)) {
      std::printf("  target missed: 316 x 316 within 3.5 x the floor's time and 12 GiB\n");
      ok = false;
    }
  }
  if (stations.size() >= 2)
    std::printf(
        "fitted exponents against stations: floor time %.3f, memory %.3f; run time %.3f, "
        "memory %.3f\n",
        exponent(stations, floor_cpu), exponent(stations, floor_memory),
        exponent(stations, run_cpu), exponent(stations, run_memory));
  std::system(("rm -rf '" + dir + "'").c_str());
  std::printf("%s\n", ok ? "targets met" : "TARGET MISSED");
  return ok ? 0 : 1;
}
