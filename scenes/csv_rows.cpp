#include "scenes/csv_rows.h"

namespace vine::scenes {

void forEachCsvRow(std::string_view text, const std::function<bool(int, const std::vector<CsvField>&)>& row) {
  std::vector<CsvField> fields;
  int line_no = 0;
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    const std::size_t first = line.find_first_not_of(" \t");
    if (first == std::string_view::npos || line[first] == '#') continue;
    fields.clear();
    std::size_t start = 0;
    while (true) {
      const std::size_t comma = line.find(',', start);
      std::string_view f = line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start);
      std::size_t lead = f.find_first_not_of(" \t");
      if (lead == std::string_view::npos) lead = f.size();
      f.remove_prefix(lead);
      while (!f.empty() && (f.back() == ' ' || f.back() == '\t')) f.remove_suffix(1);
      fields.push_back({f, static_cast<int>(start + lead) + 1});
      if (comma == std::string_view::npos) break;
      start = comma + 1;
    }
    if (!row(line_no, fields)) return;
  }
}

}  // namespace vine::scenes
