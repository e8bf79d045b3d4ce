// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/ground/landing.yaml   Template: concern.h.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
#pragma once

// How a run's landing is judged (summary outcome and touchdown.criteria): the touchdown box, the sink, bank, pitch and speed a landing must stay within to count as `landed`, the landing's load, side load, nose-gear-first contact, the outboard gear's distance from the centreline and the nacelles' and wingtips' clearance, and the structural limit beyond which a contact is a crash. Each criterion's first limit carries its probability (campaign summary criteria.requirement): `limit`, an event to be shown improbable (AC 120-28D practice: about 1e-6; public-facts.md section 12), or `average`, a criterion to be met at 95 % (the touchdown box). The report gives none of these; each is the public criterion or the aircraft geometry it comes from, flagged as estimated where it is one.

#include <cmath>

#include "b720/tables/support.h"
#include "b720/tables/ground/landing_constants.h"

static_assert(B720_TABLES_ABI == 1, "Regenerate: python3 -m b720gen --write");

namespace b720::tables::ground {

namespace detail_landing {
}  // namespace detail_landing

}  // namespace b720::tables::ground
