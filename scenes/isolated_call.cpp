#include "scenes/isolated_call.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>

#include "scenes/schema.h"

namespace vine::scenes {

namespace {

using Clock = std::chrono::steady_clock;
constexpr Clock::time_point kNever = Clock::time_point::max();

// Exit codes of a child besides 0.
constexpr int kWorkThrew = 3;
constexpr int kPipeFailed = 4;
constexpr int kParentGone = 5;

Clock::time_point deadlineIn(double seconds) {
  return Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
}

// poll's timeout until `deadline`: -1 for never, 0 once it has passed.
int pollTimeoutMs(Clock::time_point deadline) {
  if (deadline == kNever) return -1;
  const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
  return static_cast<int>(std::clamp<long long>(left, 0, std::numeric_limits<int>::max()));
}

enum class Transfer { kDone, kTimedOut, kClosed };

// Waits until fd is ready for `events` or the deadline passes.
Transfer waitFor(int fd, short events, Clock::time_point deadline) {
  while (true) {
    const int timeout = pollTimeoutMs(deadline);
    if (timeout == 0) return Transfer::kTimedOut;
    pollfd p{fd, events, 0};
    const int ready = ::poll(&p, 1, timeout);
    if (ready < 0 && errno == EINTR) continue;
    if (ready == 0) return Transfer::kTimedOut;
    return ready < 0 ? Transfer::kClosed : Transfer::kDone;
  }
}

// Appends what fd delivers to `out` until it holds `want` bytes, or until the
// other end closes when want is npos (then kDone).
Transfer readUntil(int fd, std::string& out, std::size_t want, Clock::time_point deadline) {
  while (out.size() < want) {
    if (const Transfer t = waitFor(fd, POLLIN, deadline); t != Transfer::kDone) return t;
    char chunk[1 << 16];
    const std::size_t room = want == std::string::npos ? sizeof chunk : std::min(sizeof chunk, want - out.size());
    const ssize_t n = ::read(fd, chunk, room);
    if (n < 0 && (errno == EINTR || errno == EAGAIN)) continue;
    if (n == 0) return want == std::string::npos ? Transfer::kDone : Transfer::kClosed;
    if (n < 0) return Transfer::kClosed;
    out.append(chunk, static_cast<std::size_t>(n));
  }
  return Transfer::kDone;
}

// Writes all of data to a socket; a closed other end is kClosed, not SIGPIPE.
Transfer writeAll(int fd, const std::string& data, Clock::time_point deadline) {
  std::size_t done = 0;
  while (done < data.size()) {
    if (const Transfer t = waitFor(fd, POLLOUT, deadline); t != Transfer::kDone) return t;
    const ssize_t n = ::send(fd, data.data() + done, data.size() - done, MSG_NOSIGNAL);
    if (n < 0 && (errno == EINTR || errno == EAGAIN)) continue;
    if (n <= 0) return Transfer::kClosed;
    done += static_cast<std::size_t>(n);
  }
  return Transfer::kDone;
}

std::string lengthPrefixed(const std::string& bytes) {
  const std::uint64_t n = bytes.size();
  return std::string(reinterpret_cast<const char*>(&n), sizeof n) + bytes;
}

// A length-prefixed message from fd into `out`.
Transfer readMessage(int fd, std::string& out, Clock::time_point deadline) {
  std::string head;
  if (const Transfer t = readUntil(fd, head, sizeof(std::uint64_t), deadline); t != Transfer::kDone) return t;
  std::uint64_t n = 0;
  std::memcpy(&n, head.data(), sizeof n);
  out.clear();
  return readUntil(fd, out, static_cast<std::size_t>(n), deadline);
}

// The address space this process has mapped [B] (/proc/self/statm), or 0.
std::uint64_t mappedBytes() {
  const int fd = ::open("/proc/self/statm", O_RDONLY | O_CLOEXEC);
  if (fd < 0) return 0;
  char text[64] = {};
  const ssize_t n = ::read(fd, text, sizeof text - 1);
  ::close(fd);
  if (n <= 0) return 0;
  return std::strtoull(text, nullptr, 10) * static_cast<std::uint64_t>(::sysconf(_SC_PAGESIZE));
}

// Forks a child that may map memory_limit_bytes more than this process,
// runs body() on its end `child_end` of a socket pair and leaves with body's
// exit code (kWorkThrew when it throws); returns its pid, or -1 with errno
// set.
pid_t startChild(int child_end, int parent_end, std::uint64_t memory_limit_bytes, const std::function<int()>& body) {
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid != 0) return pid;
  // A child outlives a parent that is killed (SIGKILL: no chance to stop
  // it), and one that hangs would spin on for ever; it goes with its parent.
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (::getppid() != parent) ::_exit(kParentGone);
  ::close(parent_end);
  // Counted from what the fork inherited: a sanitizer's shadow memory and a
  // sweep's thread stacks are mapped already, and stay allowed.
  if (const std::uint64_t mapped = mappedBytes(); mapped > 0) {
    const rlimit memory{mapped + memory_limit_bytes, mapped + memory_limit_bytes};
    ::setrlimit(RLIMIT_AS, &memory);
  }
  // A crash of the work kills the child by its signal, which the parent
  // reports; the parent's own crash handlers (a fuzzer's) must not run
  // here and report the parent as crashed.
  for (const int sig : {SIGSEGV, SIGABRT, SIGBUS, SIGFPE, SIGILL}) ::signal(sig, SIG_DFL);
  // Only this child's socket stays open: a child holding the socket of
  // another thread's child (forked at the same time) would keep that socket
  // from ending until it exits itself.
  ::close_range(3, static_cast<unsigned>(child_end) - 1, 0);
  ::close_range(static_cast<unsigned>(child_end) + 1, ~0U, 0);
  int code = 0;
  try {
    code = body();
  } catch (...) {
    code = kWorkThrew;
  }
  ::_exit(code);
}

// Why a child that ended with `status` gave no answer ("" for exit 0).
std::string failureOf(int status) {
  if (WIFSIGNALED(status)) return "crashed (signal " + std::to_string(WTERMSIG(status)) + ")";
  if (!WIFEXITED(status)) return "failed (status " + std::to_string(status) + ")";
  if (WEXITSTATUS(status) == 0) return "";
  return WEXITSTATUS(status) == kWorkThrew ? "failed (an exception)"
                                           : "failed (exit status " + std::to_string(WEXITSTATUS(status)) + ")";
}

int reap(pid_t pid, bool kill_first) {
  if (kill_first) ::kill(pid, SIGKILL);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return status;
}

std::string timedOut(double time_limit_s) { return "did not finish within " + num(time_limit_s) + " s"; }

}  // namespace

IsolatedResult runIsolated(const std::function<std::string()>& work, double time_limit_s,
                           std::uint64_t memory_limit_bytes) {
  int fds[2];
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, fds) != 0) {
    return {std::nullopt, std::string("cannot create a socket pair: ") + std::strerror(errno)};
  }
  const pid_t pid = startChild(fds[1], fds[0], memory_limit_bytes, [&] {
    return writeAll(fds[1], work(), kNever) == Transfer::kDone ? 0 : kPipeFailed;
  });
  const int fork_errno = errno;
  ::close(fds[1]);
  if (pid < 0) {
    ::close(fds[0]);
    return {std::nullopt, std::string("cannot start a process: ") + std::strerror(fork_errno)};
  }
  std::string output;
  // A read error means the child cannot be heard any more: it is stopped as if out of time.
  const bool timed_out = readUntil(fds[0], output, std::string::npos, deadlineIn(time_limit_s)) != Transfer::kDone;
  ::close(fds[0]);
  const int status = reap(pid, timed_out);
  if (timed_out) return {std::nullopt, timedOut(time_limit_s)};
  if (std::string failure = failureOf(status); !failure.empty()) return {std::nullopt, std::move(failure)};
  return {std::move(output), ""};
}

IsolatedServer::IsolatedServer(std::function<std::string(const std::string&)> serve, std::uint64_t memory_limit_bytes)
    : serve_(std::move(serve)), memory_limit_bytes_(memory_limit_bytes) {}

IsolatedServer::~IsolatedServer() { static_cast<void>(stop(false)); }

int IsolatedServer::stop(bool kill_child) {
  if (pid_ < 0) return 0;
  ::close(socket_);  // the child reads the end of its requests and exits
  const int status = reap(pid_, kill_child);
  pid_ = -1;
  socket_ = -1;
  return status;
}

IsolatedResult IsolatedServer::call(const std::string& request, double time_limit_s) {
  if (pid_ < 0) {
    int fds[2];
    if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, fds) != 0) {
      return {std::nullopt, std::string("cannot create a socket pair: ") + std::strerror(errno)};
    }
    const int child_end = fds[1];
    const pid_t pid = startChild(child_end, fds[0], memory_limit_bytes_, [this, child_end] {
      while (true) {
        std::string req;
        if (readMessage(child_end, req, kNever) != Transfer::kDone) return 0;  // no more requests
        if (writeAll(child_end, lengthPrefixed(serve_(req)), kNever) != Transfer::kDone) return kPipeFailed;
      }
    });
    const int fork_errno = errno;
    ::close(child_end);
    if (pid < 0) {
      ::close(fds[0]);
      return {std::nullopt, std::string("cannot start a process: ") + std::strerror(fork_errno)};
    }
    pid_ = pid;
    socket_ = fds[0];
    ++started_;
  }
  const Clock::time_point deadline = deadlineIn(time_limit_s);
  std::string answer;
  Transfer t = writeAll(socket_, lengthPrefixed(request), deadline);
  if (t == Transfer::kDone) t = readMessage(socket_, answer, deadline);
  if (t == Transfer::kDone) return {std::move(answer), ""};
  const int status = stop(t == Transfer::kTimedOut);
  if (t == Transfer::kTimedOut) return {std::nullopt, timedOut(time_limit_s)};
  const std::string failure = failureOf(status);
  return {std::nullopt, failure.empty() ? "failed (ended without an answer)" : failure};
}

}  // namespace vine::scenes
