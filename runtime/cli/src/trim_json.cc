// SPDX-License-Identifier: MIT
#include "b720/cli/trim_json.h"

#include <string>
#include <utility>

#include "b720/core/units.h"
#include "b720/state/state.h"

namespace b720::cli {
namespace {

using namespace b720::sim;
using namespace b720::eom;
using units::RadToDeg;

void WriteTrimJson(JsonWriter& j, const TrimResult& r) {
  j.Key("converged").Value(r.converged);
  j.Key("message").Value(r.message);
  j.Key("iterations").Value(r.iterations);
  j.Key("residual").Value(r.residual);
  j.Key("altitude_ft").Value(r.x[kAltitudeFt]);
  j.Key("airspeed_fps").Value(r.x[kTrueAirspeedFps]);
  j.Key("mach").Value(r.y.mach);
  j.Key("ve_kt").Value(r.y.ve_kt);
  j.Key("alpha_deg").Value(RadToDeg(r.x[kAlphaRad]));
  j.Key("beta_deg").Value(RadToDeg(r.x[kBetaRad]));
  j.Key("theta_deg").Value(RadToDeg(r.x[kThetaRad]));
  j.Key("phi_deg").Value(RadToDeg(r.x[kPhiRad]));
  j.Key("gamma_deg").Value(RadToDeg(r.y.gamma_rad));
  j.Key("turn_rate_degps").Value(RadToDeg(r.turn_rate_radps));
  j.Key("elevator_deg").Value(r.u.elevator_deg);
  j.Key("stabilizer_deg").Value(r.x[kStabilizerDeg]);
  j.Key("aileron_deg").Value(r.u.aileron_deg);
  j.Key("rudder_deg").Value(r.u.rudder_deg);
  j.Key("throttle").BeginArray();
  for (double t : r.u.throttle) j.Value(t);
  j.EndArray();
  j.Key("thrust_lbf").BeginArray();
  for (int i = 0; i < 4; ++i) j.Value(r.x[kThrust1Lbf + i]);
  j.EndArray();
  j.Key("c_l").Value(r.y.c_l);
  j.Key("c_d").Value(r.y.c_d);
  j.Key("n_z").Value(r.y.n_z);
}

}  // namespace

bool FinishTrimArgs(TrimArgs* a, std::string* why) {
  // Each number is finite and in its range: FiniteIn checked it as it was parsed.
  if ((a->mach > 0.0) == (a->keas > 0.0)) {
    *why = "give exactly one of --mach or --keas (positive)";
    return false;
  }
  a->req.mach = a->mach;
  a->req.keas = a->keas > 0.0 ? a->keas : 0.0;
  a->req.gear_down = a->gear == "down";
  a->req.pitch_trim = a->pitch == "elevator" ? PitchTrim::kElevator : PitchTrim::kStabilizer;
  if (std::string w = aircraft::CheckLoading(a->weight_lbf, a->cg_mac); !w.empty()) {
    *why = std::move(w);
    return false;
  }
  a->opt.mass = aircraft::MakeMassProperties(a->weight_lbf, a->cg_mac);
  a->req.env.delta_t_degR = units::DegCToDegR(a->isa_deviation_degC);
  for (int n : a->failed_engines) {
    if (a->req.engine_failed[n - 1]) {
      *why = "--failed-engine " + std::to_string(n) + " is given twice";
      return false;
    }
    a->req.engine_failed[n - 1] = true;
  }
  if (a->failed_engines.size() >= 4) {
    *why = "at most three engines can fail";
    return false;
  }
  return true;
}

// Where a converged trim lies outside the report's flight regime: tables/aircraft/envelope.yaml,
// the limits a run's envelope monitor uses. The data are not valid there (the lift data, for
// one, are extrapolated beyond their last alpha), so a trim found there is no answer to trust.
std::vector<EnvelopeViolation> DataViolations(const TrimResult& r) {
  return r.converged ? EnvelopeViolations(r.x, r.y) : std::vector<EnvelopeViolation>{};
}

// within_data is null when the trim did not converge: there is no trimmed point to judge.
void WriteDataJson(JsonWriter& j, const TrimResult& r, const std::vector<EnvelopeViolation>& v) {
  j.Key("within_data");
  if (r.converged) j.Value(v.empty());
  else j.Null();
  j.Key("envelope_violations").BeginArray();
  for (const auto& e : v) {
    j.BeginObject().Key("variable").Value(e.variable).Key("value").Value(e.value).Key("min").Value(e.min);
    j.Key("max").Value(e.max).Key("limit").Value(e.limit).EndObject();
  }
  j.EndArray();
}

std::string TrimJson(const TrimResult& r, const std::vector<EnvelopeViolation>& outside) {
  JsonWriter j;
  j.BeginObject();
  WriteTrimJson(j, r);
  WriteDataJson(j, r, outside);
  j.EndObject();
  return j.str();
}

std::string LinearizeJson(const TrimResult& r, const std::vector<EnvelopeViolation>& outside, const Linearization& lin) {
    JsonWriter j;
    j.BeginObject();
    WriteDataJson(j, r, outside);
    j.Key("trim").BeginObject();
    WriteTrimJson(j, r);
    j.EndObject();
    j.Key("modes").BeginArray();
    for (const auto& m : lin.modes) {
      j.BeginObject().Key("name").Value(m.name).Key("wn_rad_s").Value(m.wn_radps).Key("zeta").Value(m.zeta);
      j.Key("eigenvalue_re").Value(m.eigenvalue_re).Key("eigenvalue_im").Value(m.eigenvalue_im);
      j.Key("t_half_s").Value(m.t_half_s).Key("t_double_s").Value(m.t_double_s).EndObject();
    }
    j.EndArray();
    auto mat = [&](const char* name, const Eigen::MatrixXd& m) {
      j.Key(name).BeginArray();
      for (int i = 0; i < m.rows(); ++i) {
        j.BeginArray();
        for (int k = 0; k < m.cols(); ++k) j.Value(m(i, k));
        j.EndArray();
      }
      j.EndArray();
    };
    mat("A", lin.a);
    mat("B", lin.b);
    mat("C", lin.c);
    mat("D", lin.d);
    auto names = [&](const char* key, const std::vector<std::string>& v) {
      j.Key(key).BeginArray();
      for (const auto& s : v) j.Value(s);
      j.EndArray();
    };
    names("states", lin.states);
    names("inputs", lin.inputs);
    names("outputs", lin.outputs);
    j.EndObject();
  return j.str();
}

}  // namespace b720::cli
