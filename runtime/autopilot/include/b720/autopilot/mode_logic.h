// SPDX-License-Identifier: MIT
#pragma once

// Autopilot mode selection per report Table 23 and AUTOPILOT OPERATION: which selector
// combinations are permitted, the interlocks, and the automatic transitions (LOC capture
// and deactivation, ALT HOLD to GS track at the centreline, flare at the inner marker).
// Every refused request returns its reason; nothing is silently ignored.

#include <string>

namespace b720::autopilot {

enum class Selector { kManual, kLocalizer, kAltHold, kGsAuto, kGsMan };

/// The pilot's mode-selector switches.
struct Selection {
  bool manual = false, localizer = false, alt_hold = false, gs_auto = false, gs_man = false;
};

enum class RollMode { kAttitude, kHeading, kLocalizerArmed, kLocalizer };
enum class PitchMode { kAttitude, kAltitudeHold, kGlideslope, kFlare, kGoAround };

const char* SelectorName(Selector s) noexcept;
const char* RollModeName(RollMode m) noexcept;
const char* PitchModeName(PitchMode m) noexcept;

/// True when the switch combination is one of Table 23's rows (plus LOCALIZER with GS AUTO
/// without ALT HOLD, which the GLIDE SLOPE TRACK text allows: 'generally' ALT HOLD is also selected).
bool Permitted(const Selection& s) noexcept;

/// The combination after turning `which` on (`on` true) or off. Returns "" when accepted,
/// otherwise the reason, and leaves `s` unchanged. `gs_track_engaged` matters for GS MAN
/// (which drops ALT HOLD) and for ALT HOLD (refused while GS track is engaged).
std::string Request(Selection* s, Selector which, bool on, bool gs_track_engaged);

}  // namespace b720::autopilot
