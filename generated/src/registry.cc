// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/**/*.yaml   Template: registry.cc.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
#include "b720/tables/registry.h"

#include <array>
#include <vector>

namespace b720::tables {

// Defined in generated/src/<area>/<concern>_registry.cc.
std::span<const RegistryEntry> AeroDragEntries() noexcept;
std::span<const RegistryEntry> AeroGroundEffectEntries() noexcept;
std::span<const RegistryEntry> AeroHingeEntries() noexcept;
std::span<const RegistryEntry> AeroLiftEntries() noexcept;
std::span<const RegistryEntry> AeroPitchEntries() noexcept;
std::span<const RegistryEntry> AeroRollEntries() noexcept;
std::span<const RegistryEntry> AeroSideEntries() noexcept;
std::span<const RegistryEntry> AeroStallEntries() noexcept;
std::span<const RegistryEntry> AeroYawEntries() noexcept;
std::span<const RegistryEntry> AircraftAircraftEntries() noexcept;
std::span<const RegistryEntry> AircraftDomainEntries() noexcept;
std::span<const RegistryEntry> AircraftEnvelopeEntries() noexcept;
std::span<const RegistryEntry> AircraftMassEntries() noexcept;
std::span<const RegistryEntry> AtmosphereAtmosphereEntries() noexcept;
std::span<const RegistryEntry> AutopilotAlignEntries() noexcept;
std::span<const RegistryEntry> AutopilotApproachGuardEntries() noexcept;
std::span<const RegistryEntry> AutopilotAutopilotEntries() noexcept;
std::span<const RegistryEntry> AutopilotFlareEntries() noexcept;
std::span<const RegistryEntry> AutopilotGlideslopeDamperEntries() noexcept;
std::span<const RegistryEntry> AutopilotIlsEntries() noexcept;
std::span<const RegistryEntry> AutopilotLandingMonitorEntries() noexcept;
std::span<const RegistryEntry> AutopilotLocalizerBlendEntries() noexcept;
std::span<const RegistryEntry> AutopilotPilotAidEntries() noexcept;
std::span<const RegistryEntry> AutopilotRetardEntries() noexcept;
std::span<const RegistryEntry> AutopilotSensorErrorsEntries() noexcept;
std::span<const RegistryEntry> AutopilotThrustPitchEntries() noexcept;
std::span<const RegistryEntry> CommonErrorModelLimitsEntries() noexcept;
std::span<const RegistryEntry> CommonInputLimitsEntries() noexcept;
std::span<const RegistryEntry> CommonRealtimeEntries() noexcept;
std::span<const RegistryEntry> CommonRunLimitsEntries() noexcept;
std::span<const RegistryEntry> CommonScenarioLimitsEntries() noexcept;
std::span<const RegistryEntry> ControlsAileronEntries() noexcept;
std::span<const RegistryEntry> ControlsElevatorEntries() noexcept;
std::span<const RegistryEntry> ControlsRudderEntries() noexcept;
std::span<const RegistryEntry> ControlsSpoilerEntries() noexcept;
std::span<const RegistryEntry> EngineEngineEntries() noexcept;
std::span<const RegistryEntry> EngineInstallationEntries() noexcept;
std::span<const RegistryEntry> EnvironmentAirportEntries() noexcept;
std::span<const RegistryEntry> EnvironmentTurbulenceEntries() noexcept;
std::span<const RegistryEntry> EnvironmentWindEntries() noexcept;
std::span<const RegistryEntry> GroundAirframeEntries() noexcept;
std::span<const RegistryEntry> GroundGearEntries() noexcept;
std::span<const RegistryEntry> GroundLandingEntries() noexcept;
std::span<const RegistryEntry> GroundRolloutEntries() noexcept;

namespace {

const std::vector<RegistryEntry>& All() {
  static const std::vector<RegistryEntry> all = [] {
    std::vector<RegistryEntry> v;
    for (const auto part : std::array{AeroDragEntries(), AeroGroundEffectEntries(), AeroHingeEntries(), AeroLiftEntries(), AeroPitchEntries(), AeroRollEntries(), AeroSideEntries(), AeroStallEntries(), AeroYawEntries(), AircraftAircraftEntries(), AircraftDomainEntries(), AircraftEnvelopeEntries(), AircraftMassEntries(), AtmosphereAtmosphereEntries(), AutopilotAlignEntries(), AutopilotApproachGuardEntries(), AutopilotAutopilotEntries(), AutopilotFlareEntries(), AutopilotGlideslopeDamperEntries(), AutopilotIlsEntries(), AutopilotLandingMonitorEntries(), AutopilotLocalizerBlendEntries(), AutopilotPilotAidEntries(), AutopilotRetardEntries(), AutopilotSensorErrorsEntries(), AutopilotThrustPitchEntries(), CommonErrorModelLimitsEntries(), CommonInputLimitsEntries(), CommonRealtimeEntries(), CommonRunLimitsEntries(), CommonScenarioLimitsEntries(), ControlsAileronEntries(), ControlsElevatorEntries(), ControlsRudderEntries(), ControlsSpoilerEntries(), EngineEngineEntries(), EngineInstallationEntries(), EnvironmentAirportEntries(), EnvironmentTurbulenceEntries(), EnvironmentWindEntries(), GroundAirframeEntries(), GroundGearEntries(), GroundLandingEntries(), GroundRolloutEntries()}) {
      v.insert(v.end(), part.begin(), part.end());
    }
    return v;
  }();
  return all;
}

}  // namespace

std::span<const RegistryEntry> AllEntries() noexcept { return All(); }

const RegistryEntry* FindEntry(std::string_view id) noexcept {
  for (const auto& e : All()) {
    if (id == e.id) return &e;
  }
  return nullptr;
}

ProvenanceCounts CountProvenance() noexcept {
  return ProvenanceCounts{149, 20, 564};
}

}  // namespace b720::tables
