// SPDX-License-Identifier: MIT
// _b720: run, trim, linearize, coeff and campaign through the runtime's own functions (the CLI's
// code paths), so the numbers are the command's, value for value. JSON the CLI prints is handed
// to Python as that text (b720/__init__.py parses it).

#include <array>
#include <cmath>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "b720/campaign/campaign.h"
#include "b720/campaign/executor.h"
#include "b720/campaign/outputs.h"
#include "b720/cli/trim_json.h"
#include "b720/output/csv_row.h"
#include "b720/output/run_files.h"
#include "b720/tables/registry.h"
#include "bindings.h"

namespace py = pybind11;

namespace b720::py_module {

void RaiseScenarioError(const std::string& text, const std::string& file, int line, int column, const std::string& key,
                        const std::string& message) {
  py::object type = py::module_::import("b720._errors").attr("ScenarioError");
  py::object e = type(text, file, line, column, key, message);
  PyErr_SetObject(type.ptr(), e.ptr());
  throw py::error_already_set();
}

std::shared_ptr<const sim::Scenario> Load(const std::string& source, bool is_text, const std::string& name) {
  sim::ScenarioError err;
  std::optional<sim::Scenario> sc;
  {
    py::gil_scoped_release free;
    sc = is_text ? sim::LoadScenarioText(source, name, &err) : sim::LoadScenario(source, &err);
  }
  if (!sc) RaiseScenarioError(err.Format(), err.file, err.line, err.column, err.key, err.message);
  return std::make_shared<const sim::Scenario>(std::move(*sc));
}

namespace {

/// Rows (each kCsvColumns values) into a (columns, rows) array: one contiguous array a column.
py::array_t<double> Columns(const std::vector<std::array<double, sim::kCsvColumns>>& rows) {
  py::array_t<double> a({static_cast<py::ssize_t>(sim::kCsvColumns), static_cast<py::ssize_t>(rows.size())});
  auto m = a.mutable_unchecked<2>();
  for (std::size_t r = 0; r < rows.size(); ++r) {
    for (int c = 0; c < sim::kCsvColumns; ++c) m(c, static_cast<py::ssize_t>(r)) = rows[r][c];
  }
  return a;
}

/// b720 run without its files: RunScenarioToFiles with a row sink, the summary SummaryJson's.
py::tuple Run(const std::string& source, bool is_text, const std::string& name) {
  const auto sc = Load(source, is_text, name);
  std::vector<std::array<double, sim::kCsvColumns>> rows;
  sim::RunOptions ro;
  ro.row_sink = [&rows](double t, const eom::StateVector& x, const eom::Controls& u, const eom::Outputs& y, const sim::RowExtras& e) {
    rows.push_back(sim::CsvRowValues(t, x, u, y, e));
  };
  std::ostringstream err;
  sim::RunResult res;
  std::string summary;
  {
    py::gil_scoped_release free;
    res = sim::RunScenarioToFiles(*sc, ro, err);
    summary = sim::SummaryJson(*sc, res.outcome);
  }
  return py::make_tuple(res.exit_code, res.report, err.str(), summary, Columns(rows));
}

std::vector<std::string> CsvColumnNames() {
  std::vector<std::string> names;
  std::string h = sim::CsvHeader();
  std::size_t a = 0;
  while (a < h.size()) {
    std::size_t b = h.find_first_of(",\n", a);
    names.push_back(h.substr(a, b - a));
    a = b + 1;
  }
  return names;
}

/// The trim options as `b720 trim` parses them into (cli/trim_json.h).
cli::TrimArgs MakeTrimArgs(const py::dict& kw) {
  cli::TrimArgs a;
  auto num = [&](const char* key, double* v) {
    if (kw.contains(key) && !kw[key].is_none()) *v = kw[key].cast<double>();
  };
  num("altitude_ft", &a.req.altitude_ft);
  num("mach", &a.mach);
  num("keas", &a.keas);
  num("flaps", &a.req.flaps_deg);
  num("gamma_deg", &a.req.gamma_deg);
  num("bank_deg", &a.req.bank_deg);
  num("weight_lbf", &a.weight_lbf);
  num("cg_mac", &a.cg_mac);
  num("isa_deviation_degC", &a.isa_deviation_degC);
  num("stabilizer_deg", &a.req.fixed_stabilizer_deg);
  if (kw.contains("gear")) a.gear = kw["gear"].cast<std::string>();
  if (kw.contains("trim_with")) a.pitch = kw["trim_with"].cast<std::string>();
  if (kw.contains("failed_engines")) a.failed_engines = kw["failed_engines"].cast<std::vector<int>>();
  if (a.gear != "up" && a.gear != "down") throw py::value_error("gear must be 'up' or 'down', not '" + a.gear + "'");
  if (a.pitch != "stabilizer" && a.pitch != "elevator") throw py::value_error("trim_with must be 'stabilizer' or 'elevator'");
  for (int n : a.failed_engines) {
    if (n < 1 || n > 4) throw py::value_error("failed_engines: engine " + std::to_string(n) + " is not 1..4");
  }
  for (double v : {a.req.altitude_ft, a.mach, a.keas, a.req.flaps_deg, a.req.gamma_deg, a.req.bank_deg, a.weight_lbf, a.cg_mac}) {
    if (!std::isfinite(v)) throw py::value_error("trim: every number must be finite");
  }
  if (std::string why; !cli::FinishTrimArgs(&a, &why)) throw py::value_error(why);
  return a;
}

std::string TrimText(const py::dict& kw) {
  cli::TrimArgs a = MakeTrimArgs(kw);
  py::gil_scoped_release free;
  const sim::TrimResult r = sim::Trim(a.req, a.opt);
  return cli::TrimJson(r, cli::DataViolations(r));
}

std::string LinearizeText(const py::dict& kw) {
  cli::TrimArgs a = MakeTrimArgs(kw);
  std::string out, failed;
  {
    py::gil_scoped_release free;
    const sim::TrimResult r = sim::Trim(a.req, a.opt);
    if (!r.converged) {
      failed = r.message;
    } else {
      const sim::Linearization lin = sim::Linearize(r.x, r.u, a.req.env, a.opt);
      out = cli::LinearizeJson(r, cli::DataViolations(r), lin);
    }
  }
  if (out.empty()) throw std::runtime_error("b720 linearize: trim failed: " + failed);
  return out;
}

const tables::RegistryEntry& Entry(const std::string& id) {
  const tables::RegistryEntry* e = tables::FindEntry(id);
  if (e == nullptr) throw py::key_error("no entry with id '" + id + "' (b720.coeff_list() names them)");
  return *e;
}

py::list CoeffInputs(const std::string& id) {
  py::list l;
  for (const auto& in : Entry(id).inputs) l.append(py::make_tuple(in.name, in.unit, in.lo, in.hi));
  return l;
}

/// One generated lookup per element of the broadcast inputs (b720/__init__.py broadcasts them).
py::array_t<double> CoeffEval(const std::string& id, const std::vector<py::array_t<double, py::array::c_style | py::array::forcecast>>& in,
                              py::ssize_t n) {
  const tables::RegistryEntry& e = Entry(id);
  if (in.size() != e.inputs.size()) throw py::value_error(id + ": wrong number of inputs");
  std::vector<const double*> p;
  for (const auto& a : in) {
    if (a.size() != n) throw py::value_error(id + ": inputs of different sizes");
    p.push_back(a.data());
  }
  py::array_t<double> out(n);
  double* o = out.mutable_data();
  {
    py::gil_scoped_release free;
    std::vector<double> args(in.size());
    for (py::ssize_t i = 0; i < n; ++i) {
      for (std::size_t k = 0; k < p.size(); ++k) args[k] = p[k][i];
      o[i] = e.eval(args.data());
    }
  }
  return out;
}

py::list CoeffList() {
  py::list l;
  for (const auto& e : tables::AllEntries()) {
    py::list ins;
    for (const auto& in : e.inputs) ins.append(in.name);
    l.append(py::dict(py::arg("id") = e.id, py::arg("kind") = e.kind, py::arg("unit") = e.unit, py::arg("inputs") = ins,
                      py::arg("provenance") = e.provenance, py::arg("source") = e.source));
  }
  return l;
}

/// A campaign flown as `b720 campaign` flies it (Execute on threads), its runs.csv text and
/// summary.json text; `progress(done, total)` on this thread, with the GIL, every quarter second.
/// `only`: these runs alone (a share of the campaign, tools/dask_sweep.py), in this order.
py::tuple Campaign(const std::string& path, int jobs, const py::object& progress, const std::optional<std::vector<long>>& only) {
  campaign::CampaignError ce;
  std::optional<campaign::Campaign> c;
  {
    py::gil_scoped_release free;
    c = campaign::LoadCampaign(path, &ce);
  }
  if (!c) RaiseScenarioError(ce.Format(), ce.file, ce.line, ce.column, "", ce.message);
  std::vector<long> runs(static_cast<std::size_t>(c->runs));
  for (long i = 0; i < c->runs; ++i) runs[static_cast<std::size_t>(i)] = i;
  if (only) {
    for (long i : *only) {
      if (i < 0 || i >= c->runs) throw py::index_error("run " + std::to_string(i) + ": the campaign has runs 0 to " + std::to_string(c->runs - 1));
    }
    runs = *only;
  }
  campaign::ExecuteOptions opt;
  opt.threads = jobs;
  std::optional<py::error_already_set> progress_error;
  if (!progress.is_none()) {
    opt.progress = [&](const campaign::Progress& p) {
      py::gil_scoped_acquire hold;
      if (progress_error) return;
      try {
        progress(p.done, p.total);
      } catch (py::error_already_set& e) {
        progress_error = std::move(e);
      }
    };
  }
  std::string csv = campaign::RunsCsvHeader(*c), summary;
  {
    py::gil_scoped_release free;
    const std::vector<campaign::RunRecord> done = campaign::Execute(*c, runs, opt);
    for (const auto& r : done) campaign::AppendRunsCsvRow(*c, r, &csv);
    summary = campaign::CampaignSummaryJson(*c, done, false);
  }
  if (progress_error) throw std::move(*progress_error);
  return py::make_tuple(csv, summary);
}

/// A campaign file's name and number of runs (a sweep's points x runs per point), as loaded.
py::dict CampaignInfo(const std::string& path) {
  campaign::CampaignError ce;
  const std::optional<campaign::Campaign> c = campaign::LoadCampaign(path, &ce);
  if (!c) RaiseScenarioError(ce.Format(), ce.file, ce.line, ce.column, "", ce.message);
  return py::dict(py::arg("name") = c->name, py::arg("runs") = c->runs, py::arg("seed") = c->seed, py::arg("points") = c->points);
}

}  // namespace
}  // namespace b720::py_module

PYBIND11_MODULE(_b720, m) {
  using namespace b720::py_module;
  m.doc() = "The b720 runtime (the b720 command's functions); use the package b720, which wraps it.";
  m.def("_run", &Run, py::arg("source"), py::arg("is_text"), py::arg("name"));
  m.def("_csv_columns", &CsvColumnNames);
  m.def("_trim", &TrimText);
  m.def("_linearize", &LinearizeText);
  m.def("_coeff_inputs", &CoeffInputs);
  m.def("_coeff_eval", &CoeffEval);
  m.def("_coeff_list", &CoeffList);
  m.def("_campaign", &Campaign, py::arg("path"), py::arg("jobs"), py::arg("progress"), py::arg("runs") = py::none());
  m.def("_campaign_info", &CampaignInfo);
  BindSimulation(m);
}
