// SPDX-License-Identifier: MIT
#include "b720/campaign_report/csv_table.h"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

namespace b720::campaign_report {

int CsvTable::Column(const std::string& name) const {
  for (std::size_t k = 0; k < header.size(); ++k) {
    if (header[k] == name) return static_cast<int>(k);
  }
  return -1;
}

std::optional<CsvTable> ParseCsv(const std::string& text, const std::string& file, std::string* err) {
  CsvTable t;
  std::vector<std::string> record;
  std::string field;
  long line = 1, column = 1, record_line = 1, quote_line = 0, quote_column = 0;
  bool quoted = false, after_quote = false, any = false;
  const auto fail = [&](const std::string& why) {
    *err = file + ":" + std::to_string(line) + ":" + std::to_string(column) + ": error: " + why;
    return std::nullopt;
  };
  const auto end_record = [&]() -> bool {
    record.push_back(std::move(field));
    field.clear();
    if (t.header.empty()) {
      t.header = std::move(record);
    } else if (record.size() != t.header.size()) {
      *err = file + ":" + std::to_string(record_line) + ": error: " + std::to_string(record.size()) + " fields where the header has " +
             std::to_string(t.header.size());
      return false;
    } else {
      t.rows.push_back(std::move(record));
      t.row_line.push_back(record_line);
    }
    record.clear();
    return true;
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char ch = text[i];
    any = true;
    if (quoted) {
      if (ch == '"') {
        if (i + 1 < text.size() && text[i + 1] == '"') {
          field.push_back('"');
          ++i;
          ++column;
        } else {
          quoted = false;
          after_quote = true;
        }
      } else {
        field.push_back(ch);
      }
      if (ch == '\n') {
        ++line;
        column = 0;
      }
    } else if (ch == ',') {
      record.push_back(std::move(field));
      field.clear();
      after_quote = false;
    } else if (ch == '\n' || (ch == '\r' && i + 1 < text.size() && text[i + 1] == '\n')) {
      if (ch == '\r') ++i;
      if (!end_record()) return std::nullopt;
      after_quote = any = false;
      ++line;
      column = 0;
      record_line = line;
    } else if (ch == '"') {
      if (!field.empty() || after_quote) return fail("a quote inside an unquoted field (RFC 4180 quotes the whole field and doubles its quotes)");
      quoted = true;
      quote_line = line;
      quote_column = column;
    } else {
      if (after_quote) return fail("text after a field's closing quote");
      field.push_back(ch);
    }
    ++column;
  }
  if (quoted) {
    line = quote_line;
    column = quote_column;
    return fail("this quoted field is not closed by the end of the file (a quote inside a quoted field is doubled)");
  }
  if (any && !end_record()) return std::nullopt;  // a last line without its line end
  if (t.header.empty()) {
    *err = file + ": error: empty file (no header line)";
    return std::nullopt;
  }
  return t;
}

std::optional<CsvTable> ReadCsv(const std::string& path, std::string* err) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    *err = path + ": error: cannot read: " + std::strerror(errno);
    return std::nullopt;
  }
  std::ostringstream s;
  s << in.rdbuf();
  return ParseCsv(s.str(), path, err);
}

std::optional<double> CellNumber(const std::string& cell) {
  if (cell.empty()) return std::nullopt;
  const char* b = cell.data();
  const char* e = b + cell.size();
  if (*b == '+') ++b;  // from_chars takes no plus sign
  double v = 0.0;
  const auto [p, ec] = std::from_chars(b, e, v);
  if (ec != std::errc() || p != e || !std::isfinite(v)) return std::nullopt;
  return v;
}

}  // namespace b720::campaign_report
