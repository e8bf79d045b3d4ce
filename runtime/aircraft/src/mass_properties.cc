// SPDX-License-Identifier: MIT
#include "b720/aircraft/mass_properties.h"

#include <charconv>

namespace b720::aircraft {

namespace {
// Shortest round-trip text: a value just past a limit never prints as the limit itself.
std::string Shortest(double v) {
  char buf[32];
  return std::string(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
}
}  // namespace

std::string CheckLoading(double weight_lbf, double cg_mac) {
  namespace tm = b720::tables::aircraft;
  if (!(weight_lbf >= tm::kWeightMinLbf && weight_lbf <= tm::kWeightMaxLbf)) {
    return "weight " + Shortest(weight_lbf) + " lbf is outside the operating envelope [" + Shortest(tm::kWeightMinLbf) + ", " +
           Shortest(tm::kWeightMaxLbf) + "] lbf (tables/aircraft/mass.yaml)";
  }
  if (!(cg_mac >= tm::kCgMin && cg_mac <= tm::kCgMax)) {
    return "cg " + Shortest(cg_mac) + " MAC is outside the operating envelope [" + Shortest(tm::kCgMin) + ", " + Shortest(tm::kCgMax) +
           "] MAC (tables/aircraft/mass.yaml)";
  }
  return {};
}

}  // namespace b720::aircraft
