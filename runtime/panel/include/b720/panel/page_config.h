// SPDX-License-Identifier: MIT
#pragma once

// What the panel's page draws with that the state does not carry: the ILS siting, the surfaces'
// display ranges, the thrust scale, the flap lever's detents (GET /api/config,
// docs/panel-protocol.md). Every value is read from the generated tables, so that the page holds
// no aircraft or airport datum of its own.

#include <string>

namespace b720::panel {

/// The body of GET /api/config: one JSON object, the same for the whole session.
std::string PageConfigJson();

}  // namespace b720::panel
