// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/validation/evidence.yaml   Template: concern.h.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
#pragma once

// Published evidence the model is checked against (issue 22): each band is one quantity, the range the public sources give for it and the flight condition it holds at. `b720 validate` computes the model's value at that condition and writes docs/validation.md. None of these numbers is flown on; no source is for the 720B itself except the weights and the stall speed (peers: 707-320B, 707-321, 747-100, CV-880), so a band is the peers' spread, not a measurement of this airplane. The sources' exact locations are in ../shared/reference/public-facts.md section 11 (grades [P] primary, [S] secondary, [M] recalled) and in issue 22's table.

#include <cmath>

#include "b720/tables/support.h"
#include "b720/tables/validation/evidence_constants.h"

static_assert(B720_TABLES_ABI == 1, "Regenerate: python3 -m b720gen --write");

namespace b720::tables::validation {

namespace detail_evidence {
}  // namespace detail_evidence

}  // namespace b720::tables::validation
