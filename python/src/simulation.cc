// SPDX-License-Identifier: MIT
// b720.Simulation: the run loop of `b720 run` (run/stepper.h) stepped from Python. Inputs go
// through the live link's path (run/live_link.h, as `b720 fly`'s pilot and panel): cockpit
// controls into the linkages, the autopilot's buttons through Table 23's interlocks. A step
// without new inputs is exactly `b720 run`'s step.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "b720/core/float_mode.h"
#include "b720/model/aircraft_model.h"
#include "b720/output/csv_row.h"
#include "b720/output/run_files.h"
#include "b720/run/live_link.h"
#include "b720/run/stepper.h"
#include "b720/scenario/event_names.h"
#include "bindings.h"

namespace py = pybind11;

namespace b720::py_module {
namespace {

using sim::EventAction;

/// The inputs set since the last step, handed to the run before the next one.
class PendingInputs : public sim::LiveLink {
 public:
  sim::LiveChanges pending;
  bool any = false;
  std::vector<std::string> refusals;

  void BeforeStep(double, sim::LiveChanges* c) override {
    *c = pending;
    pending.Clear();
    any = false;
  }
  void Replied(const sim::LiveReply& r) override { refusals = r.refusals; }
  bool AfterStep(double, const eom::StateVector&, const eom::StateVector&, const eom::Controls&, const eom::Outputs&, const sim::RowExtras&,
                 const autopilot::Autopilot&, const std::vector<autopilot::ModeEvent>&) override {
    return true;
  }
};

class Simulation {
 public:
  explicit Simulation(std::shared_ptr<const sim::Scenario> sc) : sc_(std::move(sc)) { Reset(); }

  void Reset() {
    rows_.clear();
    final_.reset();
    inputs_ = PendingInputs{};
    py::gil_scoped_release free;
    const sim::FlushSubnormals ftz;  // as Simulate: the start and every step under FTZ/DAZ
    stepper_ = std::make_unique<sim::Stepper>(*sc_, [this](double t, const eom::StateVector& x, const eom::Controls& u, const eom::Outputs& y,
                                                            const sim::RowExtras& e) { rows_.push_back(sim::CsvRowValues(t, x, u, y, e)); });
  }

  /// Up to n steps; the number flown (fewer when the run ends).
  long Step(long n) {
    long done = 0;
    py::gil_scoped_release free;
    const sim::FlushSubnormals ftz;
    while (done < n && !final_) {
      if (!stepper_->Step(nullptr, inputs_.any ? &inputs_ : nullptr)) {
        final_ = stepper_->Finish();
        break;
      }
      ++done;
      const sim::RunOutcome& o = stepper_->outcome_so_far();
      if (o.status != sim::RunStatus::kCompleted || stepper_->steps() >= stepper_->state().n_steps) final_ = stepper_->Finish();
    }
    return done;
  }

  double time_s() const { return stepper_->t_s(); }
  bool ended() const { return final_.has_value(); }
  long steps() const { return stepper_->steps(); }

  /// The current sample as a CSV row (the full outputs worked out on a copy when the step has
  /// only the sensed ones: the run's own state is not touched).
  std::array<double, sim::kCsvColumns> Row() const {
    const sim::RunState& rs = stepper_->state();
    eom::Outputs y = rs.y;
    if (rs.full_at_step != rs.step) {
      eom::StateVector d;
      const sim::FlushSubnormals ftz;
      eom::Derivatives(rs.x, rs.u, rs.env, sc_->options, &d, &y);
    }
    return sim::CsvRowValues(stepper_->t_s(), rs.x, rs.u, y, sim::Extras(rs, stepper_->crew()));
  }

  py::object Outcome() const { return final_ ? py::str(std::string(sim::OutcomeName(final_->outcome))) : py::object(py::none()); }
  py::object Summary() const { return final_ ? py::str(sim::SummaryJson(*sc_, *final_)) : py::object(py::none()); }

  py::array_t<double> Trajectory() const {
    py::array_t<double> a({static_cast<py::ssize_t>(sim::kCsvColumns), static_cast<py::ssize_t>(rows_.size())});
    auto m = a.mutable_unchecked<2>();
    for (std::size_t r = 0; r < rows_.size(); ++r) {
      for (int c = 0; c < sim::kCsvColumns; ++c) m(c, static_cast<py::ssize_t>(r)) = rows_[r][c];
    }
    return a;
  }

  void SetControls(const py::kwargs& kw) {
    sim::LiveChanges& p = inputs_.pending;
    for (const auto& item : kw) {
      const std::string k = item.first.cast<std::string>();
      const py::handle v = item.second;
      if (v.is_none()) continue;
      if (k == "column_in") p.column_in = v.cast<double>();
      else if (k == "wheel_deg") p.wheel_deg = v.cast<double>();
      else if (k == "pedal_in") p.pedal_in = v.cast<double>();
      else if (k == "throttle") p.throttle = ThrottleArray(v);
      else if (k == "flaps_deg") p.flaps_deg = v.cast<double>();
      else if (k == "gear") p.gear = v.cast<double>();
      else if (k == "airbrake_deg") p.airbrake_deg = v.cast<double>();
      else if (k == "stabilizer_deg") p.stabilizer_deg = v.cast<double>();
      else throw py::key_error("no control '" + k + "'");
    }
    inputs_.any = true;
  }

  void Action(const std::string& what, const std::vector<std::string>& names) {
    EventAction a{};
    if (what == "engage" || what == "disengage") {
      a.kind = what == "engage" ? EventAction::kEngage : EventAction::kDisengage;
      for (const auto& n : names) {
        const auto ch = sim::FromName(sim::kApChannelNames, n);
        if (!ch) throw py::value_error("no autopilot channel '" + n + "' (pitch, roll, yaw)");
        a.channel = *ch;
        inputs_.pending.actions.push_back(a);
      }
    } else if (what == "select" || what == "deselect") {
      a.kind = what == "select" ? EventAction::kSelect : EventAction::kDeselect;
      for (const auto& n : names) {
        const auto s = sim::FromName(sim::kSelectorNames, n);
        if (!s) throw py::value_error("no mode selector '" + n + "' (manual, localizer, alt_hold, gs_auto, gs_man)");
        a.selector = *s;
        inputs_.pending.actions.push_back(a);
      }
    } else if (what == "go_around") {
      a.kind = EventAction::kGoAround;
      inputs_.pending.actions.push_back(a);
    } else {
      throw py::value_error("no action '" + what + "'");
    }
    inputs_.any = true;
  }

  const std::vector<std::string>& refusals() const { return inputs_.refusals; }

 private:
  static std::array<double, 4> ThrottleArray(py::handle v) {
    std::array<double, 4> t{};
    if (py::isinstance<py::float_>(v) || py::isinstance<py::int_>(v)) {
      t.fill(v.cast<double>());
    } else {
      const auto l = v.cast<std::vector<double>>();
      if (l.size() != 4) throw py::value_error("throttle: one number or four");
      for (int i = 0; i < 4; ++i) t[i] = l[i];
    }
    return t;
  }

  std::shared_ptr<const sim::Scenario> sc_;
  std::unique_ptr<sim::Stepper> stepper_;
  std::vector<std::array<double, sim::kCsvColumns>> rows_;
  std::optional<sim::RunOutcome> final_;
  PendingInputs inputs_;
};

}  // namespace

void BindSimulation(py::module_& m) {
  py::class_<Simulation>(m, "_Simulation")
      .def(py::init([](const std::string& source, bool is_text, const std::string& name) {
             return std::make_unique<Simulation>(Load(source, is_text, name));
           }),
           py::arg("source"), py::arg("is_text"), py::arg("name"))
      .def("reset", &Simulation::Reset)
      .def("step", &Simulation::Step, py::arg("n") = 1)
      .def_property_readonly("time_s", &Simulation::time_s)
      .def_property_readonly("ended", &Simulation::ended)
      .def_property_readonly("steps", &Simulation::steps)
      .def("row", &Simulation::Row)
      .def("outcome", &Simulation::Outcome)
      .def("summary", &Simulation::Summary)
      .def("trajectory", &Simulation::Trajectory)
      .def("set_controls", &Simulation::SetControls)
      .def("action", &Simulation::Action, py::arg("what"), py::arg("names") = std::vector<std::string>{})
      .def_property_readonly("refusals", &Simulation::refusals);
}

}  // namespace b720::py_module
