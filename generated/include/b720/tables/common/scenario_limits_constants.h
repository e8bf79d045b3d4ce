// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/common/scenario_limits.yaml   Template: constants.h.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
#pragma once

// The constants and linkages of tables/common/scenario_limits.yaml, apart from its tables: code that needs one
// of these values includes this header, and does not recompile when the file's tables change.

#include "b720/tables/support.h"

static_assert(B720_TABLES_ABI == 1, "Regenerate: python3 -m b720gen --write");

namespace b720::tables::common {

/// Lowest altitude a scenario may give (trim, initial state, an event's altitude condition, a descent's target). [ft]
/// Text initial.trim/state altitude_ft; events when altitude_below_ft/above_ft; descent to_altitude_ft (estimated)
inline constexpr double kScenarioAltitudeMinFt = -1000.0;

/// Highest altitude a scenario may give. [ft]
/// Text the same keys, and a gust's altitude_below_ft (estimated)
inline constexpr double kScenarioAltitudeMaxFt = 40000.0;

/// Slowest equivalent airspeed a trim may ask for. [kt]
/// Text initial.trim keas (estimated)
inline constexpr double kScenarioKeasMinKt = 60.0;

/// Fastest equivalent airspeed a trim may ask for. [kt]
/// Text initial.trim keas (estimated)
inline constexpr double kScenarioKeasMaxKt = 450.0;

/// Lowest Mach number a trim may ask for. [1]
/// Text initial.trim mach (estimated)
inline constexpr double kScenarioMachMin = 0.05;

/// Highest Mach number a trim may ask for. [1]
/// Text initial.trim mach (estimated)
inline constexpr double kScenarioMachMax = 0.9;

/// Steepest flight-path angle a trim may ask for, climbing or descending. [deg]
/// Text initial.trim gamma_deg (plus or minus) (estimated)
inline constexpr double kScenarioGammaMaxDeg = 10.0;

/// Steepest bank of a steady coordinated turn a trim may ask for. [deg]
/// Text initial.trim bank_deg (plus or minus) (estimated)
inline constexpr double kScenarioBankMaxDeg = 60.0;

/// Largest heading or direction magnitude a scenario may give. [deg]
/// Text heading_deg, psi_deg, wind_from_deg (plus or minus); runway heading_deg (0 up to it) (estimated)
inline constexpr double kScenarioHeadingMaxDeg = 360.0;

/// Slowest true airspeed an initial state may give. [kt]
/// Text initial.state airspeed_kt (estimated)
inline constexpr double kScenarioAirspeedMinKt = 40.0;

/// Fastest true airspeed an initial state may give. [kt]
/// Text initial.state airspeed_kt (estimated)
inline constexpr double kScenarioAirspeedMaxKt = 500.0;

/// Most negative angle of attack an initial state may give. [deg]
/// Text initial.state alpha_deg (estimated)
inline constexpr double kScenarioAlphaMinDeg = -20.0;

/// Largest angle of attack an initial state may give. [deg]
/// Text initial.state alpha_deg (estimated)
inline constexpr double kScenarioAlphaMaxDeg = 30.0;

/// Largest sideslip an initial state may give. [deg]
/// Text initial.state beta_deg (plus or minus) (estimated)
inline constexpr double kScenarioBetaMaxDeg = 30.0;

/// Largest body rate an initial state may give. [degps]
/// Text initial.state p_degps, q_degps, r_degps (plus or minus) (estimated)
inline constexpr double kScenarioBodyRateMaxDegps = 100.0;

/// Largest roll angle (and heading disturbance) a scenario may give. [deg]
/// Text initial.state phi_deg, disturbance psi_deg (plus or minus) (estimated)
inline constexpr double kScenarioRollMaxDeg = 180.0;

/// Largest pitch attitude an initial state may give. [deg]
/// Text initial.state theta_deg (plus or minus) (estimated)
inline constexpr double kScenarioPitchMaxDeg = 89.0;

/// Largest thrust per engine an initial state may give. [lbf]
/// Text initial.state thrust_lbf (each engine) (estimated)
inline constexpr double kScenarioThrustMaxLbf = 25000.0;

/// Latest time an input or an event's delay may name. [s]
/// Text inputs start_s, duration_s; events after.delay_s (estimated)
inline constexpr double kScenarioEventTimeMaxS = 1000000.0;

/// Largest amplitude an input may give, in its channel's units. [1]
/// Text inputs amplitude (plus or minus; channel units) (estimated)
inline constexpr double kScenarioInputAmplitudeMax = 1000000.0;

/// Longest range to the threshold an event may name. [ft]
/// Text events when range_to_threshold_below_ft; descent at_range_ft (estimated)
inline constexpr double kScenarioRangeMaxFt = 10000000.0;

/// Largest north or east coordinate a scenario may give. [ft]
/// Text initial north_ft/east_ft, runway threshold_north_ft/east_ft, microburst center_north_ft/east_ft (plus or minus) (estimated)
inline constexpr double kScenarioPositionMaxFt = 10000000.0;

/// Slowest speed a speed command may ask for. [kt]
/// Text events speed_keas; pilot speed_hold_keas (estimated)
inline constexpr double kScenarioSpeedCommandMinKt = 60.0;

/// Fastest speed a speed command may ask for. [kt]
/// Text events speed_keas; pilot speed_hold_keas (estimated)
inline constexpr double kScenarioSpeedCommandMaxKt = 400.0;

/// Largest weight the loader reads before it checks the loading envelope (mass.yaml). [lbf]
/// Text initial.trim/state weight_lbf (estimated)
inline constexpr double kScenarioWeightMaxLbf = 10000000.0;

/// Largest cg position (fraction of MAC) the loader reads before it checks the loading envelope. [1]
/// Text initial.trim/state cg_mac (plus or minus) (estimated)
inline constexpr double kScenarioCgMax = 10.0;

/// Number of engines an event may name (1 left outboard .. 4 right outboard). [1]
/// Text events engine_fail and failed_engines (1 up to it); inputs engine (0, every engine, up to it); the panel's fail_engine (estimated)
inline constexpr double kScenarioEngineCount = 4.0;

/// Lowest reference height of the log wind profile. [ft]
/// Text wind shear reference_height_ft (estimated)
inline constexpr double kScenarioShearReferenceHeightMinFt = 3.0;

/// Highest reference height of the log wind profile. [ft]
/// Text wind shear reference_height_ft (estimated)
inline constexpr double kScenarioShearReferenceHeightMaxFt = 1000.0;

/// Smallest roughness length. [ft]
/// Text wind shear z0_ft (estimated)
inline constexpr double kScenarioShearZ0MinFt = 0.001;

/// Largest roughness length. [ft]
/// Text wind shear z0_ft (estimated)
inline constexpr double kScenarioShearZ0MaxFt = 2.9;

/// Smallest power-law exponent. [1]
/// Text wind shear exponent (estimated)
inline constexpr double kScenarioShearExponentMin = 0.01;

/// Smallest microburst radius. [ft]
/// Text microburst radius_ft (estimated)
inline constexpr double kScenarioMicroburstRadiusMinFt = 300.0;

/// Largest microburst radius. [ft]
/// Text microburst radius_ft (estimated)
inline constexpr double kScenarioMicroburstRadiusMaxFt = 30000.0;

/// Strongest microburst outflow. [kt]
/// Text microburst max_outflow_kt (estimated)
inline constexpr double kScenarioMicroburstOutflowMaxKt = 100.0;

/// Lowest height of the strongest outflow. [ft]
/// Text microburst altitude_of_max_ft (estimated)
inline constexpr double kScenarioMicroburstAltitudeOfMaxMinFt = 30.0;

/// Highest height of the strongest outflow. [ft]
/// Text microburst altitude_of_max_ft (estimated)
inline constexpr double kScenarioMicroburstAltitudeOfMaxMaxFt = 3000.0;

/// Strongest mean wind (and turbulence reference wind) a scenario or the panel may give. [kt]
/// Text environment wind_speed_kt; turbulence w20_kt; panel weather (estimated)
inline constexpr double kScenarioWindSpeedMaxKt = 100.0;

/// Largest turbulence intensity a scenario may give. [fps]
/// Text turbulence sigma_fps (estimated)
inline constexpr double kScenarioTurbulenceSigmaMaxFps = 100.0;

/// Largest discrete gust amplitude. [kt]
/// Text gusts amplitude_kt (plus or minus) (estimated)
inline constexpr double kScenarioGustAmplitudeMaxKt = 100.0;

/// Shortest discrete gust length. [ft]
/// Text gusts length_ft (estimated)
inline constexpr double kScenarioGustLengthMinFt = 10.0;

/// Longest discrete gust length. [ft]
/// Text gusts length_ft (estimated)
inline constexpr double kScenarioGustLengthMaxFt = 50000.0;

/// Largest absolute tolerance a comparison may give. [1]
/// Text expect tolerances abs (in the compared column's unit) (estimated)
inline constexpr double kScenarioToleranceAbsMax = 1000000000.0;

/// Shortest run. [s]
/// Text simulation duration_s (estimated)
inline constexpr double kScenarioDurationMinS = 0.001;

/// Longest run. [s]
/// Text simulation duration_s (estimated)
inline constexpr double kScenarioDurationMaxS = 7200.0;

/// Length of a run that does not say. [s]
/// Text simulation duration_s (estimated)
inline constexpr double kScenarioDurationDefaultS = 60.0;

/// Fastest integration and output rate. [Hz]
/// Text simulation rate_hz, output_rate_hz (estimated)
inline constexpr double kScenarioRateMaxHz = 10000.0;

/// Integration rate of a run that does not say. [Hz]
/// Text simulation rate_hz (estimated)
inline constexpr double kScenarioRateDefaultHz = 100.0;

/// Slowest output rate. [Hz]
/// Text simulation output_rate_hz (estimated)
inline constexpr double kScenarioOutputRateMinHz = 0.001;

/// Output rate of a run that does not say. [Hz]
/// Text simulation output_rate_hz (estimated)
inline constexpr double kScenarioOutputRateDefaultHz = 10.0;

/// Largest pitch disturbance added to a trimmed state. [deg]
/// Text initial.disturbance theta_deg (plus or minus) (estimated)
inline constexpr double kScenarioDisturbancePitchMaxDeg = 20.0;

/// Largest bank disturbance added to a trimmed state. [deg]
/// Text initial.disturbance phi_deg (plus or minus) (estimated)
inline constexpr double kScenarioDisturbanceBankMaxDeg = 60.0;

/// Largest height disturbance added to a trimmed state. [ft]
/// Text initial.disturbance h_ft (plus or minus) (estimated)
inline constexpr double kScenarioDisturbanceHeightMaxFt = 5000.0;

/// Largest horizontal displacement added to a trimmed state. [ft]
/// Text initial.disturbance north_ft, east_ft (plus or minus) (estimated)
inline constexpr double kScenarioDisturbancePositionMaxFt = 100000.0;

/// Largest temperature offset from the standard atmosphere. [degC]
/// Text environment isa_deviation_degC; b720 trim --isa-deviation-degC; panel weather (plus or minus) (estimated)
inline constexpr double kScenarioIsaDeviationMaxDegC = 50.0;

/// Largest temperature offset in degrees Rankine. [degR]
/// Text environment delta_t_degR (plus or minus) (estimated)
inline constexpr double kScenarioDeltaTMaxDegR = 90.0;

/// Strongest steady vertical wind. [fps]
/// Text environment vertical_wind_fps (plus or minus) (estimated)
inline constexpr double kScenarioVerticalWindMaxFps = 50.0;

/// Shortest runway. [ft]
/// Text environment runway length_ft (estimated)
inline constexpr double kScenarioRunwayLengthMinFt = 3000.0;

/// Longest runway. [ft]
/// Text environment runway length_ft (estimated)
inline constexpr double kScenarioRunwayLengthMaxFt = 20000.0;

/// Runway length when a scenario does not say. [ft]
/// Text environment runway length_ft (estimated)
inline constexpr double kScenarioRunwayLengthDefaultFt = 10000.0;

/// Narrowest runway. [ft]
/// Text environment runway width_ft (estimated)
inline constexpr double kScenarioRunwayWidthMinFt = 75.0;

/// Widest runway. [ft]
/// Text environment runway width_ft (estimated)
inline constexpr double kScenarioRunwayWidthMaxFt = 400.0;

/// Runway width when a scenario does not say. [ft]
/// Text environment runway width_ft (estimated)
inline constexpr double kScenarioRunwayWidthDefaultFt = 150.0;

/// Highest runway elevation. [ft]
/// Text environment runway elevation_ft (from scenario_altitude_min) (estimated)
inline constexpr double kScenarioRunwayElevationMaxFt = 14000.0;

/// Largest localizer misalignment. [ft]
/// Text environment ils localizer_offset_ft (plus or minus) (estimated)
inline constexpr double kScenarioLocalizerOffsetMaxFt = 350.0;

/// Largest glideslope angle error. [deg]
/// Text environment ils glideslope_angle_error_deg (plus or minus) (estimated)
inline constexpr double kScenarioGlideslopeAngleErrorMaxDeg = 1.0;

/// Highest decision height. [ft]
/// Text pilot decision height_ft (estimated)
inline constexpr double kScenarioDecisionHeightMaxFt = 5000.0;

/// Largest ILS deviation limit, in dots. [1]
/// Text pilot decision localizer_dots, glideslope_dots (estimated)
inline constexpr double kScenarioIlsDotsMax = 2.0;

/// Highest decrab height. [ft]
/// Text pilot decrab height_ft (estimated)
inline constexpr double kScenarioDecrabHeightMaxFt = 500.0;

/// Slowest true airspeed trim attempts (the request is refused below it). [fps]
/// Text b720 trim; initial.trim (estimated)
inline constexpr double kTrimAirspeedMinFps = 10.0;

/// Steepest bank trim attempts (the request is refused at or beyond it). [deg]
/// Text b720 trim --bank-deg; initial.trim bank_deg (estimated)
inline constexpr double kTrimBankMaxDeg = 80.0;

/// Altitude of a trim request that does not say (the report's cruise condition). [ft]
/// Text TrimRequest (runtime/analysis/include/b720/analysis/trim.h) (estimated)
inline constexpr double kTrimDefaultAltitudeFt = 20000.0;

/// Mach number of a trim request that does not say (the report's cruise condition). [1]
/// Text TrimRequest (runtime/analysis/include/b720/analysis/trim.h) (estimated)
inline constexpr double kTrimDefaultMach = 0.4;

/// Highest retard height (pilot.retard.height_ft). [ft]
/// Text pilot retard height_ft (estimated)
inline constexpr double kScenarioRetardHeightMaxFt = 500.0;

}  // namespace b720::tables::common
