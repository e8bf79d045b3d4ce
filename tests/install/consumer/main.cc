// SPDX-License-Identifier: MIT
// The installed model from outside the project: `app coeff ID V...` evaluates a generated table
// through the id registry; `app model H_FT V_FPS ALPHA_DEG` the state derivative at a point.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "b720/core/units.h"
#include "b720/model/aircraft_model.h"
#include "b720/tables/registry.h"

int main(int argc, char** argv) {
  if (argc >= 3 && std::strcmp(argv[1], "coeff") == 0) {
    const b720::tables::RegistryEntry* e = b720::tables::FindEntry(argv[2]);
    if (e == nullptr || static_cast<std::size_t>(argc - 3) != e->inputs.size()) return 2;
    std::vector<double> args;
    for (int i = 3; i < argc; ++i) args.push_back(std::strtod(argv[i], nullptr));
    std::printf("%.17g\n", e->eval(args.data()));
    return 0;
  }
  if (argc == 5 && std::strcmp(argv[1], "model") == 0) {
    using namespace b720::eom;
    StateVector x{};
    x[kAltitudeFt] = std::strtod(argv[2], nullptr);
    x[kTrueAirspeedFps] = std::strtod(argv[3], nullptr);
    x[kAlphaRad] = b720::units::DegToRad(std::strtod(argv[4], nullptr));
    x[kThetaRad] = x[kAlphaRad];
    const Controls u{};
    const Environment env{};
    const ModelOptions opt{};
    StateVector xdot{};
    Outputs y{};
    Derivatives(x, u, env, opt, &xdot, &y);
    std::printf("mach %.4f c_l %.4f c_d %.5f\n", y.mach, y.c_l, y.c_d);
    return std::isfinite(y.c_l) && std::isfinite(y.mach) ? 0 : 1;
  }
  std::fprintf(stderr, "usage: app coeff ID V... | app model H_FT V_FPS ALPHA_DEG\n");
  return 2;
}
