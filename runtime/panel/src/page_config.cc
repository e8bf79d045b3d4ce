// SPDX-License-Identifier: MIT
#include "b720/panel/page_config.h"

#include <cmath>

#include "b720/output/json.h"
#include "b720/tables/aircraft/envelope_constants.h"
#include "b720/tables/autopilot/autopilot_constants.h"
#include "b720/tables/autopilot/ils_constants.h"
#include "b720/tables/common/realtime_constants.h"
#include "b720/tables/controls/aileron_constants.h"
#include "b720/tables/controls/elevator_constants.h"
#include "b720/tables/controls/rudder_constants.h"

namespace b720::panel {

std::string PageConfigJson() {
  namespace ap = tables::autopilot;
  namespace ct = tables::controls;
  namespace rt = tables::common;
  sim::JsonWriter w;
  auto range = [&](const char* key, double lo, double hi) { w.Key(key).BeginArray().Value(lo).Value(hi).EndArray(); };
  w.BeginObject();
  // tables/autopilot/ils.yaml: where the antennas and markers stand (the map and the profile).
  w.Key("ils").BeginObject();
  w.Key("glideslope_angle_deg").Value(ap::kGlideslopeAngleDeg);
  w.Key("glideslope_antenna_past_threshold_ft").Value(ap::kGlideslopeAntennaPastThresholdFt);
  w.Key("glideslope_full_scale_deg").Value(ap::kGlideslopeFullScaleDeg);
  w.Key("localizer_beyond_far_end_ft").Value(ap::kLocalizerBeyondFarEndFt);
  w.Key("localizer_width_at_threshold_ft").Value(ap::kLocalizerWidthAtThresholdFt);
  w.Key("full_scale_dots").Value(ap::kReceiverFullScaleDots);
  w.Key("markers").BeginArray();
  const struct {
    const char* name;
    double distance_ft;
  } markers[] = {{"outer", ap::kOuterMarkerDistanceFt}, {"middle", ap::kMiddleMarkerDistanceFt}, {"inner", ap::kInnerMarkerDistanceFt}};
  for (const auto& m : markers) w.BeginObject().Key("name").Value(m.name).Key("distance_ft").Value(m.distance_ft).EndObject();
  w.EndArray().EndObject();
  // tables/controls/: the surfaces' travel, the display ranges of their bars.
  w.Key("surfaces").BeginObject();
  range("elevator_deg", ct::kElevatorUpLimitDeg, ct::kElevatorDownLimitDeg);
  range("aileron_deg", -ct::kAileronInboardStopDeg, ct::kAileronInboardStopDeg);
  range("rudder_deg", -ct::kRudderLimitDeg, ct::kRudderLimitDeg);
  range("stabilizer_deg", ct::kStabilizerMinDeg, ct::kStabilizerMaxDeg);
  w.EndObject();
  // tables/autopilot/autopilot.yaml: past the attitude mode's bank limit the bank pointer turns amber.
  w.Key("bank_limit_deg").Value(ap::kBankLimitAttitudeDeg);
  // tables/common/realtime.yaml: the panel's own design values.
  w.Key("thrust_full_scale_lbf").Value(rt::kPanelThrustFullScaleLbf);
  w.Key("flap_detents_deg").BeginArray();
  namespace ac = tables::aircraft;
  const long n = std::lround((ac::kEnvelopeFlapMaxDeg - ac::kEnvelopeFlapMinDeg) / rt::kPanelFlapDetentStepDeg);
  for (long i = 0; i <= n; ++i) w.Value(ac::kEnvelopeFlapMinDeg + static_cast<double>(i) * rt::kPanelFlapDetentStepDeg);
  w.EndArray();
  // A held trim is renewed well inside the server's hold timeout (half of it).
  w.Key("stab_trim_hold_timeout_s").Value(rt::kStabTrimHoldTimeoutS);
  w.EndObject();
  return w.str();
}

}  // namespace b720::panel
