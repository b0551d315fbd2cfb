#include "scenes/isolated_call.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>

#include "scenes/schema.h"

namespace vine::scenes {

namespace {

bool writeAll(int fd, const std::string& data) {
  std::size_t done = 0;
  while (done < data.size()) {
    const ssize_t n = ::write(fd, data.data() + done, data.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<std::size_t>(n);
  }
  return true;
}

// Exit codes of the child besides 0.
constexpr int kWorkThrew = 3;
constexpr int kPipeFailed = 4;

}  // namespace

IsolatedResult runIsolated(const std::function<std::string()>& work, double time_limit_s) {
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) return {std::nullopt, std::string("cannot create a pipe: ") + std::strerror(errno)};
  const pid_t pid = ::fork();
  if (pid < 0) {
    const int e = errno;
    ::close(fds[0]);
    ::close(fds[1]);
    return {std::nullopt, std::string("cannot start a process: ") + std::strerror(e)};
  }
  if (pid == 0) {
    ::close(fds[0]);
    // A crash of the work kills the child by its signal, which the parent
    // reports; the parent's own crash handlers (a fuzzer's) must not run
    // here and report the parent as crashed.
    for (const int sig : {SIGSEGV, SIGABRT, SIGBUS, SIGFPE, SIGILL}) ::signal(sig, SIG_DFL);
    // Only this child's pipe stays open: a child holding the pipe of another
    // thread's child (forked at the same time) would keep that pipe from
    // ending until it exits itself.
    ::close_range(3, static_cast<unsigned>(fds[1]) - 1, 0);
    ::close_range(static_cast<unsigned>(fds[1]) + 1, ~0U, 0);
    int code = 0;
    try {
      if (!writeAll(fds[1], work())) code = kPipeFailed;
    } catch (...) {
      code = kWorkThrew;
    }
    ::_exit(code);
  }
  ::close(fds[1]);
  std::string output;
  bool timed_out = false;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(time_limit_s);
  while (true) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      timed_out = true;
      break;
    }
    pollfd p{fds[0], POLLIN, 0};
    const int ready = ::poll(&p, 1, static_cast<int>(left.count()));
    if (ready < 0 && errno == EINTR) continue;
    if (ready == 0) {
      timed_out = true;
      break;
    }
    if (ready < 0) break;
    char chunk[1 << 16];
    const ssize_t n = ::read(fds[0], chunk, sizeof chunk);
    if (n < 0 && errno == EINTR) continue;
    if (n == 0) break;  // the child closed its end: done
    if (n < 0) {
      timed_out = true;  // cannot hear from it any more: stop it as if out of time
      break;
    }
    output.append(chunk, static_cast<std::size_t>(n));
  }
  ::close(fds[0]);
  if (timed_out) ::kill(pid, SIGKILL);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (timed_out) return {std::nullopt, "did not finish within " + num(time_limit_s) + " s"};
  if (WIFSIGNALED(status)) return {std::nullopt, "crashed (signal " + std::to_string(WTERMSIG(status)) + ")"};
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    return {std::nullopt, WIFEXITED(status) && WEXITSTATUS(status) == kWorkThrew
                              ? "failed (an exception)"
                              : "failed (exit status " + std::to_string(WEXITSTATUS(status)) + ")"};
  }
  return {std::move(output), ""};
}

}  // namespace vine::scenes
