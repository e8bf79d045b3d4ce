// SPDX-License-Identifier: MIT
// The load-independent half of the bench target (issue 27): a fixed piece of work for
// callgrind to count, the count switched on only around it (valgrind's client requests) so the
// trim, the tables and the campaign's parsing stay out of the figure.
//
//   b720_step_instructions calm N | turbulent N | campaign I
//
// calm / turbulent: N RK4 steps at the approach trim as BM_Rk4Step/1 and BM_Rk4StepTurbulence
// fly them; campaign: run I of scenarios/campaigns/autoland.yaml as a campaign flies it. Prints
// "steps S" (the steps inside the counted region); tests/bench/callgrind_steps.py divides.

#if __has_include(<valgrind/callgrind.h>)
#include <valgrind/callgrind.h>
#else
#define CALLGRIND_TOGGLE_COLLECT  // no valgrind headers: callgrind_steps.py says valgrind is missing
#endif

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "b720/analysis/trim.h"
#include "b720/campaign/campaign.h"
#include "b720/campaign/run_record.h"
#include "b720/core/float_mode.h"
#include "b720/environment/turbulence.h"
#include "b720/model/aircraft_model.h"
#include "b720/model/integrator.h"
#include "b720/run/runner.h"
#include "b720/tables/aircraft/aircraft_constants.h"
#include "../common/reference_conditions.h"

namespace {

using namespace b720;

int Steps(bool turbulent, long n) {
  const sim::FlushSubnormals ftz;
  eom::StateVector x0;
  eom::Controls u;
  sim::ToCockpitControls(sim::Trim(b720::testing::ApproachTrim()), &x0, &u);
  eom::StateVector x = x0;
  eom::Environment env{};
  environment::TurbulenceSpec spec;
  spec.on = turbulent;
  spec.seed = 3;
  environment::DrydenTurbulence turb(spec, tables::aircraft::kWingSpanFt, 0.01);
  auto f = [&](double, const eom::StateVector& s, eom::StateVector* d) { eom::Derivatives(s, u, env, eom::ModelOptions{}, d, nullptr); };
  double time = 0.0, sum = 0.0;
  CALLGRIND_TOGGLE_COLLECT;
  for (long i = 0; i < n; ++i) {
    if (turbulent) {
      const environment::TurbulenceSample ts = turb.Next(x[eom::kAltitudeFt], x[eom::kTrueAirspeedFps]);
      env.disturbance = eom::AirDisturbance{true, ts.u_fps, ts.v_fps, ts.w_fps, ts.p_radps, ts.q_radps, ts.r_radps};
    }
    sim::Step(sim::Method::kRk4, f, time, 0.01, &x);
    time += 0.01;
  }
  CALLGRIND_TOGGLE_COLLECT;
  for (double v : x) sum += v;
  std::printf("steps %ld\nchecksum %.17g\n", n, sum);
  return 0;
}

int CampaignRun(long index) {
  campaign::CampaignError err;
  auto c = campaign::LoadCampaign(std::string(B720_SCENARIO_DIR) + "/campaigns/autoland.yaml", &err);
  if (!c) {
    std::fprintf(stderr, "%s\n", err.Format().c_str());
    return 1;
  }
  // On this thread (callgrind's collection switch is per thread): the run's build from the
  // parsed base, its trim and its flight, as a campaign's worker does them.
  const campaign::RunBuilder builder(*c);
  CALLGRIND_TOGGLE_COLLECT;
  const campaign::RunRecord record = campaign::RunOne(*c, builder, index);
  CALLGRIND_TOGGLE_COLLECT;
  // The campaign's fixed step: the base scenario's rate (100 Hz); end time over the step.
  const double t_end_s = record.metrics[campaign::kEndTime];
  std::printf("steps %.0f\n", t_end_s * 100.0);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "";
  const long n = argc > 2 ? std::strtol(argv[2], nullptr, 10) : 0;
  if (mode == "calm" || mode == "turbulent") return Steps(mode == "turbulent", n);
  if (mode == "campaign") return CampaignRun(n);
  std::fprintf(stderr, "usage: b720_step_instructions calm N | turbulent N | campaign I\n");
  return 2;
}
