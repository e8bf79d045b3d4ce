// SPDX-License-Identifier: MIT
#include "b720/autopilot/mode_logic.h"

namespace b720::autopilot {

const char* SelectorName(Selector s) noexcept {
  switch (s) {
    case Selector::kManual: return "MANUAL";
    case Selector::kLocalizer: return "LOCALIZER";
    case Selector::kAltHold: return "ALT HOLD";
    case Selector::kGsAuto: return "GS AUTO";
    case Selector::kGsMan: return "GS MAN";
  }
  return "?";
}

const char* RollModeName(RollMode m) noexcept {
  switch (m) {
    case RollMode::kAttitude: return "roll attitude hold";
    case RollMode::kHeading: return "heading hold";
    case RollMode::kLocalizerArmed: return "localizer armed";
    case RollMode::kLocalizer: return "localizer track";
  }
  return "?";
}

const char* PitchModeName(PitchMode m) noexcept {
  switch (m) {
    case PitchMode::kAttitude: return "pitch attitude hold";
    case PitchMode::kAltitudeHold: return "altitude hold";
    case PitchMode::kGlideslope: return "glide-slope track";
    case PitchMode::kFlare: return "flare";
    case PitchMode::kGoAround: return "go-around";
  }
  return "?";
}

bool Permitted(const Selection& s) noexcept {
  const int key = (s.manual << 4) | (s.localizer << 3) | (s.alt_hold << 2) | (s.gs_auto << 1) | s.gs_man;
  switch (key) {
    case 0b00000:  // None Selected
    case 0b10000:  // MANUAL
    case 0b10100:  // MANUAL, ALT HOLD
    case 0b01000:  // LOCALIZER
    case 0b01100:  // LOCALIZER, ALT HOLD
    case 0b01110:  // LOCALIZER, ALT HOLD, GS AUTO
    case 0b01010:  // LOCALIZER, GS AUTO (text: ALT HOLD is 'generally' also selected)
    case 0b01001:  // LOCALIZER, GS MAN
    case 0b00001:  // GS MAN
      return true;
    default:
      return false;
  }
}

std::string Request(Selection* s, Selector which, bool on, bool gs_track_engaged) {
  Selection n = *s;
  const std::string name = SelectorName(which);
  if (on) {
    switch (which) {
      case Selector::kManual:
        if (s->localizer || s->gs_auto || s->gs_man) return "MANUAL refused: it is interlocked against LOCALIZER, GS AUTO and GS MAN";
        n.manual = true;
        break;
      case Selector::kLocalizer:
        if (s->manual) return "LOCALIZER refused: interlocking logic precludes it while MANUAL is selected";
        n.localizer = true;
        break;
      case Selector::kAltHold:
        if (gs_track_engaged || s->gs_man) return "ALT HOLD refused: glide-slope track is engaged";
        n.alt_hold = true;
        break;
      case Selector::kGsAuto:
        if (s->manual) return "GS AUTO refused: interlocking logic precludes it while MANUAL is selected";
        if (!s->localizer) return "GS AUTO refused: the autopilot must be in LOCALIZER to engage GS AUTO";
        if (s->gs_man) return "GS AUTO refused: GS MAN is selected";
        n.gs_auto = true;
        break;
      case Selector::kGsMan:
        if (s->manual) return "GS MAN refused: interlocking logic precludes it while MANUAL is selected";
        // GS MAN engages GS track at once and disengages ALT HOLD (report ALTITUDE HOLD).
        n.gs_man = true;
        n.alt_hold = false;
        n.gs_auto = false;
        break;
    }
  } else {
    switch (which) {
      case Selector::kManual: n.manual = false; break;
      case Selector::kLocalizer:
        if (s->gs_auto) return "LOCALIZER deselect refused: GS AUTO depends on it (deselect GS AUTO first)";
        n.localizer = false;
        break;
      case Selector::kAltHold: n.alt_hold = false; break;
      case Selector::kGsAuto: n.gs_auto = false; break;
      case Selector::kGsMan: n.gs_man = false; break;
    }
  }
  if (!Permitted(n)) return name + (on ? " refused" : " deselect refused") + ": the resulting combination is not one of Table 23's";
  *s = n;
  return "";
}

}  // namespace b720::autopilot
