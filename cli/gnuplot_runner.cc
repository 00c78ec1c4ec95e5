#include "cli/gnuplot_runner.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <vector>

#include "cli/interrupt_signal.h"

namespace platebif {

std::string FindGnuplot() {
  const char* path = std::getenv("PATH");
  if (path == nullptr) return "";
  std::istringstream directories(path);
  std::string directory;
  while (std::getline(directories, directory, ':')) {
    if (directory.empty()) continue;  // an empty entry would mean ".", which a user rarely intends
    std::string candidate = directory + "/gnuplot";
    struct stat status;
    if (stat(candidate.c_str(), &status) == 0 && S_ISREG(status.st_mode) && access(candidate.c_str(), X_OK) == 0) {
      return candidate;
    }
  }
  return "";
}

std::string GnuplotMissingMessage() {
  return "gnuplot not found on PATH; install it with `sudo apt-get install gnuplot-nox` "
         "(or scripts/install_deps.sh)";
}

namespace {

// A NULL-terminated array of pointers into `strings` (which must outlive it),
// as execve wants its argv and envp.
std::vector<char*> PointerArray(std::vector<std::string>& strings) {
  std::vector<char*> pointers;
  for (std::string& entry : strings) pointers.push_back(entry.data());
  pointers.push_back(nullptr);
  return pointers;
}

std::vector<std::string> GnuplotArguments(const std::string& executable, const std::string& script,
                                          const std::string& preamble) {
  std::vector<std::string> arguments = {executable};
  if (!preamble.empty()) {
    arguments.push_back("-e");
    arguments.push_back(preamble);
  }
  arguments.push_back(script);
  return arguments;
}

// The scripts say `set encoding utf8`; under a non-UTF-8 locale (LANG unset:
// the C locale of cron jobs and CI) gnuplot then warns "iconv failed to
// convert degree sign". C.UTF-8 is on every Debian system and also pins the
// decimal point. The rest of the environment is passed on unchanged.
std::vector<std::string> GnuplotEnvironment() {
  std::vector<std::string> environment;
  for (char** entry = environ; *entry != nullptr; ++entry) {
    if (std::strncmp(*entry, "LC_ALL=", 7) != 0) environment.emplace_back(*entry);
  }
  environment.emplace_back("LC_ALL=C.UTF-8");
  return environment;
}

// The child's side of the fork: never returns. Only async-signal-safe calls
// (everything it needs was prepared before fork).
[[noreturn]] void ExecGnuplotChild(pid_t parent, int error_pipe[2], const std::string& directory, char* const argv[],
                                   char* const envp[]) {
  // Dies with platebif, even a platebif killed by SIGKILL: no orphaned gnuplot.
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (getppid() != parent) _exit(125);  // platebif died before prctl
  const int null_device = open("/dev/null", O_RDWR);
  if (null_device >= 0) {
    dup2(null_device, STDIN_FILENO);
    dup2(null_device, STDOUT_FILENO);
  }
  dup2(error_pipe[1], STDERR_FILENO);
  close(error_pipe[0]);
  close(error_pipe[1]);
  if (chdir(directory.c_str()) != 0) {
    const char text[] = "platebif: cannot enter the diagram directory\n";
    [[maybe_unused]] const ssize_t written = write(STDERR_FILENO, text, sizeof(text) - 1);
    _exit(126);
  }
  execve(argv[0], argv, envp);
  _exit(127);
}

// Why the reading of gnuplot's stderr ended.
enum class ReadEnd { kClosed, kTimedOut, kInterrupted };

// Appends what arrives on `descriptor` to *messages until it closes,
// timeout_seconds pass or a SIGINT or SIGTERM is pending.
ReadEnd CollectStderr(int descriptor, double timeout_seconds, std::string* messages) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_seconds);
  char buffer[4096];
  constexpr int kInterruptPollMilliseconds = 100;  // how soon a SIGINT or SIGTERM stops gnuplot
  while (true) {
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) return ReadEnd::kTimedOut;
    if (InterruptSignal::Pending()) return ReadEnd::kInterrupted;
    struct pollfd request = {descriptor, POLLIN, 0};
    const int ready =
        poll(&request, 1, static_cast<int>(std::min<long long>(left.count(), kInterruptPollMilliseconds)));
    if (ready < 0 && errno == EINTR) continue;
    if (ready == 0) continue;
    if (ready < 0) return ReadEnd::kClosed;
    const ssize_t count = read(descriptor, buffer, sizeof(buffer));
    if (count < 0 && errno == EINTR) continue;
    if (count <= 0) return ReadEnd::kClosed;  // EOF: gnuplot closed stderr (it is exiting)
    messages->append(buffer, static_cast<std::size_t>(count));
  }
}

int WaitForChild(pid_t child) {
  int status = 0;
  while (waitpid(child, &status, 0) < 0 && errno == EINTR) {
  }
  return status;
}

// True for a clean exit; otherwise false with the reason in *problem.
bool JudgeExit(ReadEnd end, int status, const std::string& executable, double timeout_seconds, std::string* problem) {
  if (end == ReadEnd::kInterrupted) {
    *problem = std::string("interrupted by ") + InterruptSignal::PendingName() + "; stopped gnuplot";
    return false;
  }
  if (end == ReadEnd::kTimedOut) {
    *problem = "gnuplot did not finish within " + std::to_string(static_cast<int>(timeout_seconds)) + " s; stopped it";
    return false;
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return true;
  if (WIFEXITED(status) && WEXITSTATUS(status) == 127) {
    *problem = "cannot run " + executable;
  } else if (WIFEXITED(status)) {
    *problem = "gnuplot failed (exit code " + std::to_string(WEXITSTATUS(status)) + ")";
  } else {
    *problem = "gnuplot was stopped by signal " + std::to_string(WTERMSIG(status));
  }
  return false;
}

}  // namespace

bool RunGnuplot(const std::string& executable, const std::string& directory, const std::string& script,
                const std::string& preamble, double timeout_seconds, std::string* messages, std::string* problem) {
  messages->clear();
  int error_pipe[2];
  if (pipe(error_pipe) != 0) {
    *problem = std::string("cannot create a pipe: ") + std::strerror(errno);
    return false;
  }
  // Everything the child needs is prepared before fork (no allocation after it).
  std::vector<std::string> arguments = GnuplotArguments(executable, script, preamble);
  std::vector<std::string> environment = GnuplotEnvironment();
  const std::vector<char*> argv = PointerArray(arguments);
  const std::vector<char*> envp = PointerArray(environment);

  const pid_t parent = getpid();
  const pid_t child = fork();
  if (child < 0) {
    *problem = std::string("cannot start gnuplot: ") + std::strerror(errno);
    close(error_pipe[0]);
    close(error_pipe[1]);
    return false;
  }
  if (child == 0) ExecGnuplotChild(parent, error_pipe, directory, argv.data(), envp.data());
  close(error_pipe[1]);
  InterruptSignal::SignalHereIfTesting("plot");

  const ReadEnd end = CollectStderr(error_pipe[0], timeout_seconds, messages);
  close(error_pipe[0]);
  if (end != ReadEnd::kClosed) kill(child, SIGKILL);
  const int status = WaitForChild(child);
  return JudgeExit(end, status, executable, timeout_seconds, problem);
}

}  // namespace platebif
