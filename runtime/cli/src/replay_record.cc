// SPDX-License-Identifier: MIT
#include "b720/cli/replay_record.h"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <set>

#include "b720/core/format.h"
#include "b720/output/csv_row.h"
#include "b720/tables/common/input_limits_constants.h"

namespace b720::cli {
namespace {

namespace lim = tables::common;

// What StateAt cannot do without: the aircraft's position, speed and attitude.
constexpr const char* kRequired[] = {"t_s", "north_ft", "east_ft", "h_ft", "V_fps", "alpha_deg", "theta_deg", "phi_deg", "psi_deg"};

/// Lines of a file read in pieces, each line and the whole file bounded.
class LineReader {
 public:
  enum class Status { kLine, kEnd, kTooLong, kTooLarge, kError };
  explicit LineReader(std::FILE* f) : f_(f) {}

  Status Next(std::string* line) {
    line->clear();
    for (;;) {
      if (at_ == end_) {
        if (eof_) return line->empty() && !partial_ ? Status::kEnd : Finish();
        const std::size_t n = std::fread(buf_, 1, sizeof buf_, f_);
        if (n == 0) {
          if (std::ferror(f_)) return Status::kError;
          eof_ = true;
          continue;
        }
        total_ += n;
        if (total_ > max_bytes_) return Status::kTooLarge;
        at_ = buf_;
        end_ = buf_ + n;
      }
      const char* nl = static_cast<const char*>(std::memchr(at_, '\n', static_cast<std::size_t>(end_ - at_)));
      const char* stop = nl ? nl : end_;
      line->append(at_, stop);
      partial_ = true;
      at_ = nl ? nl + 1 : end_;
      if (line->size() > max_line_) return Status::kTooLong;
      if (nl) return Finish();
    }
  }

 private:
  Status Finish() {
    partial_ = false;
    return Status::kLine;
  }
  std::FILE* f_;
  char buf_[1 << 16];
  const char* at_ = buf_;
  const char* end_ = buf_;
  bool eof_ = false, partial_ = false;
  std::size_t total_ = 0;
  const std::size_t max_bytes_ = static_cast<std::size_t>(lim::kReplayRecordMaxMb * 1e6);
  const std::size_t max_line_ = static_cast<std::size_t>(lim::kReplayLineMaxBytes);
};

/// The fields of a line and the byte column (from 1) each starts at.
void Split(const std::string& line, std::vector<std::string_view>* fields, std::vector<std::size_t>* cols) {
  fields->clear();
  cols->clear();
  std::size_t at = 0;
  for (;;) {
    const std::size_t comma = line.find(',', at);
    const std::size_t end = comma == std::string::npos ? line.size() : comma;
    fields->emplace_back(line.data() + at, end - at);
    cols->push_back(at + 1);
    if (comma == std::string::npos) return;
    at = comma + 1;
  }
}

std::string Where(const std::string& path, int line, std::size_t col) {
  return path + ":" + std::to_string(line) + ":" + std::to_string(col) + ": error: ";
}

}  // namespace

double Record::At(std::size_t row, const char* name) const {
  const auto it = column.find(name);
  return it == column.end() ? NAN : values[row * width + static_cast<std::size_t>(it->second)];
}

bool ReadRecord(const std::string& path, Record* r, std::string* why) {
  const std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!f) {
    *why = path + ": error: cannot be read: " + std::strerror(errno);
    return false;
  }
  LineReader in(f.get());
  std::string line;
  std::vector<std::string_view> fields;
  std::vector<std::size_t> cols;
  int lineno = 0;
  // Says why a line could not be read; false when there is none (the end of the file).
  auto next = [&]() -> bool {
    ++lineno;
    const LineReader::Status s = in.Next(&line);
    if (s == LineReader::Status::kLine) {
      if (!line.empty() && line.back() == '\r') line.pop_back();  // a record saved with CRLF endings
      return true;
    }
    if (s == LineReader::Status::kTooLong)
      *why = Where(path, lineno, 1) + "line is longer than " + std::to_string(static_cast<long>(lim::kReplayLineMaxBytes)) +
             " bytes (tables/common/input_limits.yaml replay_line_max): not a b720 record";
    else if (s == LineReader::Status::kTooLarge)
      *why = path + ": error: record is larger than " + std::to_string(static_cast<long>(lim::kReplayRecordMaxMb)) +
             " MB (tables/common/input_limits.yaml replay_record_max)";
    else if (s == LineReader::Status::kError) *why = path + ": error: cannot be read: " + std::strerror(errno);
    return false;
  };
  if (!next()) {
    if (why->empty()) *why = Where(path, 1, 1) + "empty: not a b720 record (no header)";
    return false;
  }
  // The header: each column one b720 writes, once.
  std::set<std::string, std::less<>> known;
  {
    std::string header = sim::CsvHeader();
    header.pop_back();  // its newline
    std::vector<std::string_view> names;
    std::vector<std::size_t> unused;
    Split(header, &names, &unused);
    known.insert(names.begin(), names.end());
  }
  Split(line, &fields, &cols);
  for (std::size_t k = 0; k < fields.size(); ++k) {
    const std::string name(fields[k]);
    if (!known.count(name)) {
      *why = Where(path, 1, cols[k]) + "not a b720 record: unknown column '" + name + "' (field " + std::to_string(k + 1) +
             "); a record has the columns b720 run -o writes";
      return false;
    }
    if (const auto [it, fresh] = r->column.emplace(name, static_cast<int>(k)); !fresh) {
      *why = Where(path, 1, cols[k]) + "column '" + name + "' is repeated (field " + std::to_string(k + 1) + ", first field " +
             std::to_string(it->second + 1) + ")";
      return false;
    }
  }
  for (const char* need : kRequired) {
    if (!r->column.count(need)) {
      *why = Where(path, 1, 1) + "not a b720 record: no column '" + need + "'";
      return false;
    }
  }
  r->width = fields.size();
  std::vector<bool> required(r->width, false);
  for (const char* need : kRequired) required[static_cast<std::size_t>(r->column[need])] = true;
  const std::size_t t_col = static_cast<std::size_t>(r->column["t_s"]);
  std::vector<std::string> name_of(r->width);
  for (const auto& [name, k] : r->column) name_of[static_cast<std::size_t>(k)] = name;
  // The rows: the header's field count, finite numbers, time increasing.
  while (next()) {
    Split(line, &fields, &cols);
    if (fields.size() != r->width) {
      const std::size_t col = fields.size() > r->width ? cols[r->width] : line.size() + 1;
      *why = Where(path, lineno, col) + std::to_string(fields.size()) + " fields, the header has " + std::to_string(r->width);
      return false;
    }
    for (std::size_t k = 0; k < r->width; ++k) {
      const std::string_view t = fields[k];
      const std::string at = Where(path, lineno, cols[k]) + name_of[k];
      double v = NAN;
      if (t.empty()) {
        if (required[k]) {
          *why = at + " is empty: a record's position, speed, attitude and time hold a number in every row";
          return false;
        }
      } else {
        const auto res = std::from_chars(t.data(), t.data() + t.size(), v);
        if (res.ec != std::errc() || res.ptr != t.data() + t.size() || !std::isfinite(v)) {
          // b720 writes an empty field for "no value", never nan or inf.
          *why = at + ": '" + std::string(t) + "' is not a finite number";
          return false;
        }
      }
      r->values.push_back(v);
    }
    const std::size_t n = r->rows();
    if (n > 1) {
      const double t0 = r->values[(n - 2) * r->width + t_col], t1 = r->values[(n - 1) * r->width + t_col];
      if (!(t1 > t0)) {
        *why = Where(path, lineno, cols[t_col]) + "t_s = " + std::string(fields[t_col]) + " does not increase (the row before has " +
               core::FormatShortest(t0) + ")";
        return false;
      }
    }
  }
  if (!why->empty()) return false;
  if (r->rows() == 0) {
    *why = Where(path, 2, 1) + "no rows after the header";
    return false;
  }
  return true;
}

}  // namespace b720::cli
