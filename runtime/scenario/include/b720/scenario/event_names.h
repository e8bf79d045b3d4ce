// SPDX-License-Identifier: MIT
#pragma once

// The names a scenario's events and the panel give the autopilot's channels, its mode
// selectors and the modes a condition waits for: one table each. The scenario loader resolves
// them into enums (an unknown name is a located load error), the panel server reads the same
// tables, and the run only switches on the enums.

#include <cstddef>
#include <optional>
#include <set>
#include <string>
#include <string_view>

#include "b720/autopilot/mode_logic.h"
#include "b720/scenario/scenario.h"

namespace b720::sim {

template <class E>
struct Named {
  std::string_view name;
  E value;
};

/// engage / disengage: [pitch, roll, yaw].
inline constexpr Named<ApChannel> kApChannelNames[] = {
    {"pitch", ApChannel::kPitch}, {"roll", ApChannel::kRoll}, {"yaw", ApChannel::kYaw}};

/// select / deselect: the mode-selector switches (Table 23).
inline constexpr Named<autopilot::Selector> kSelectorNames[] = {{"manual", autopilot::Selector::kManual},
                                                                {"localizer", autopilot::Selector::kLocalizer},
                                                                {"alt_hold", autopilot::Selector::kAltHold},
                                                                {"gs_auto", autopilot::Selector::kGsAuto},
                                                                {"gs_man", autopilot::Selector::kGsMan}};

/// when: {mode_engaged: ...}.
inline constexpr Named<EngagedMode> kEngagedModeNames[] = {{"localizer", EngagedMode::kLocalizer},
                                                           {"altitude_hold", EngagedMode::kAltitudeHold},
                                                           {"glideslope", EngagedMode::kGlideslope},
                                                           {"flare", EngagedMode::kFlare},
                                                           {"go_around", EngagedMode::kGoAround}};

/// The value a table gives `name`, or nullopt.
template <class E, std::size_t N>
[[nodiscard]] constexpr std::optional<E> FromName(const Named<E> (&table)[N], std::string_view name) noexcept {
  for (const Named<E>& n : table) {
    if (n.name == name) return n.value;
  }
  return std::nullopt;
}

/// The name a table gives `value` ("" for none).
template <class E, std::size_t N>
[[nodiscard]] constexpr std::string_view NameOf(const Named<E> (&table)[N], E value) noexcept {
  for (const Named<E>& n : table) {
    if (n.value == value) return n.name;
  }
  return {};
}

/// A table's names as a set (the loader's allowed names; its refusals list them sorted).
template <class E, std::size_t N>
[[nodiscard]] std::set<std::string> NameSet(const Named<E> (&table)[N]) {
  std::set<std::string> out;
  for (const Named<E>& n : table) out.emplace(n.name);
  return out;
}

/// A table's names in its order as a sentence lists them: "pitch, roll or yaw".
template <class E, std::size_t N>
[[nodiscard]] std::string NamesText(const Named<E> (&table)[N]) {
  std::string out;
  for (std::size_t i = 0; i < N; ++i) {
    if (i > 0) out += i + 1 == N ? " or " : ", ";
    out += table[i].name;
  }
  return out;
}

}  // namespace b720::sim
