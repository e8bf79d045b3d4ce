// SPDX-License-Identifier: MIT
#include "b720/aircraft/mass_properties.h"

#include "b720/core/format.h"

#include <charconv>

namespace b720::aircraft {

std::string CheckLoading(double weight_lbf, double cg_mac) {
  namespace tm = b720::tables::aircraft;
  if (!(weight_lbf >= tm::kWeightMinLbf && weight_lbf <= tm::kWeightMaxLbf)) {
    return "weight " + core::FormatShortest(weight_lbf) + " lbf is outside the operating envelope [" + core::FormatShortest(tm::kWeightMinLbf) + ", " +
           core::FormatShortest(tm::kWeightMaxLbf) + "] lbf (tables/aircraft/mass.yaml)";
  }
  if (!(cg_mac >= tm::kCgMin && cg_mac <= tm::kCgMax)) {
    return "cg " + core::FormatShortest(cg_mac) + " MAC is outside the operating envelope [" + core::FormatShortest(tm::kCgMin) + ", " + core::FormatShortest(tm::kCgMax) +
           "] MAC (tables/aircraft/mass.yaml)";
  }
  return {};
}

}  // namespace b720::aircraft
