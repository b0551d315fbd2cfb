// fuzz_check: what every fuzz harness of tests/fuzz asserts about a loader's
// answer, whatever the input: the LoadResult invariant (a value exactly when
// there are no diagnostics) and diagnostics that a user can act on (a file
// name, line and column >= 0, a message). A violation aborts, so the fuzzer
// and the smoke driver both count it as a crash.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "scenes/diagnostic.h"

namespace vine::fuzz {

[[noreturn]] inline void fail(const std::string& what) {
  std::fprintf(stderr, "fuzz check failed: %s\n", what.c_str());
  std::abort();
}

inline void checkDiagnostics(const std::vector<scenes::Diagnostic>& diags) {
  for (const scenes::Diagnostic& d : diags) {
    if (d.file.empty() || d.message.empty() || d.line < 0 || d.col < 0) {
      fail("malformed diagnostic '" + scenes::formatDiagnostic(d) + "'");
    }
  }
}

template <class T>
void checkResult(const scenes::LoadResult<T>& r) {
  if (r.ok() == !r.diagnostics.empty()) {
    fail(r.ok() ? "a value together with diagnostics" : "neither a value nor a diagnostic");
  }
  checkDiagnostics(r.diagnostics);
}

// The compilers that fill a Diagnostics list and return an optional.
template <class T>
void checkCompiled(const T& value, const scenes::Diagnostics& diags) {
  if (value.has_value() == !diags.empty()) {
    fail(value.has_value() ? "a value together with diagnostics" : "neither a value nor a diagnostic");
  }
  checkDiagnostics(diags.list());
}

}  // namespace vine::fuzz
