// SPDX-License-Identifier: MIT
#include "b720/cli/coeff_command.h"

#include "b720/core/format.h"

#include <charconv>
#include <cmath>
#include <cstring>
#include <map>

#include "b720/cli/exit_status.h"
#include "b720/cli/terminal_text.h"
#include "b720/tables/registry.h"

namespace b720::cli {
namespace {

bool ParseDouble(std::string_view text, double* v) {
  const char* first = text.data();
  const char* last = text.data() + text.size();
  if (first != last && *first == '+') ++first;
  const auto res = std::from_chars(first, last, *v);
  return res.ec == std::errc() && res.ptr == last && std::isfinite(*v);
}

std::string InputList(const tables::RegistryEntry& e) {
  std::string s;
  for (const auto& in : e.inputs) {
    if (!s.empty()) s += " ";
    s += std::string(in.name) + "=<" + in.unit + ">";
  }
  return s.empty() ? "(no inputs)" : s;
}

}  // namespace


int RunCoeff(std::string_view id, const std::vector<std::string>& assignments, std::ostream& out,
             std::ostream& err) {
  const tables::RegistryEntry* e = tables::FindEntry(id);
  if (e == nullptr) {
    err << "b720 coeff: error: no entry with id '" << EscapeForTerminal(id) << "' (b720 coeff --list shows them)\n";
    return kExitUsage;
  }
  std::map<std::string, double, std::less<>> given;
  for (const auto& a : assignments) {
    const auto eq = a.find('=');
    double v = 0.0;
    if (eq == std::string::npos || eq == 0) {
      err << "b720 coeff: error: '" << EscapeForTerminal(a) << "' is not NAME=VALUE\n";
      return kExitUsage;
    }
    if (!ParseDouble(std::string_view(a).substr(eq + 1), &v)) {
      err << "b720 coeff: error: value of '" << EscapeForTerminal(a.substr(0, eq)) << "' is not a finite number: '"
          << EscapeForTerminal(a.substr(eq + 1)) << "'\n";
      return kExitUsage;
    }
    if (!given.emplace(a.substr(0, eq), v).second) {
      err << "b720 coeff: error: '" << EscapeForTerminal(a.substr(0, eq)) << "' is given twice\n";
      return kExitUsage;
    }
  }
  std::vector<double> args;
  for (const auto& in : e->inputs) {
    const auto it = given.find(in.name);
    if (it == given.end()) {
      err << "b720 coeff: error: " << e->id << " needs " << InputList(*e) << "; '" << in.name
          << "' is missing\n";
      return kExitUsage;
    }
    if (it->second < in.lo || it->second > in.hi) {
      err << "b720 coeff: warning: " << in.name << "=" << core::FormatShortest(it->second)
          << " is outside [" << core::FormatShortest(in.lo) << ", " << core::FormatShortest(in.hi) << "] "
          << in.unit << "; the entry's out-of-range policy applies\n";
    }
    args.push_back(it->second);
    given.erase(it);
  }
  if (!given.empty()) {
    err << "b720 coeff: error: " << e->id << " has no input '" << EscapeForTerminal(given.begin()->first) << "' (it takes "
        << InputList(*e) << ")\n";
    return kExitUsage;
  }
  const double v = e->eval(args.data());
  if (!std::isfinite(v)) {
    // No number to print: an infinity is as much a failure as a NaN (e.g. a division by ve=0).
    std::string at;
    for (std::size_t i = 0; i < args.size(); ++i) at += std::string(i ? " " : "") + e->inputs[i].name + "=" + core::FormatShortest(args[i]);
    err << "b720 coeff: error: " << e->id << " is not finite (" << (std::isnan(v) ? "nan" : v > 0 ? "inf" : "-inf") << ") at "
        << (at.empty() ? "(no inputs)" : at) << "\n";
    return kExitNotFinite;
  }
  out << e->id << " = " << core::FormatShortest(v) << " [" << e->unit << "]\n";
  return kExitSuccess;
}

void ListEntries(std::ostream& out) {
  for (const auto& e : tables::AllEntries()) {
    out << e.id << "  " << e.kind << "  [" << e.unit << "]  " << InputList(e) << "  " << e.provenance
        << "  (" << e.source << ")\n";
  }
}

void PrintDataSummary(std::ostream& out) {
  const auto c = tables::CountProvenance();
  out << "b720 data set: " << (c.report + c.erratum + c.estimated) << " entries\n"
      << "  report     " << c.report << "\n"
      << "  erratum    " << c.erratum << "\n"
      << "  estimated  " << c.estimated << "\n"
      << "Per-datum sources and estimate bases: docs/data-sheet.md\n";
}

}  // namespace b720::cli
