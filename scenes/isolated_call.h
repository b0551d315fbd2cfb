// isolated_call: runs a piece of work in a child process, for code that a
// malformed input can hang or crash (assimp's importers: fuzzing found a PLY
// header that sends assimp 5.2 into an endless loop). The caller gets the
// bytes the work returned, or why there are none (it crashed, it ran out of
// time), and is itself never hung or killed by it.
//
// The child (fork) runs only `work`, writes its result to a pipe and leaves
// with _exit, never returning into the caller's code. After fork only the
// calling thread exists in the child, so `work` must not need a lock that
// another thread of the parent may hold: glibc's malloc and stdio are safe
// (glibc re-initialises their locks in the child), and assimp's own locks
// are never taken by the parent, which does not call assimp itself.
#pragma once

#include <functional>
#include <optional>
#include <string>

namespace vine::scenes {

struct IsolatedResult {
  std::optional<std::string> output;  // what `work` returned, when it finished in time
  std::string error;                  // otherwise why not ("crashed (signal 11)", ...)
};

// Runs work() in a child and waits at most time_limit_s [s] for it; a child
// still running then is killed. An exception escaping work() is a failure.
IsolatedResult runIsolated(const std::function<std::string()>& work, double time_limit_s);

}  // namespace vine::scenes
