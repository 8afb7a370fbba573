#include "inertc/report/gnuplot_process.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <chrono>
#include <cstdint>
#include <thread>

namespace inertc {

namespace {

bool is_executable_file(const std::string& file) {
  struct stat info {};
  return ::stat(file.c_str(), &info) == 0 && S_ISREG(info.st_mode) &&
         ::access(file.c_str(), X_OK) == 0;
}

// In the child: only async-signal-safe calls until exec, and _exit, not exit, after it.
[[noreturn]] void exec_child(const std::string& directory, char* const argv[], int output) {
  // A process group of its own, so that a timeout ends whatever it started too.
  ::setpgid(0, 0);
  const int null = ::open("/dev/null", O_RDONLY);
  if (null >= 0) ::dup2(null, STDIN_FILENO);
  ::dup2(output, STDOUT_FILENO);
  ::dup2(output, STDERR_FILENO);
  if (::chdir(directory.c_str()) == 0) ::execv(argv[0], argv);
  ::_exit(127);
}

using Clock = std::chrono::steady_clock;

// Milliseconds left until `deadline` for poll(): -1 (wait for ever) without one.
int poll_wait(const std::optional<Clock::time_point>& deadline) {
  if (!deadline) return -1;
  const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(*deadline - Clock::now());
  return static_cast<int>(std::clamp<std::int64_t>(left.count(), 0, 60'000));
}

// Reads `fd` to its end, or until `deadline`: false when the deadline came first.
bool read_all(int fd, std::string& text, const std::optional<Clock::time_point>& deadline) {
  std::array<char, 4096> buffer{};
  while (true) {
    if (deadline && Clock::now() >= *deadline) return false;
    pollfd p{fd, POLLIN, 0};
    const int ready = ::poll(&p, 1, poll_wait(deadline));
    if (ready < 0) {
      if (errno == EINTR) continue;
      return true;
    }
    if (ready == 0) continue;  // the deadline is checked above
    const ssize_t n = ::read(fd, buffer.data(), buffer.size());
    if (n == 0) return true;
    if (n < 0) {
      if (errno == EINTR || errno == EAGAIN) continue;
      return true;
    }
    text.append(buffer.data(), static_cast<std::size_t>(n));
  }
}

int exit_status_of(int status) {
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Waits for `pid` until `deadline`: its status, or none when the deadline came first.
std::optional<int> wait_for(pid_t pid, const std::optional<Clock::time_point>& deadline) {
  int status = 0;
  while (true) {
    const pid_t done = ::waitpid(pid, &status, deadline ? WNOHANG : 0);
    if (done == pid) return exit_status_of(status);
    if (done < 0 && errno != EINTR) return -1;
    if (deadline) {
      if (Clock::now() >= *deadline) return std::nullopt;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }
}

// Ends the program and what it started (its process group), and reaps it.
void kill_and_reap(pid_t pid) {
  ::kill(-pid, SIGKILL);
  ::kill(pid, SIGKILL);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
}

}  // namespace

std::optional<std::string> find_program(const std::string& name, std::string_view path) {
  if (name.empty()) return std::nullopt;
  if (name.find('/') != std::string::npos)
    return is_executable_file(name) ? std::optional<std::string>(name) : std::nullopt;
  std::size_t start = 0;
  while (start <= path.size()) {
    const std::size_t end = std::min(path.find(':', start), path.size());
    const std::string dir(path.substr(start, end - start));
    const std::string file = (dir.empty() ? std::string(".") : dir) + "/" + name;
    if (is_executable_file(file)) return file;
    start = end + 1;
  }
  return std::nullopt;
}

std::optional<ProgramRun> run_program(const std::string& program,
                                      const std::vector<std::string>& arguments,
                                      const std::string& directory,
                                      std::optional<std::chrono::milliseconds> timeout) {
  std::vector<std::string> args{program};
  args.insert(args.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  int pipe_fds[2];
  if (::pipe(pipe_fds) != 0) return std::nullopt;
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(pipe_fds[0]);
    ::close(pipe_fds[1]);
    return std::nullopt;
  }
  if (pid == 0) {
    ::close(pipe_fds[0]);
    exec_child(directory, argv.data(), pipe_fds[1]);
  }
  ::close(pipe_fds[1]);
  // Set in the parent as well, so that the group exists before a timeout could kill it.
  ::setpgid(pid, pid);
  std::optional<Clock::time_point> deadline;
  if (timeout) deadline = Clock::now() + *timeout;
  ProgramRun run;
  const bool read_to_end = read_all(pipe_fds[0], run.output, deadline);
  ::close(pipe_fds[0]);
  const std::optional<int> status = read_to_end ? wait_for(pid, deadline) : std::nullopt;
  if (status) {
    run.exit_status = *status;
  } else {
    kill_and_reap(pid);
    run.timed_out = true;
  }
  return run;
}

}  // namespace inertc
