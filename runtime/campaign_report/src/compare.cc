// SPDX-License-Identifier: MIT
#include "b720/campaign_report/compare.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <numbers>

#include "b720/campaign/dispersion.h"
#include "b720/core/format.h"
#include "b720/output/json.h"

namespace b720::campaign_report {

constexpr long kExactSeriesMaxNu = 1000;  // above, the series' nu terms cost more than the expansion's error

namespace {

/// P(|T| <= t) for t >= 0, exactly, by the finite series of Abramowitz and Stegun 26.7.3-4.
double StudentAbsCdf(double t, long nu) {
  const double th = std::atan(t / std::sqrt(static_cast<double>(nu))), c = std::cos(th), c2 = c * c;
  double term = nu % 2 == 1 ? c : 1.0, sum = term;
  for (long k = nu % 2 == 1 ? 3 : 2; k <= nu - 2; k += 2) {
    term *= c2 * static_cast<double>(k - 1) / static_cast<double>(k);
    sum += term;
  }
  if (nu % 2 == 0) return std::sin(th) * sum;
  return 2.0 / std::numbers::pi * (th + (nu > 1 ? std::sin(th) * sum : 0.0));
}

}  // namespace

double StudentQuantile(double p, long nu) {
  if (nu < 1 || !(p > 0.0 && p < 1.0)) return NAN;
  if (nu == 1) return std::tan(std::numbers::pi * (p - 0.5));
  if (nu == 2) return (2.0 * p - 1.0) / std::sqrt(2.0 * p * (1.0 - p));
  if (p < 0.5) return -StudentQuantile(1.0 - p, nu);
  if (nu <= kExactSeriesMaxNu) {
    // Bisection on the exact distribution: 2 P(T <= t) - 1 = P(|T| <= t).
    double lo = 0.0, hi = 1.0;
    while (StudentAbsCdf(hi, nu) < 2.0 * p - 1.0) hi *= 2.0;
    for (int k = 0; k < 100; ++k) {
      const double mid = 0.5 * (lo + hi);
      (StudentAbsCdf(mid, nu) < 2.0 * p - 1.0 ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  }
  // The normal quantile by bisection on the complement (dispersion.h's upper tail), then the
  // Cornish-Fisher expansion in 1/nu (Abramowitz and Stegun 26.7.5), within 1e-9 at these nu.
  double lo = 0.0, hi = 40;  // the normal's quantile at 1 - 1e-300 is below 40
  for (int k = 0; k < 200; ++k) {
    const double mid = 0.5 * (lo + hi);
    (1.0 - campaign::NormalUpperTail(mid) < p ? lo : hi) = mid;
  }
  const double z = 0.5 * (lo + hi), z2 = z * z, n = static_cast<double>(nu);
  // A&S 26.7.5's coefficients, whole numbers (written as integers: polynomial coefficients, not data).
  const double g1 = (z2 + 1) * z / 4;
  const double g2 = ((5 * z2 + 16) * z2 + 3) * z / 96;
  const double g3 = (((3 * z2 + 19) * z2 + 17) * z2 - 15) * z / 384;
  const double g4 = ((((79 * z2 + 776) * z2 + 1482) * z2 - 1920) * z2 - 945) * z / 92160;
  return z + g1 / n + g2 / (n * n) + g3 / (n * n * n) + g4 / (n * n * n * n);
}

std::optional<Comparison> Compare(const CampaignRuns& a, const CampaignRuns& b, const std::vector<std::string>& metrics, int top, std::string* err) {
  if (const std::string twice = Repeated(metrics); !twice.empty()) {
    *err = "--metric " + twice + ": error: given twice";
    return std::nullopt;
  }
  Comparison c;
  c.a_name = a.name;
  c.b_name = b.name;
  c.a_dir = a.dir;
  c.b_dir = b.dir;
  const auto summary = [](const CampaignRuns& x) { return (std::filesystem::path(x.dir) / "summary.json").string(); };
  if (!a.has_summary || !b.has_summary) {
    *err = summary(a.has_summary ? b : a) + ": error: no summary.json: the seed that pairs the runs is unknown (compare the folders b720 campaign wrote)";
    return std::nullopt;
  }
  if (a.seed != b.seed) {
    *err = summary(b) + ": error: seed " + std::to_string(b.seed) + ", where " + summary(a) + " has " + std::to_string(a.seed) +
           ": the runs are not paired (the same run has other draws); fly both campaigns with one seed";
    return std::nullopt;
  }
  if (a.runs != b.runs) {
    *err = summary(b) + ": error: " + std::to_string(b.runs) + " runs, where " + summary(a) + " has " + std::to_string(a.runs) +
           ": compare campaigns of the same run count";
    return std::nullopt;
  }
  c.seed = a.seed;
  c.runs = a.runs;
  c.outcomes = OutcomeOrder({&a, &b});
  c.metrics = metrics;
  std::vector<ColumnValues> am, bm;
  for (const std::string& m : metrics) {
    std::optional<ColumnValues> x = Column(a, m, "--metric " + m, err);
    if (!x) return std::nullopt;
    std::optional<ColumnValues> y = Column(b, m, "--metric " + m, err);
    if (!y) return std::nullopt;
    if (!x->numeric || !y->numeric) {
      *err = "--metric " + m + ": error: column '" + m + "' holds words, not numbers: a paired difference needs numbers";
      return std::nullopt;
    }
    am.push_back(std::move(*x));
    bm.push_back(std::move(*y));
  }
  std::map<long, std::size_t> b_row;
  for (std::size_t r = 0; r < b.run.size(); ++r) b_row[b.run[r]] = r;
  std::vector<std::pair<std::size_t, std::size_t>> rows;  // (A's row, B's row), in A's run order
  for (std::size_t r = 0; r < a.run.size(); ++r) {
    if (const auto it = b_row.find(a.run[r]); it != b_row.end()) rows.emplace_back(r, it->second);
  }
  std::sort(rows.begin(), rows.end(), [&](const auto& x, const auto& y) { return a.run[x.first] < a.run[y.first]; });
  const long only_a = static_cast<long>(a.run.size() - rows.size()), only_b = static_cast<long>(b.run.size() - rows.size());
  if (only_a > 0 || only_b > 0) {
    c.warnings.push_back(std::to_string(rows.size()) + " runs in both are compared; " + std::to_string(only_a) + " flown in " + a.dir + " only and " +
                         std::to_string(only_b) + " in " + b.dir + " only are left out (an interrupted campaign?)");
  }
  // The draws: a column both have before `outcome` (a dispersion) should hold the same values.
  const int a_out = a.table.Column("outcome");
  for (int k = 0; k < a_out; ++k) {
    const std::string& name = a.table.header[k];
    const int kb = b.table.Column(name);
    if (name == "run" || kb < 0 || kb >= b.table.Column("outcome")) continue;
    long differ = 0;
    for (const auto& [ra, rb] : rows) differ += a.table.rows[ra][k] != b.table.rows[rb][kb] ? 1 : 0;
    if (differ > 0) {
      c.warnings.push_back(name + " differs in " + std::to_string(differ) + " of the paired runs: the two campaigns disperse it differently, so those runs differ in more than the change compared");
    }
  }
  c.transitions.assign(c.outcomes.size(), std::vector<long>(c.outcomes.size(), 0));
  const auto index = [&](const std::string& o) { return static_cast<std::size_t>(std::find(c.outcomes.begin(), c.outcomes.end(), o) - c.outcomes.begin()); };
  for (const auto& [ra, rb] : rows) {
    PairedRun p;
    p.run = a.run[ra];
    p.a_outcome = a.outcome[ra];
    p.b_outcome = b.outcome[rb];
    ++c.transitions[index(p.a_outcome)][index(p.b_outcome)];
    for (std::size_t m = 0; m < metrics.size(); ++m) {
      p.a.push_back(am[m].number[ra]);
      p.b.push_back(bm[m].number[rb]);
    }
    c.paired.push_back(std::move(p));
  }
  for (std::size_t m = 0; m < metrics.size(); ++m) {
    PairedDifference d;
    d.metric = metrics[m];
    std::vector<double> diff;
    for (const PairedRun& p : c.paired) {
      const bool x = std::isfinite(p.a[m]), y = std::isfinite(p.b[m]);
      if (x && y) diff.push_back(p.b[m] - p.a[m]);
      d.a_only += x && !y ? 1 : 0;
      d.b_only += y && !x ? 1 : 0;
    }
    const campaign::Moments mo = campaign::Describe(diff);
    d.n = mo.n;
    d.mean = mo.mean;
    d.sd = mo.sd;
    if (mo.n >= 2) {
      const double half = StudentQuantile(0.975, mo.n - 1) * mo.sd / std::sqrt(static_cast<double>(mo.n));
      d.lo = mo.mean - half;
      d.hi = mo.mean + half;
    }
    c.differences.push_back(d);
  }
  std::vector<std::size_t> order(c.paired.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  const auto change = [&](std::size_t k) {
    const PairedRun& p = c.paired[k];
    const double d = metrics.empty() ? NAN : std::fabs(p.b[0] - p.a[0]);
    return std::isfinite(d) ? d : -1.0;  // a difference that cannot be taken sorts last
  };
  std::stable_sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) {
    const bool cx = c.paired[x].a_outcome != c.paired[x].b_outcome, cy = c.paired[y].a_outcome != c.paired[y].b_outcome;
    if (cx != cy) return cx;
    return change(x) > change(y);
  });
  order.resize(std::min<std::size_t>(order.size(), static_cast<std::size_t>(std::max(0, top))));
  c.top = order;
  return c;
}

namespace {

std::string Num(double v, int digits) {
  if (!std::isfinite(v)) return "-";
  char s[64];
  std::snprintf(s, sizeof s, "%.*f", digits, v);
  return s;
}

std::string Pad(const std::string& s, std::size_t w) { return s.size() >= w ? s : std::string(w - s.size(), ' ') + s; }

std::string Table(const std::vector<std::vector<std::string>>& cells) {
  std::vector<std::size_t> w(cells.front().size(), 0);
  for (const auto& line : cells) {
    for (std::size_t k = 0; k < line.size(); ++k) w[k] = std::max(w[k], line[k].size());
  }
  std::string s;
  for (const auto& line : cells) {
    std::string l;
    for (std::size_t k = 0; k < line.size(); ++k) l += (k ? "  " : "") + (k == 0 ? line[k] + std::string(w[k] - line[k].size(), ' ') : Pad(line[k], w[k]));
    while (!l.empty() && l.back() == ' ') l.pop_back();
    s += l + "\n";
  }
  return s;
}

}  // namespace

std::string ComparisonText(const Comparison& c) {
  std::string s = "A " + c.a_name + " (" + c.a_dir + ") against B " + c.b_name + " (" + c.b_dir + "): " + std::to_string(c.paired.size()) +
                  " paired runs, seed " + std::to_string(c.seed) + "\n\n";
  s += "outcomes: rows A, columns B\n";
  std::vector<std::vector<std::string>> t;
  std::vector<std::string> head = {"A \\ B"};
  for (const std::string& o : c.outcomes) head.push_back(o);
  head.push_back("total");
  t.push_back(head);
  std::vector<long> col(c.outcomes.size(), 0);
  for (std::size_t i = 0; i < c.outcomes.size(); ++i) {
    std::vector<std::string> line = {c.outcomes[i]};
    long sum = 0;
    for (std::size_t j = 0; j < c.outcomes.size(); ++j) {
      line.push_back(std::to_string(c.transitions[i][j]));
      sum += c.transitions[i][j];
      col[j] += c.transitions[i][j];
    }
    line.push_back(std::to_string(sum));
    t.push_back(line);
  }
  std::vector<std::string> total = {"total"};
  for (const long n : col) total.push_back(std::to_string(n));
  total.push_back(std::to_string(c.paired.size()));
  t.push_back(total);
  s += Table(t) + "\npaired differences B - A (runs with a value in both; Student t 95 % interval of the mean)\n";
  t = {{"metric", "n", "mean", "sd", "95 % lo", "95 % hi", "A only", "B only"}};
  for (const PairedDifference& d : c.differences) {
    t.push_back({d.metric, std::to_string(d.n), Num(d.mean, 3), Num(d.sd, 3), Num(d.lo, 3), Num(d.hi, 3), std::to_string(d.a_only), std::to_string(d.b_only)});
  }
  s += Table(t);
  if (!c.top.empty()) {
    s += "\nthe runs that changed most (outcome changed first, then |B - A| of " + (c.metrics.empty() ? std::string("-") : c.metrics[0]) + ")\n";
    t = {{"run", "A", "B"}};
    for (const std::string& m : c.metrics) {
      t[0].push_back(m + " A");
      t[0].push_back("B");
    }
    for (const std::size_t k : c.top) {
      const PairedRun& p = c.paired[k];
      std::vector<std::string> line = {std::to_string(p.run), p.a_outcome, p.b_outcome};
      for (std::size_t m = 0; m < c.metrics.size(); ++m) {
        line.push_back(Num(p.a[m], 2));
        line.push_back(Num(p.b[m], 2));
      }
      t.push_back(line);
    }
    s += Table(t);
  }
  return s;
}

std::string ComparisonCsv(const Comparison& c) {
  std::string s = "run,a_outcome,b_outcome";
  for (const std::string& m : c.metrics) s += "," + m + ":a," + m + ":b," + m + ":b_minus_a";
  s += "\n";
  for (const PairedRun& p : c.paired) {
    s += std::to_string(p.run) + "," + p.a_outcome + "," + p.b_outcome;
    for (std::size_t m = 0; m < c.metrics.size(); ++m) {
      core::AppendNumberOrEmpty(&(s += ','), p.a[m]);
      core::AppendNumberOrEmpty(&(s += ','), p.b[m]);
      core::AppendNumberOrEmpty(&(s += ','), p.b[m] - p.a[m]);
    }
    s += "\n";
  }
  return s;
}

std::string ComparisonJson(const Comparison& c) {
  sim::JsonWriter w;
  w.BeginObject().Key("a").BeginObject().Key("campaign").Value(c.a_name).Key("dir").Value(c.a_dir).EndObject();
  w.Key("b").BeginObject().Key("campaign").Value(c.b_name).Key("dir").Value(c.b_dir).EndObject();
  w.Key("seed").Value(static_cast<unsigned long>(c.seed)).Key("runs").Value(c.runs).Key("paired_runs").Value(static_cast<long>(c.paired.size()));
  w.Key("outcomes").BeginArray();
  for (const std::string& o : c.outcomes) w.Value(o);
  w.EndArray().Key("transitions").BeginArray();
  for (const auto& row : c.transitions) {
    w.BeginArray();
    for (const long n : row) w.Value(n);
    w.EndArray();
  }
  w.EndArray().Key("differences").BeginObject();
  for (const PairedDifference& d : c.differences) {
    w.Key(d.metric).BeginObject().Key("n").Value(d.n).Key("mean").Value(d.mean).Key("sd").Value(d.sd);
    w.Key("t95").BeginArray().Value(d.lo).Value(d.hi).EndArray().Key("a_only").Value(d.a_only).Key("b_only").Value(d.b_only).EndObject();
  }
  w.EndObject().Key("changed_most").BeginArray();
  for (const std::size_t k : c.top) {
    const PairedRun& p = c.paired[k];
    w.BeginObject().Key("run").Value(p.run).Key("a_outcome").Value(p.a_outcome).Key("b_outcome").Value(p.b_outcome).EndObject();
  }
  w.EndArray().Key("warnings").BeginArray();
  for (const std::string& x : c.warnings) w.Value(x);
  w.EndArray().Key("method").BeginObject();
  w.Key("pairing").Value("run i of A with run i of B: the same seed gives the same draws; runs in one only are left out");
  w.Key("transitions").Value("rows: A's outcome, columns: B's, in the order of outcomes");
  w.Key("differences").Value("B - A over the runs with a value in both; mean, sample sd (n - 1), Student t 95 % interval of the mean");
  w.EndObject().EndObject();
  return w.str() + "\n";
}

}  // namespace b720::campaign_report
