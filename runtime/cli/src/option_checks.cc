// SPDX-License-Identifier: MIT
#include "b720/cli/option_checks.h"

#include <charconv>
#include <cmath>

#include "b720/core/format.h"
#include "b720/tables/common/input_limits_constants.h"
#include "b720/tables/common/realtime_constants.h"

namespace b720::cli {

CLI::Validator FiniteIn(double lo, double hi, const std::string& unit, const std::string& why) {
  const std::string range = "[" + core::FormatNumber(lo) + ", " + core::FormatNumber(hi) + "]";
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        double v = 0.0;
        // CLI11 takes "" as 0, which no one means.
        if (text.empty()) return "value '' is not a number";
        // CLI11's own conversion, so "+60" or "6e1" are judged as they will be read.
        if (!CLI::detail::lexical_cast(text, v)) return "";  // the conversion reports it
        if (std::isfinite(v) && v >= lo && v <= hi) return "";  // NaN and the infinities are outside every range
        return "value " + text + " is outside " + range + (unit.empty() ? "" : " " + unit) + ", " + why;
      },
      range);
}

CLI::Validator TimeScaleCheck() {
  return FiniteIn(tables::common::kTimeScaleMin, tables::common::kTimeScaleMax, "",
                  "simulated seconds per wall second (tables/common/realtime.yaml time_scale_min, time_scale_max)");
}

CLI::Validator FdmRateCheck() {
  return FiniteIn(tables::common::kFdmRateMinHz, tables::common::kFdmRateMaxHz, "Hz",
                  "FDM packets per second (tables/common/realtime.yaml fdm_rate_min, fdm_rate_max)");
}

bool ParseSite(const std::string& s, realtime::RunwaySite* site, std::string* why) {
  namespace lim = tables::common;
  constexpr const char* kForm = "give LAT_DEG,LON_DEG,ELEVATION_FT,TRUE_HEADING_DEG";
  if (s.empty()) {
    *why = std::string(kForm) + " (leave it out for the default runway, KACY 13)";
    return false;
  }
  double v[4];
  std::size_t at = 0;
  for (int k = 0; k < 4; ++k) {
    const std::size_t end = k < 3 ? s.find(',', at) : s.size();
    if (end == std::string::npos) {
      *why = kForm;
      return false;
    }
    const auto r = std::from_chars(s.data() + at, s.data() + end, v[k]);
    if (r.ec != std::errc() || r.ptr != s.data() + end || !std::isfinite(v[k])) {
      *why = "'" + s.substr(at, end - at) + "' is not a finite number";
      return false;
    }
    at = end + 1;
  }
  // Latitude, longitude and heading are the sphere's own ranges; the elevation a sanity bound.
  if (std::fabs(v[0]) > 90.0 || std::fabs(v[1]) > 180.0 || v[3] < 0.0 || v[3] >= 360.0 || v[2] < lim::kSiteElevationMinFt ||
      v[2] > lim::kSiteElevationMaxFt) {
    *why = "latitude within +-90, longitude within +-180, elevation " + core::FormatNumber(lim::kSiteElevationMinFt) + " .. " +
           core::FormatNumber(lim::kSiteElevationMaxFt) + " ft (tables/common/input_limits.yaml), heading 0 .. 360 deg";
    return false;
  }
  site->latitude_deg = v[0];
  site->longitude_deg = v[1];
  site->elevation_ft = v[2];
  site->true_heading_deg = v[3];
  return true;
}

CLI::Validator SiteCheck() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        realtime::RunwaySite site;
        std::string why;
        return ParseSite(text, &site, &why) ? "" : why;
      },
      "LAT_DEG,LON_DEG,ELEVATION_FT,TRUE_HEADING_DEG");
}

}  // namespace b720::cli
