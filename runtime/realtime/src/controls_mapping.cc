// SPDX-License-Identifier: MIT
#include "b720/realtime/controls_mapping.h"

#include <algorithm>

#include "b720/tables/aircraft/envelope_constants.h"
#include "b720/tables/controls/aileron_constants.h"
#include "b720/tables/controls/elevator_constants.h"
#include "b720/tables/controls/rudder_constants.h"
#include "b720/tables/controls/spoiler_constants.h"

namespace b720::realtime {
namespace {

namespace tc = tables::controls;

double Clamp(double v, double lo, double hi) noexcept { return std::clamp(v, lo, hi); }

}  // namespace

void ApplyFgControls(const FgControls& fg, eom::Controls* u) noexcept {
  const double elevator = Clamp(fg.elevator, -1.0, 1.0);
  u->column_in = elevator >= 0.0 ? elevator * tc::kColumnForwardTravelIn : elevator * tc::kColumnAftTravelIn;
  u->wheel_deg = Clamp(fg.aileron, -1.0, 1.0) * tc::kWheelTravelDeg;
  // The pedal's forward stop bounds either pedal's travel.
  u->pedal_in = -Clamp(fg.rudder, -1.0, 1.0) * tc::kPedalForwardStopIn;
  for (std::size_t i = 0; i < u->throttle.size() && i < fg.num_engines; ++i)
    u->throttle[i] = Clamp(fg.throttle[i], 0.0, 1.0);
  u->flap_cmd_deg = Clamp(fg.flaps, 0.0, 1.0) * tables::aircraft::kEnvelopeFlapMaxDeg;
  u->gear_cmd = fg.gear_handle_down ? 1.0 : 0.0;
  u->airbrake_cmd_deg = Clamp(fg.speedbrake, 0.0, 1.0) * tc::kAirbrakeMaxDeg;
  u->brake_left = Clamp(std::max(fg.brake_left, fg.copilot_brake_left), 0.0, 1.0);
  u->brake_right = Clamp(std::max(fg.brake_right, fg.copilot_brake_right), 0.0, 1.0);
}

double StabilizerDegFromFgTrim(double elevator_trim) noexcept {
  const double t = Clamp(elevator_trim, -1.0, 1.0);
  return tc::kStabilizerMinDeg + 0.5 * (t + 1.0) * (tc::kStabilizerMaxDeg - tc::kStabilizerMinDeg);
}

double FgTrimFromStabilizerDeg(double stabilizer_deg) noexcept {
  const double t = 2.0 * (stabilizer_deg - tc::kStabilizerMinDeg) / (tc::kStabilizerMaxDeg - tc::kStabilizerMinDeg) - 1.0;
  return Clamp(t, -1.0, 1.0);
}

}  // namespace b720::realtime
