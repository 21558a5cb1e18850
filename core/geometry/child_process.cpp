#include "core/geometry/child_process.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>

#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define STRAND_CHILD_UNDER_ASAN 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__) && !defined(STRAND_CHILD_UNDER_ASAN)
#define STRAND_CHILD_UNDER_ASAN 1
#endif
#ifdef STRAND_CHILD_UNDER_ASAN
#include <sanitizer/common_interface_defs.h>
#endif

namespace strand::geometry {

namespace {

// The child's answer on the pipe: one tag byte, then the payload or the message.
constexpr char kResult = 'R';
constexpr char kError = 'E';

std::string system_error(const char* what) { return std::string(what) + ": " + std::strerror(errno); }

void write_all(int fd, const std::string& bytes) {
  const char* p = bytes.data();
  std::size_t left = bytes.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) ::_exit(3);  // the parent is gone
    p += n;
    left -= static_cast<std::size_t>(n);
  }
}

// The address space the process has now, from /proc/self/statm (pages).
std::size_t current_address_space() {
  std::FILE* f = std::fopen("/proc/self/statm", "r");
  if (!f) return 0;
  unsigned long pages = 0;
  const int got = std::fscanf(f, "%lu", &pages);
  std::fclose(f);
  return got == 1 ? pages * static_cast<std::size_t>(::sysconf(_SC_PAGESIZE)) : 0;
}

// In the child: a crash ends it at once, with no report and no handler of the parent's
// (a fuzzer's crash handler would write its artifact from the child); allocations beyond
// the budget fail.
void prepare_child(const ChildLimits& limits) {
  for (int sig : {SIGSEGV, SIGBUS, SIGABRT, SIGILL, SIGFPE, SIGPIPE}) ::signal(sig, SIG_DFL);
#ifdef STRAND_CHILD_UNDER_ASAN
  __sanitizer_set_death_callback(nullptr);
#endif
  const int null = ::open("/dev/null", O_WRONLY);
  if (null >= 0) ::dup2(null, STDERR_FILENO);
  const std::size_t base = current_address_space();
  if (base > 0) {
    const rlim_t cap = static_cast<rlim_t>(base + limits.memory_bytes);
    const rlimit limit{cap, cap};
    ::setrlimit(RLIMIT_AS, &limit);
  }
}

[[noreturn]] void child_main(int out, const std::function<std::string()>& work, const ChildLimits& limits) {
  prepare_child(limits);
  std::string message;
  try {
    message = kResult + work();
  } catch (const std::exception& e) {
    message = kError + std::string(e.what());
  } catch (...) {
    message = kError + std::string("an exception that is not a std::exception");
  }
  write_all(out, message);
  ::close(out);
  ::_exit(0);
}

std::string signal_name(int sig) {
  const char* abbrev = ::sigabbrev_np(sig);
  const char* text = ::strsignal(sig);
  return (abbrev ? "SIG" + std::string(abbrev) : "signal " + std::to_string(sig)) +
         (text ? " (" + std::string(text) + ")" : "");
}

int wait_for(pid_t pid) {
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) throw std::runtime_error(system_error("waitpid"));
  return status;
}

// Reads the pipe to its end; false when the deadline passed first.
bool read_until_eof(int fd, std::chrono::steady_clock::time_point deadline, std::string& into) {
  char buffer[1 << 16];
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) return false;
    pollfd p{fd, POLLIN, 0};
    const int ready = ::poll(&p, 1, static_cast<int>(std::min<long long>(left.count(), 1 << 30)));
    if (ready < 0 && errno == EINTR) continue;
    if (ready < 0) throw std::runtime_error(system_error("poll"));
    if (ready == 0) continue;  // the loop checks the deadline
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw std::runtime_error(system_error("read"));
    if (n == 0) return true;
    into.append(buffer, static_cast<std::size_t>(n));
  }
}

std::string seconds_text(double s) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", s);
  return buffer;
}

}  // namespace

std::string run_in_child(const std::function<std::string()>& work, const ChildLimits& limits) {
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) throw std::runtime_error(system_error("pipe"));
  std::fflush(nullptr);  // nothing buffered is written twice
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    throw std::runtime_error(system_error("fork"));
  }
  if (pid == 0) {
    ::close(fds[0]);
    child_main(fds[1], work, limits);
  }
  ::close(fds[1]);
  const double seconds = std::isfinite(limits.seconds) && limits.seconds > 0 ? limits.seconds : 1e9;
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::milliseconds(static_cast<long long>(std::min(seconds, 1e9) * 1e3));
  const auto stop_child = [pid] {
    ::kill(pid, SIGKILL);
    wait_for(pid);
  };
  std::string answer;
  bool finished = false;
  try {
    finished = read_until_eof(fds[0], deadline, answer);
  } catch (...) {
    ::close(fds[0]);
    stop_child();
    throw;
  }
  ::close(fds[0]);
  if (!finished) {
    stop_child();
    throw ChildFailure("did not finish within " + seconds_text(seconds) + " s and was stopped");
  }
  const int status = wait_for(pid);
  if (WIFSIGNALED(status)) throw ChildFailure("stopped by signal " + signal_name(WTERMSIG(status)));
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || answer.empty())
    throw ChildFailure("stopped with exit code " + std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) +
                       " before it finished");
  if (answer[0] == kError) throw std::runtime_error(answer.substr(1));
  if (answer[0] != kResult) throw ChildFailure("answered with an unknown tag");
  answer.erase(0, 1);
  return answer;
}

}  // namespace strand::geometry
