// csv_rows: splits the text of a plain CSV file (no quoting) into rows of
// trimmed fields, each field with its 1-based column, for the readers that
// must report line:col for every bad field (recorded logs, measured-input
// logs). Blank lines and lines whose first non-blank character is '#' are
// skipped; a trailing CR is dropped. Pure function of the text.
#pragma once

#include <functional>
#include <string_view>
#include <vector>

namespace vine::scenes {

struct CsvField {
  std::string_view text;  // trimmed of blanks and tabs; a view into the file's text
  int col = 0;            // 1-based column of its first character (of the separator's successor when empty)
};

// Calls `row(line, fields)` for every data-bearing line in order (line
// 1-based); stops early when `row` returns false.
void forEachCsvRow(std::string_view text, const std::function<bool(int, const std::vector<CsvField>&)>& row);

}  // namespace vine::scenes
