#include "sim/cli/gnuplot.h"

#include <fmt/core.h>

#include <cstdio>
#include <cstdlib>

#include "sim/render/video.h"

namespace vine::cli {

std::string gnuplotQuoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

bool runGnuplot(const std::string& script, const std::string& png) {
  const char* path = std::getenv("PATH");
  if (!render::findOnPath("gnuplot", path != nullptr ? path : "")) {
    fmt::print(stderr, "vinesim: warning: gnuplot not found on PATH: install gnuplot-nox to draw {}\n", png);
    return false;
  }
  FILE* gp = ::popen("gnuplot", "w");
  if (gp == nullptr) {
    fmt::print(stderr, "vinesim: warning: cannot start gnuplot: {} not drawn\n", png);
    return false;
  }
  std::fwrite(script.data(), 1, script.size(), gp);
  const int status = ::pclose(gp);
  if (status != 0) {
    fmt::print(stderr, "vinesim: warning: gnuplot failed (status {}): {} not drawn\n", status, png);
    return false;
  }
  return true;
}

}  // namespace vine::cli
