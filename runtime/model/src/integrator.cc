// SPDX-License-Identifier: MIT
#include "b720/model/integrator.h"

namespace b720::sim {

bool ParseMethod(std::string_view name, Method* m) noexcept {
  if (name == "rk4") *m = Method::kRk4;
  else if (name == "rk2") *m = Method::kRk2;
  else if (name == "euler") *m = Method::kEuler;
  else return false;
  return true;
}

const char* MethodName(Method m) noexcept {
  switch (m) {
    case Method::kRk4: return "rk4";
    case Method::kRk2: return "rk2";
    case Method::kEuler: return "euler";
  }
  return "?";
}

}  // namespace b720::sim
