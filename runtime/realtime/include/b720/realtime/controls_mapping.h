// SPDX-License-Identifier: MIT
#pragma once

// FlightGear's controls onto b720's cockpit, and b720's pitch trim back onto FlightGear's scale.
// Signs: FlightGear's elevator + is nose down (column forward), aileron + roll right, rudder +
// yaw right (right pedal); b720's column_in + is forward, wheel_deg + right, and pedal_in + drives
// the rudder trailing edge left (nose left), so FlightGear's right pedal is b720's negative pedal.
// Travels are the cockpit's own (tables/controls/*.yaml), flaps and speed brake the envelope's.

#include "b720/state/state.h"
#include "b720/realtime/ctrls_packet.h"

namespace b720::realtime {

/// Sets the cockpit inputs of `u` from FlightGear's: column, wheel and pedals over their full
/// travel (the column's forward and aft travels differ), the throttles of the engines FlightGear
/// sends, the flap lever over 0 .. 50 deg, the gear handle, the speed brake over 0 .. 60 deg and
/// the wheel brakes (the harder of pilot's and copilot's). They drive the surfaces when
/// `u->cockpit` is true (scenario `controls: cockpit`). Left as they were: the stabilizer trim
/// (StabilizerDegFromFgTrim, applied when the loop decides), the autopilot servo commands,
/// the control-motion rates, nose-wheel steering and engine failures.
void ApplyFgControls(const FgControls& fg, eom::Controls* u) noexcept;

/// FlightGear's elevator trim (-1 .. 1, + nose down) as a stabilizer incidence command over its
/// travel (kStabilizerMinDeg -13, nose up, at -1; kStabilizerMaxDeg 1.5, nose down, at +1).
[[nodiscard]] double StabilizerDegFromFgTrim(double elevator_trim) noexcept;
/// The inverse, clamped to -1 .. 1: what the FDM packet's elevator_trim_tab carries.
[[nodiscard]] double FgTrimFromStabilizerDeg(double stabilizer_deg) noexcept;

}  // namespace b720::realtime
