// SPDX-License-Identifier: MIT
// External check of the rigid-body core: torque-free tumbling brick of NASA NESC check case
// Atmos_02 (NASA/TM-2015-218675), body rates within 1e-3 deg/s over 30 s.

#include "b720/core/rigid_body.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "b720/core/units.h"

namespace {

using namespace b720::eom;

struct Row {
  double t, p, q, r;
};

std::vector<Row> LoadReference() {
  std::ifstream f(B720_TEST_DATA_DIR "/nesc/Atmos_02_sim_01.csv");
  std::string line;
  std::getline(f, line);
  std::vector<std::string> names;
  {
    std::stringstream ss(line);
    std::string c;
    while (std::getline(ss, c, ',')) names.push_back(c);
  }
  auto col = [&](const std::string& n) {
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (names[i] == n) return i;
    }
    return names.size();
  };
  const std::size_t ip = col("bodyAngularRateWrtEi_deg_s_Roll"), iq = col("bodyAngularRateWrtEi_deg_s_Pitch"),
                    ir = col("bodyAngularRateWrtEi_deg_s_Yaw"), it = col("time");
  std::vector<Row> rows;
  while (std::getline(f, line)) {
    std::vector<double> v;
    std::stringstream ss(line);
    std::string c;
    while (std::getline(ss, c, ',')) v.push_back(std::stod(c));
    rows.push_back(Row{v[it], v[ip], v[iq], v[ir]});
  }
  return rows;
}

TEST(RigidBodyTest, ReproducesNescAtmos02TumblingBrick) {
  const auto ref = LoadReference();
  ASSERT_GT(ref.size(), 290u);
  const InertiaCoefficients c = MakeInertiaCoefficients(0.00189422, 0.006211019, 0.007194665, 0.0);
  using b720::units::DegToRad;
  using b720::units::RadToDeg;
  Vec3 w{DegToRad(ref[0].p), DegToRad(ref[0].q), DegToRad(ref[0].r)};
  const Vec3 zero{0.0, 0.0, 0.0};
  auto f = [&](const Vec3& s) { return BodyRateDerivatives(c, s, zero); };
  const double dt = 0.001;
  double t = 0.0;
  double worst = 0.0;
  std::size_t k = 1;
  while (k < ref.size()) {
    // RK4 on the three rates.
    const Vec3 k1 = f(w);
    const Vec3 k2 = f({w.x + 0.5 * dt * k1.x, w.y + 0.5 * dt * k1.y, w.z + 0.5 * dt * k1.z});
    const Vec3 k3 = f({w.x + 0.5 * dt * k2.x, w.y + 0.5 * dt * k2.y, w.z + 0.5 * dt * k2.z});
    const Vec3 k4 = f({w.x + dt * k3.x, w.y + dt * k3.y, w.z + dt * k3.z});
    w = {w.x + dt / 6 * (k1.x + 2 * k2.x + 2 * k3.x + k4.x), w.y + dt / 6 * (k1.y + 2 * k2.y + 2 * k3.y + k4.y),
         w.z + dt / 6 * (k1.z + 2 * k2.z + 2 * k3.z + k4.z)};
    t += dt;
    if (std::fabs(t - ref[k].t) < 0.5 * dt) {
      worst = std::fmax(worst, std::fabs(RadToDeg(w.x) - ref[k].p));
      worst = std::fmax(worst, std::fabs(RadToDeg(w.y) - ref[k].q));
      worst = std::fmax(worst, std::fabs(RadToDeg(w.z) - ref[k].r));
      ++k;
    }
  }
  EXPECT_NEAR(t, 30.0, 1e-6);
  EXPECT_LT(worst, 1e-3) << "largest body-rate difference from Atmos_02_sim_01 [deg/s]";
}

TEST(RigidBodyTest, EulerRatesAndDirectionCosinesAreConsistent) {
  // Level, heading east: body x maps to NED east.
  const Vec3 v = BodyToNed(0.0, 0.0, std::acos(-1.0) / 2, Vec3{1.0, 0.0, 0.0});
  EXPECT_NEAR(v.x, 0.0, 1e-15);
  EXPECT_NEAR(v.y, 1.0, 1e-15);
  // Pure yaw rate with wings level: psi-dot equals r.
  const Vec3 e = EulerRates(0.0, 0.0, Vec3{0.0, 0.0, 0.1});
  EXPECT_DOUBLE_EQ(e.z, 0.1);
}

}  // namespace
