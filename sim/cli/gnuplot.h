// gnuplot: how the CLI's plots (bench, fit) reach gnuplot: quoting for its
// scripts, and one run of it on a script through a pipe.
#pragma once

#include <string>

namespace vine::cli {

// A string as a gnuplot single-quoted literal ('' for each ').
std::string gnuplotQuoted(const std::string& s);

// Feeds `script` (which sets its own terminal and output) to gnuplot; false,
// with a warning on stderr naming `png`, when gnuplot is not on PATH, does
// not start or fails. A missing plot is never an error of the command.
bool runGnuplot(const std::string& script, const std::string& png);

}  // namespace vine::cli
