// isolated_call: runs a piece of work in a child process, for code that a
// malformed input can hang or crash (assimp's importers: fuzzing found a PLY
// header that sends assimp 5.2 into an endless loop). The caller gets the
// bytes the work returned, or why there are none (it crashed, it ran out of
// time), and is itself never hung or killed by it.
//
// The child (fork) runs only `work`, writes its result to a socket and
// leaves with _exit, never returning into the caller's code; it is killed
// when the thread that started it ends (PR_SET_PDEATHSIG), so that a killed
// run leaves no reader spinning on a file that hangs it. After fork only the
// calling thread exists in the child, so `work` must not need a lock that
// another thread of the parent may hold: glibc's malloc and stdio are safe
// (glibc re-initialises their locks in the child), and assimp's own locks
// are never taken by the parent, which does not call assimp itself.
//
// The child's memory is bounded too (RLIMIT_AS: what it maps beyond what the
// caller had at the fork): past the bound an allocation fails in the child,
// as std::bad_alloc or a null malloc, instead of taking the machine's memory
// (fuzzing found a 233-byte PLY file for which assimp asks for 16 GB).
//
// Two forms: runIsolated, one child per call (what the loaders use: a few
// reads per run), and IsolatedServer, one child answering call after call
// until it crashes or runs out of time (the mesh fuzz harness: 10^6 reads,
// where a fork and an exit per read cost 20-70 times the read itself).
#pragma once

#include <sys/types.h>

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

namespace vine::scenes {

struct IsolatedResult {
  std::optional<std::string> output;  // what `work` returned, when it finished in time
  std::string error;                  // otherwise why not ("crashed (signal 11)", ...)
};

// Runs work() in a child that may map at most memory_limit_bytes [B] more
// than the caller, and waits at most time_limit_s [s] for it; a child still
// running then is killed. An exception escaping work() is a failure.
IsolatedResult runIsolated(const std::function<std::string()>& work, double time_limit_s,
                           std::uint64_t memory_limit_bytes);

// A child process that answers requests with serve(request), one after the
// other. The child is started at the first call, and again at the call after
// one that crashed it, threw or ran out of time (the child is then killed),
// so each call's answer or error is that of runIsolated([&] { return
// serve(request); }, time_limit_s, memory_limit_bytes) but for what serve()
// left behind in the child from earlier requests (the memory bound is the
// child's, for all its requests). Not copyable; one caller at a time. The
// child ends with the thread that started it (the first call, or the first
// after a failure), which must therefore outlive its use.
class IsolatedServer {
 public:
  IsolatedServer(std::function<std::string(const std::string&)> serve, std::uint64_t memory_limit_bytes);
  ~IsolatedServer();  // ends the child (it reads the end of its requests and exits)
  IsolatedServer(const IsolatedServer&) = delete;
  IsolatedServer& operator=(const IsolatedServer&) = delete;

  IsolatedResult call(const std::string& request, double time_limit_s);
  int childrenStarted() const { return started_; }

 private:
  int stop(bool kill_child);  // closes the socket, reaps the child (killed first if asked); its wait status

  std::function<std::string(const std::string&)> serve_;
  std::uint64_t memory_limit_bytes_;
  pid_t pid_ = -1;     // the child, or -1 when none runs
  int socket_ = -1;    // this end of the child's socket pair
  int started_ = 0;
};

}  // namespace vine::scenes
