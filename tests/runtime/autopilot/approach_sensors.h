// SPDX-License-Identifier: MIT
#pragma once

// The autopilot flown on sensors alone down a tracked approach, shared by the tests that need it
// in LOCALIZER and glide-slope track or the flare (align_test, mode_logic_test,
// landing_monitor_test): the sensors of the approach, the engagement, and the descent loop.

#include <cmath>

#include <gtest/gtest.h>

#include "b720/autopilot/autopilot.h"
#include "b720/tables/aero/stall.h"

namespace b720::autopilot::testing {

/// On both beams at h_ft (main-gear height = altitude), 2 deg nose up, 12 ft/s down, 130 KEAS,
/// 220 ft/s of airspeed and of ground speed (no wind), 10,000 ft from both antennas.
inline Sensors ApproachSensors(double h_ft) {
  Sensors s{};
  s.theta_deg = 2.0;
  s.h_ft = s.h_radio_ft = h_ft;
  s.h_dot_fps = -12.0;
  s.alpha_deg = 3.0;
  s.ve_kt = 130.0;
  s.tas_fps = s.ground_speed_fps = 220.0;
  s.alpha_warning_deg = tables::aero::StallWarningAlpha(50.0);
  s.ils.range_to_gs_ft = 10000.0;
  s.loc_range_ft = 10000.0;
  return s;
}

/// The three channels engaged on `s`, LOCALIZER and GS MAN selected (both must be accepted), the
/// flare on the radio height.
inline void EngageApproach(Autopilot* ap, const Sensors& s) {
  ap->SetFlareTrigger(FlareTrigger::kRadioHeight);
  ap->Engage(true, true, true, s);
  EXPECT_EQ(ap->Select(Selector::kLocalizer, true, s), "");
  EXPECT_EQ(ap->Select(Selector::kGsMan, true, s), "");
}

/// The descent from s->h_ft at 12 ft/s in 10 ms steps (the ranges closing at 220 ft/s), each step
/// through Autopilot::Update, while the height is above h_stop_ft and `stop()` is false.
template <class Stop>
void Descend(Autopilot* ap, Sensors* s, double h_stop_ft, Stop stop) {
  for (double h = s->h_ft; h > h_stop_ft && !stop(); h -= 0.12) {
    s->t_s += 0.01;
    s->h_ft = s->h_radio_ft = h;
    s->ils.range_to_gs_ft = std::fmax(0.0, s->ils.range_to_gs_ft - 2.2);
    s->loc_range_ft -= 2.2;
    ap->Update(*s, 0.01);
  }
}

inline void Descend(Autopilot* ap, Sensors* s, double h_stop_ft) {
  Descend(ap, s, h_stop_ft, [] { return false; });
}

}  // namespace b720::autopilot::testing
