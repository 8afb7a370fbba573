// Time and peak memory of whole runs of `inertc` (default options, full listing) on the grid
// course against the number of stations, and the exponents fitted to them, beside the
// exponent of the factorisation's floating-point operations (CHOLMOD's analysis, from the
// `--json` ordering figures). Each deck is made by `inertc-sim --course grid --lines N
// --scheme AAA`; each run is a child process whose processor time (user + system) and peak
// resident memory come from wait4(). The machine may be loaded: processor time is reported, and
// the wall time beside it.
//
// Usage: bench_scale [LINES...] (default 32 50 70 100 141 200 316). Exit status 1 when the
// 70 x 70 grid's run exceeds 5 s of processor time, the 316 x 316 one 60 s or 8 GiB, or the time
// exponent exceeds the flops exponent by more than 0.15.

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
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
Run run(const std::string& command, const std::string& out_path) {
  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid == 0) {
    const std::string full = command + " > '" + out_path + "'";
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

}  // namespace

int main(int argc, char** argv) {
  std::vector<int> lines;
  for (int a = 1; a < argc; ++a) lines.push_back(std::atoi(argv[a]));
  if (lines.empty()) lines = {32, 50, 70, 100, 141, 200, 316};
  const std::string dir = "/tmp/inertc-bench-scale-" + std::to_string(getpid());
  std::system(("mkdir -p '" + dir + "'").c_str());
  std::vector<double> stations, cpu, memory, flops;
  bool ok = true;
  std::cout << "  lines  stations  unknowns  cpu s    wall s   peak MiB  factor flops  ordering\n";
  for (int n : lines) {
    const std::string deck = dir + "/grid" + std::to_string(n) + ".dat";
    const std::string json = dir + "/grid" + std::to_string(n) + ".json";
    const Run sim = run(
        std::string(INERTC_SIM_EXE) + " --course grid --scheme AAA --lines " + std::to_string(n),
        deck);
    if (sim.status != 0) {
      std::cout << "  inertc-sim failed for --lines " << n << "\n";
      return 1;
    }
    const Run adj = run(
        "SOURCE_DATE_EPOCH=0 " + std::string(INERTC_EXE) + " --json '" + json + "' '" + deck + "'",
        dir + "/listing.txt");
    if (adj.status != 0) {
      std::cout << "  inertc failed (status " << adj.status << ") for --lines " << n << "\n";
      return 1;
    }
    std::ifstream in(json);
    const nlohmann::json j = nlohmann::json::parse(in);
    const auto& o = j["adjustments"][0]["ordering"];
    double f = 0.0;
    for (const auto& c : o["candidates"])
      if (c["method"] == o["method"]) f = c["flops"].get<double>();
    const int unknowns = o["unknowns"].get<int>();
    std::printf("  %5d  %8d  %8d  %7.2f  %7.2f  %9.0f  %12.4e  %s\n", n, n * n, unknowns, adj.cpu_s,
                adj.wall_s, adj.peak_mib, f, o["method"].get<std::string>().c_str());
    std::fflush(stdout);
    stations.push_back(n * n);
    cpu.push_back(adj.cpu_s);
    memory.push_back(adj.peak_mib);
    flops.push_back(f);
    if (n == 70 && adj.cpu_s > 5.0) ok = false;
    if (n == 316 && (adj.cpu_s > 60.0 || adj.peak_mib > 8192.0)) ok = false;
    std::remove(deck.c_str());
  }
  if (stations.size() >= 2) {
    const double e_time = exponent(stations, cpu);
    const double e_memory = exponent(stations, memory);
    const double e_flops = exponent(stations, flops);
    std::printf(
        "  fitted exponents (against stations): time %.3f, peak memory %.3f, factor "
        "flops %.3f\n",
        e_time, e_memory, e_flops);
    if (e_time > e_flops + 0.15) ok = false;
  }
  std::system(("rm -rf '" + dir + "'").c_str());
  std::cout << (ok ? "  targets met\n" : "  TARGET MISSED\n");
  return ok ? 0 : 1;
}
