// SPDX-License-Identifier: MIT
#pragma once

// The scenario's pilot on the throttles: a PI speed hold on equivalent airspeed with rate
// anticipation (tables/autopilot/pilot_aid.yaml). The report's autopilot has no autothrottle;
// this stands in for its pilot and is labelled as the pilot in every output.

namespace b720::sim {

class PilotSpeedHold {
 public:
  /// Starts holding `keas` from the current throttle (bumpless).
  void Engage(double keas, double throttle_now);
  void Disengage() { active_ = false; }
  void SetSpeed(double keas) { target_kt_ = keas; }
  bool active() const { return active_; }
  double target_kt() const { return target_kt_; }
  /// New throttle (0..1) from the measured equivalent airspeed and its rate.
  double Update(double ve_kt, double ve_dot_ktps, double dt);

 private:
  bool active_ = false;
  double target_kt_ = 0.0;
  double integral_ = 0.0;
  double throttle_ = 0.0;
};

}  // namespace b720::sim
