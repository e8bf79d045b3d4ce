// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/**/*.yaml   Template: all.h.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
#pragma once

// Every generated table header, for code that wants the whole data set.
#include "b720/tables/aero/condition.h"
#include "b720/tables/aero/drag.h"
#include "b720/tables/aero/ground_effect.h"
#include "b720/tables/aero/hinge.h"
#include "b720/tables/aero/lift.h"
#include "b720/tables/aero/pitch.h"
#include "b720/tables/aero/roll.h"
#include "b720/tables/aero/side.h"
#include "b720/tables/aero/yaw.h"
#include "b720/tables/aircraft/aircraft.h"
#include "b720/tables/aircraft/domain.h"
#include "b720/tables/aircraft/envelope.h"
#include "b720/tables/aircraft/mass.h"
#include "b720/tables/atmosphere/atmosphere.h"
#include "b720/tables/autopilot/autopilot.h"
#include "b720/tables/autopilot/ils.h"
#include "b720/tables/autopilot/pilot_aid.h"
#include "b720/tables/common/axes.h"
#include "b720/tables/common/input_limits.h"
#include "b720/tables/common/realtime.h"
#include "b720/tables/common/run_limits.h"
#include "b720/tables/common/scenario_limits.h"
#include "b720/tables/controls/aileron.h"
#include "b720/tables/controls/elevator.h"
#include "b720/tables/controls/forces.h"
#include "b720/tables/controls/rudder.h"
#include "b720/tables/controls/spoiler.h"
#include "b720/tables/engine/engine.h"
#include "b720/tables/engine/installation.h"
#include "b720/tables/environment/airport.h"
#include "b720/tables/environment/turbulence.h"
#include "b720/tables/environment/wind.h"
#include "b720/tables/ground/airframe.h"
#include "b720/tables/ground/gear.h"
#include "b720/tables/ground/landing.h"
#include "b720/tables/ground/rollout.h"
