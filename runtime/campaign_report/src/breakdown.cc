// SPDX-License-Identifier: MIT
#include "b720/campaign_report/breakdown.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "b720/core/format.h"
#include "b720/output/json.h"

namespace b720::campaign_report {

using campaign::Describe;
using campaign::Wilson95;

std::optional<ByArgument> ParseBy(const std::string& text, std::string* err) {
  ByArgument a;
  a.text = text;
  const std::size_t eq = text.find('=');
  a.column = text.substr(0, eq);
  if (a.column.empty()) {
    *err = "--by " + text + ": error: no column name before '='";
    return std::nullopt;
  }
  if (eq == std::string::npos) return a;
  const std::string list = text.substr(eq + 1);
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = list.find(',', start);
    const std::string item = list.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    const std::optional<double> x = CellNumber(item);
    if (!x) {
      *err = "--by " + text + ": error: bin edge '" + item + "' is not a finite number (give EDGES as E0,E1,... in the column's unit)";
      return std::nullopt;
    }
    if (!a.edges.empty() && !(*x > a.edges.back())) {
      *err = "--by " + text + ": error: bin edges must be strictly increasing (" + item + " after " + core::FormatShortest(a.edges.back()) + ")";
      return std::nullopt;
    }
    a.edges.push_back(*x);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (a.edges.size() < 2) {
    *err = "--by " + text + ": error: give at least two bin edges (one bin is E0,E1)";
    return std::nullopt;
  }
  return a;
}

std::string Bin::Label() const {
  switch (kind) {
    case Kind::kBelow: return "< " + core::FormatShortest(hi);
    case Kind::kAbove: return "> " + core::FormatShortest(lo);
    case Kind::kNoValue: return "(no value)";
    case Kind::kWord: return word;
    case Kind::kRange: break;
  }
  return "[" + core::FormatShortest(lo) + ", " + core::FormatShortest(hi) + (closed ? "]" : ")");
}

std::vector<double> DefaultEdges(double min, double max) {
  if (!(max > min)) return {min, max};
  constexpr int kAboutBins = 5;
  constexpr double kRoundWidths[] = {1, 2, 2.5, 5, 10};  // x 10^k
  const double target = (max - min) / kAboutBins;
  const double decade = std::pow(10, std::floor(std::log10(target)));
  double step = decade;
  for (const double m : kRoundWidths) {
    if (m * decade <= target) step = m * decade;
  }
  const double first = std::floor(min / step), last = std::ceil(max / step);
  std::vector<double> e;
  for (double k = first; k <= last; k += 1.0) e.push_back(k * step);  // k * step: no running sum's drift
  if (e.size() < 2) e.push_back((last + 1.0) * step);
  return e;
}

namespace {

/// The bins of one column and each row's bin.
std::optional<Binning> BinColumn(const CampaignRuns& c, const ByArgument& a, std::vector<std::size_t>* row_bin, std::string* err) {
  const std::optional<ColumnValues> v = Column(c, a.column, "--by " + a.text, err);
  if (!v) return std::nullopt;
  Binning b;
  b.column = a.column;
  b.numeric = v->numeric;
  const std::size_t n = c.table.rows.size();
  row_bin->assign(n, 0);
  if (!v->numeric) {
    if (!a.edges.empty()) {
      *err = "--by " + a.text + ": error: column '" + a.column + "' of " + c.runs_csv + " holds words (line " + std::to_string(v->first_word_line) + ": '" +
             v->text(v->first_word) + "', not a finite number), not numbers: give it without edges, it is binned by its values";
      return std::nullopt;
    }
    std::vector<std::string> words;
    for (std::size_t r = 0; r < n; ++r) words.push_back(v->text(r));
    std::sort(words.begin(), words.end());
    words.erase(std::unique(words.begin(), words.end()), words.end());
    for (const std::string& w : words) {
      Bin x;
      x.kind = Bin::Kind::kWord;
      x.word = w;
      b.bins.push_back(x);
    }
    for (std::size_t r = 0; r < n; ++r) (*row_bin)[r] = std::lower_bound(words.begin(), words.end(), v->text(r)) - words.begin();
    b.rule = "one bin per value, sorted";
    return b;
  }
  double lo = INFINITY, hi = -INFINITY;
  for (const double x : v->number) {
    if (std::isfinite(x)) lo = std::min(lo, x), hi = std::max(hi, x);
  }
  if (!a.edges.empty()) {
    b.edges = a.edges;
    b.rule = "edges given";
  } else if (std::isfinite(lo)) {
    b.edges = DefaultEdges(lo, hi);
    b.rule = "default: about 5 bins of a round width (1, 2, 2.5 or 5 x 10^k) covering the values";
  } else {
    b.rule = "no values";
  }
  // Bins: below the first edge, the ranges, above the last, no value; those without a run are dropped below.
  const std::size_t ranges = b.edges.size() >= 2 ? b.edges.size() - 1 : 0;
  std::vector<Bin> all;
  const auto bin = [](Bin::Kind kind, double lo, double hi, bool closed) {
    Bin x;
    x.kind = kind;
    x.lo = lo;
    x.hi = hi;
    x.closed = closed;
    return x;
  };
  all.push_back(bin(Bin::Kind::kBelow, NAN, b.edges.empty() ? NAN : b.edges.front(), false));
  for (std::size_t k = 0; k < ranges; ++k) all.push_back(bin(Bin::Kind::kRange, b.edges[k], b.edges[k + 1], k + 1 == ranges));
  all.push_back(bin(Bin::Kind::kAbove, b.edges.empty() ? NAN : b.edges.back(), NAN, false));
  all.push_back(bin(Bin::Kind::kNoValue, NAN, NAN, false));
  std::vector<std::size_t> raw(n);
  std::vector<bool> used(all.size(), false);
  for (std::size_t r = 0; r < n; ++r) {
    const double x = v->number[r];
    std::size_t k;
    if (std::isnan(x)) k = all.size() - 1;
    else if (ranges == 0 || x < b.edges.front()) k = 0;
    else if (x > b.edges.back()) k = all.size() - 2;
    else k = 1 + std::min<std::size_t>(ranges - 1, std::upper_bound(b.edges.begin(), b.edges.end(), x) - b.edges.begin() - 1);
    raw[r] = k;
    used[k] = true;
  }
  std::vector<std::size_t> index(all.size(), 0);
  for (std::size_t k = 0; k < all.size(); ++k) {
    // Every range is kept (an empty bin is a result too); the others only when a run falls there.
    if (used[k] || all[k].kind == Bin::Kind::kRange) {
      index[k] = b.bins.size();
      b.bins.push_back(all[k]);
    }
  }
  for (std::size_t r = 0; r < n; ++r) (*row_bin)[r] = index[raw[r]];
  return b;
}

std::string Fixed(double v, int digits) {
  if (!std::isfinite(v)) return "-";
  char s[64];
  std::snprintf(s, sizeof s, "%.*f", digits, v);
  return s;
}

std::string Pad(const std::string& s, std::size_t w) { return s.size() >= w ? s : s + std::string(w - s.size(), ' '); }

}  // namespace

std::optional<Breakdown> MakeBreakdown(const CampaignRuns& c, const std::vector<ByArgument>& by, const std::vector<std::string>& metrics,
                                       std::string* err) {
  // A column given twice would bin or average it twice, under one name: a mistake to name.
  for (std::size_t i = 0; i < by.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (by[i].column == by[j].column) {
        *err = "--by " + by[i].text + ": error: column '" + by[i].column + "' is already binned by --by " + by[j].text;
        return std::nullopt;
      }
    }
  }
  if (const std::string twice = Repeated(metrics); !twice.empty()) {
    *err = "--metric " + twice + ": error: given twice";
    return std::nullopt;
  }
  Breakdown b;
  b.campaign = c.name;
  b.runs_csv = c.runs_csv;
  b.runs = static_cast<long>(c.table.rows.size());
  b.outcomes = OutcomeOrder({&c});
  b.metrics = metrics;
  std::vector<std::vector<std::size_t>> row_bins;
  for (const ByArgument& a : by) {
    std::vector<std::size_t> rb;
    std::optional<Binning> bin = BinColumn(c, a, &rb, err);
    if (!bin) return std::nullopt;
    b.by.push_back(std::move(*bin));
    row_bins.push_back(std::move(rb));
  }
  std::vector<std::vector<double>> metric_values;
  for (const std::string& m : metrics) {
    const std::optional<ColumnValues> v = Column(c, m, "--metric " + m, err);
    if (!v) return std::nullopt;
    if (!v->numeric) {
      *err = "--metric " + m + ": error: column '" + m + "' of " + c.runs_csv + " holds words, not numbers (line " + std::to_string(v->first_word_line) + ": '" +
           v->text(v->first_word) + "', not a finite number): a metric's mean needs numbers";
      return std::nullopt;
    }
    metric_values.push_back(v->number);
  }
  // The cross product of the bins, first binning outermost.
  std::size_t cells = 1;
  for (const Binning& x : b.by) cells *= x.bins.size();
  std::vector<std::vector<std::size_t>> members(cells);
  for (std::size_t r = 0; r < c.table.rows.size(); ++r) {
    std::size_t cell = 0;
    for (std::size_t k = 0; k < b.by.size(); ++k) cell = cell * b.by[k].bins.size() + row_bins[k][r];
    members[cell].push_back(r);
  }
  for (std::size_t cell = 0; cell < cells; ++cell) {
    BreakdownRow row;
    row.bin.resize(b.by.size());
    std::size_t rest = cell;
    for (std::size_t k = b.by.size(); k-- > 0;) {
      row.bin[k] = rest % b.by[k].bins.size();
      rest /= b.by[k].bins.size();
    }
    // With two binnings a combination without runs says nothing; one binning keeps its empty ranges.
    if (members[cell].empty() && b.by.size() > 1) continue;
    row.n = static_cast<long>(members[cell].size());
    row.count.assign(b.outcomes.size(), 0);
    for (const std::size_t r : members[cell]) {
      ++row.count[std::find(b.outcomes.begin(), b.outcomes.end(), c.outcome[r]) - b.outcomes.begin()];
    }
    for (const long k : row.count) row.wilson95.push_back(Wilson95(k, row.n));
    for (const std::vector<double>& mv : metric_values) {
      std::vector<double> x;
      for (const std::size_t r : members[cell]) x.push_back(mv[r]);
      row.metric.push_back(Describe(x));
    }
    b.rows.push_back(std::move(row));
  }
  return b;
}

std::string BreakdownText(const Breakdown& b) {
  std::string by;
  for (const Binning& x : b.by) (by += by.empty() ? "" : " x ") += x.column;
  std::string s = b.campaign + " (" + b.runs_csv + "): " + std::to_string(b.runs) + " runs by " + by + "\n";
  for (const Binning& x : b.by) s += "  " + x.column + ": " + x.rule + "\n";
  s += "  outcome: fraction of the bin's runs [Wilson 95 %]; metrics: mean over the bin's runs with a value\n\n";
  std::vector<std::size_t> width;
  std::vector<std::string> head;
  for (const Binning& x : b.by) head.push_back(x.column);
  head.push_back("n");
  for (const std::string& o : b.outcomes) head.push_back(o);
  for (const std::string& m : b.metrics) head.push_back(m);
  std::vector<std::vector<std::string>> cells;
  for (const BreakdownRow& r : b.rows) {
    std::vector<std::string> line;
    for (std::size_t k = 0; k < b.by.size(); ++k) line.push_back(b.by[k].bins[r.bin[k]].Label());
    line.push_back(std::to_string(r.n));
    for (std::size_t o = 0; o < b.outcomes.size(); ++o) {
      line.push_back(r.n == 0 ? "-" : Fixed(static_cast<double>(r.count[o]) / r.n, 3) + " [" + Fixed(r.wilson95[o].lo, 3) + ", " + Fixed(r.wilson95[o].hi, 3) + "]");
    }
    for (const campaign::Moments& m : r.metric) line.push_back(Fixed(m.mean, 2));
    cells.push_back(std::move(line));
  }
  for (std::size_t k = 0; k < head.size(); ++k) {
    std::size_t w = head[k].size();
    for (const auto& line : cells) w = std::max(w, line[k].size());
    width.push_back(w);
  }
  const auto put = [&](const std::vector<std::string>& line) {
    std::string l;
    for (std::size_t k = 0; k < line.size(); ++k) l += (k ? "  " : "") + Pad(line[k], width[k]);
    while (!l.empty() && l.back() == ' ') l.pop_back();
    s += l + "\n";
  };
  put(head);
  for (const auto& line : cells) put(line);
  return s;
}

namespace {

void CsvField(std::string* out, const std::string& f) {
  if (f.find_first_of(",\"\r\n") == std::string::npos) {
    *out += f;
    return;
  }
  *out += '"';
  for (const char ch : f) (*out += ch) += ch == '"' ? "\"" : "";
  *out += '"';
}

}  // namespace

std::string BreakdownCsv(const Breakdown& b) {
  std::string s;
  std::vector<std::string> head;
  for (const Binning& x : b.by) {
    head.push_back(x.column);
    head.push_back(x.column + ":lo");
    head.push_back(x.column + ":hi");
  }
  head.push_back("n");
  for (const std::string& o : b.outcomes) {
    for (const char* f : {"count", "fraction", "wilson95_lo", "wilson95_hi"}) head.push_back(o + ":" + f);
  }
  for (const std::string& m : b.metrics) {
    for (const char* f : {"n", "mean", "sd"}) head.push_back(m + ":" + f);
  }
  for (std::size_t k = 0; k < head.size(); ++k) CsvField(&(s += k ? "," : ""), head[k]);
  s += "\n";
  for (const BreakdownRow& r : b.rows) {
    std::string l;
    for (std::size_t k = 0; k < b.by.size(); ++k) {
      const Bin& bin = b.by[k].bins[r.bin[k]];
      CsvField(&(l += k ? "," : ""), bin.Label());
      core::AppendNumberOrEmpty(&(l += ','), bin.lo);
      core::AppendNumberOrEmpty(&(l += ','), bin.hi);
    }
    (l += ',') += std::to_string(r.n);
    for (std::size_t o = 0; o < b.outcomes.size(); ++o) {
      (l += ',') += std::to_string(r.count[o]);
      core::AppendNumberOrEmpty(&(l += ','), r.n > 0 ? static_cast<double>(r.count[o]) / r.n : NAN);
      core::AppendNumberOrEmpty(&(l += ','), r.wilson95[o].lo);
      core::AppendNumberOrEmpty(&(l += ','), r.wilson95[o].hi);
    }
    for (const campaign::Moments& m : r.metric) {
      (l += ',') += std::to_string(m.n);
      core::AppendNumberOrEmpty(&(l += ','), m.mean);
      core::AppendNumberOrEmpty(&(l += ','), m.sd);
    }
    s += l + "\n";
  }
  return s;
}

std::string BreakdownJson(const Breakdown& b) {
  sim::JsonWriter w;
  w.BeginObject().Key("campaign").Value(b.campaign).Key("runs_csv").Value(b.runs_csv).Key("runs").Value(b.runs);
  w.Key("by").BeginArray();
  for (const Binning& x : b.by) {
    w.BeginObject().Key("column").Value(x.column).Key("kind").Value(x.numeric ? "numeric" : "words").Key("rule").Value(x.rule);
    w.Key("edges").BeginArray();
    for (const double e : x.edges) w.Value(e);
    w.EndArray().EndObject();
  }
  w.EndArray().Key("outcomes").BeginArray();
  for (const std::string& o : b.outcomes) w.Value(o);
  w.EndArray().Key("metrics").BeginArray();
  for (const std::string& m : b.metrics) w.Value(m);
  w.EndArray().Key("rows").BeginArray();
  for (const BreakdownRow& r : b.rows) {
    w.BeginObject().Key("bins").BeginArray();
    for (std::size_t k = 0; k < b.by.size(); ++k) {
      const Bin& bin = b.by[k].bins[r.bin[k]];
      w.BeginObject().Key("label").Value(bin.Label()).Key("lo").Value(bin.lo).Key("hi").Value(bin.hi).EndObject();
    }
    w.EndArray().Key("n").Value(r.n).Key("outcomes").BeginObject();
    for (std::size_t o = 0; o < b.outcomes.size(); ++o) {
      w.Key(b.outcomes[o]).BeginObject().Key("count").Value(r.count[o]).Key("fraction").Value(r.n > 0 ? static_cast<double>(r.count[o]) / r.n : NAN);
      w.Key("wilson95").BeginArray().Value(r.wilson95[o].lo).Value(r.wilson95[o].hi).EndArray().EndObject();
    }
    w.EndObject().Key("metrics").BeginObject();
    for (std::size_t m = 0; m < b.metrics.size(); ++m) {
      w.Key(b.metrics[m]).BeginObject().Key("n").Value(r.metric[m].n).Key("mean").Value(r.metric[m].mean).Key("sd").Value(r.metric[m].sd).EndObject();
    }
    w.EndObject().EndObject();
  }
  w.EndArray().Key("method").BeginObject();
  w.Key("bins").Value("numeric: [lo, hi), the last [lo, hi]; runs below the first edge, above the last, or without a value get bins of their own; words: one bin per value");
  w.Key("fraction").Value("the bin's runs with that outcome over the bin's runs");
  w.Key("wilson95").Value("Wilson score interval at 95 % for that fraction");
  w.Key("metrics").Value("mean and sample sd (n - 1) over the bin's runs with a value");
  w.EndObject().EndObject();
  return w.str() + "\n";
}

}  // namespace b720::campaign_report
