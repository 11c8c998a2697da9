// The spheres of the 3-D slot (colloids/SphereDynamics.h, sim/SlotSystem.h):
// conservation of momentum and energy with the solvent, the 48-24 shell,
// sticky capture on the x and z walls, equipartition through the solvent and
// the same result on 1 and 2 threads.
#include <omp.h>

#include <catch2/catch.hpp>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "TestSupport.h"

#include "colloids/SphereDynamics.h"
#include "colloids/SphereInsertion.h"
#include "sim/SlotSystem.h"

using namespace clogsim;

namespace {

SolventParams solvent3(double M, Thermostat th) {
  SolventParams p;
  p.density = M;
  p.thermostat = th;
  return p;
}

ColloidParams spheres(int count) {
  ColloidParams c;
  c.count = count;
  c.diameter = 3.0;
  c.epsCC = 10.0;
  return c;
}

std::array<double, 3> totalMomentum(const SlotSystem& sys) {
  std::array<double, 3> m{0, 0, 0};
  const SolventParticles3& p = sys.solvent().particles();
  for (std::size_t i = 0; i < p.size(); ++i) {
    m[0] += p.vx[i];
    m[1] += p.vy[i];
    m[2] += p.vz[i];
  }
  const Spheres& s = sys.spheres();
  for (std::size_t i = 0; i < s.size(); ++i) {
    m[0] += s.mass[i] * s.vx[i];
    m[1] += s.mass[i] * s.vy[i];
    m[2] += s.mass[i] * s.vz[i];
  }
  return m;
}

double totalEnergy(const SlotSystem& sys) {
  const SolventParticles3& p = sys.solvent().particles();
  const Spheres& s = sys.spheres();
  double e = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) e += 0.5 * (p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i] + p.vz[i] * p.vz[i]);
  for (std::size_t i = 0; i < s.size(); ++i)
    e += 0.5 * s.mass[i] * (s.vx[i] * s.vx[i] + s.vy[i] * s.vy[i] + s.vz[i] * s.vz[i]);
  return e + sys.dynamics()->colloidEnergy(s) + sys.dynamics()->couplingEnergy(s, p);
}

double closestApproach(const SlotSystem& sys) {
  const SolventParticles3& p = sys.solvent().particles();
  const Spheres& s = sys.spheres();
  const Slot& slot = sys.solvent().slot();
  double best = 1e300;
  for (std::size_t j = 0; j < p.size(); ++j)
    for (std::size_t i = 0; i < s.size(); ++i)
      best = std::min(best, slot.distance2(p.x[j], p.y[j], p.z[j], s.x[i], s.y[i], s.z[i]));
  return std::sqrt(best);
}

}  // namespace

TEST_CASE("3-D spheres in a periodic box: momentum exact, energy within 1e-3, no solvent in a core",
          "[physics][spheres3d]") {
  // 12^3 periodic, M = 5, no thermostat, no body force: 8 spheres of sigma 3
  // with the default 10 kT well, 300 collision steps of 10 MD steps.
  SlotSystem sys({12, 12, 12, false, false}, solvent3(5.0, Thermostat::None), spheres(8), 0.0, 5);
  REQUIRE(sys.spheres().size() == 8);
  CHECK(closestApproach(sys) >= sys.dynamics()->solventRepulsion().reach());
  const double e0 = totalEnergy(sys);
  double worstP = 0.0, worstE = 0.0, closest = 1e300;
  for (int k = 0; k < 300; ++k) {
    sys.step();
    const auto m = totalMomentum(sys);
    worstP = std::max({worstP, std::fabs(m[0]), std::fabs(m[1]), std::fabs(m[2])});
    if (k % 30 == 29) {
      worstE = std::max(worstE, std::fabs(totalEnergy(sys) / e0 - 1.0));
      closest = std::min(closest, closestApproach(sys));
    }
  }
  WARN("spheres 3-D: largest |P| " << worstP << ", largest relative energy change " << worstE << ", closest solvent "
                                   << closest << " a0, mean near " << sys.dynamics()->meanNear()
                                   << ", sub-cycled particle-steps " << sys.dynamics()->substeppedParticles()
                                   << " (largest k " << sys.dynamics()->maxSubstepsUsed() << ")");
  CHECK(worstP < 1e-9);
  CHECK(worstE < 1e-3);
  CHECK(closest > 1.15);  // 48-24 energy there: ~3,600 kT
  CHECK(sys.dynamics()->marginViolations() == 0);
  // The spheres moved and met the solvent: not a test that cannot fail.
  CHECK(sys.dynamics()->meanNear() > 100.0);
}

TEST_CASE("3-D spheres: a sticky wall on x and on z immobilises a sphere that touches it", "[physics][spheres3d]") {
  SlotBox box{16, 16, 12, true, true};
  ColloidParams c = spheres(2);
  SlotSystem sys(box, solvent3(5.0, Thermostat::MaxwellBoltzmannScaling), c, 0.0, 9);
  Spheres& s = sys.spheres();
  // One sphere heading for z = 0, one for x = Lx.
  s.x[0] = 8.0, s.y[0] = 4.0, s.z[0] = 2.4, s.vx[0] = 0.0, s.vy[0] = 0.0, s.vz[0] = -2.0;
  s.x[1] = 13.4, s.y[1] = 12.0, s.z[1] = 6.0, s.vx[1] = 2.0, s.vy[1] = 0.0, s.vz[1] = 0.0;
  relocateSolvent3(sys.solvent().slot(), 9, s, sys.dynamics()->solventRepulsion().reach(), sys.solvent().particles());
  sys.advance(20);
  const double touch = sys.dynamics()->wall().touchDistance();
  REQUIRE(s.state[0] == ColloidState::Wall);
  REQUIRE(s.state[1] == ColloidState::Wall);
  CHECK(s.z[0] < touch);
  CHECK(16.0 - s.x[1] < touch);
  CHECK(s.attachStep[0] > 0);
  const double z0 = s.z[0], x1 = s.x[1];
  sys.advance(20);
  CHECK(s.z[0] == z0);
  CHECK(s.x[1] == x1);
  CHECK(s.vx[0] == 0.0);
  CHECK(s.vz[1] == 0.0);
}

TEST_CASE("3-D spheres take the solvent's temperature: <M V^2> = 3 kT within 8 %", "[physics][spheres3d]") {
  // Periodic 14^3, M = 5, thermostatted solvent; the spheres start at rest
  // and are heated by the solvent alone.
  SlotSystem sys({14, 14, 14, false, false}, solvent3(5.0, Thermostat::MaxwellBoltzmannScaling), spheres(8), 0.0, 17);
  Spheres& s = sys.spheres();
  for (std::size_t i = 0; i < s.size(); ++i) s.vx[i] = s.vy[i] = s.vz[i] = 0.0;
  sys.advance(300);
  double sum = 0.0;
  int n = 0;
  for (int k = 0; k < 1500; ++k) {
    sys.step();
    for (std::size_t i = 0; i < s.size(); ++i, ++n)
      sum += s.mass[i] * (s.vx[i] * s.vx[i] + s.vy[i] * s.vy[i] + s.vz[i] * s.vz[i]);
  }
  const double kT = sum / n / 3.0;
  WARN("spheres 3-D: kinetic temperature " << kT << " kT (mass " << s.mass[0] << ")");
  CHECK(kT == Approx(1.0).epsilon(0.08));
}

TEST_CASE("3-D near test: exactly the particles within reach of a sphere, the tight cell faces too",
          "[spheres3d]") {
  // As the 2-D test: particles on the sphere of their reach and on the cell
  // face nearest to a sphere, just inside and just outside.
  SolventParams solvent = solvent3(5.0, Thermostat::None);
  ColloidParams colloids = spheres(6);
  const SlotSystem sys({14, 18, 12, true, true}, solvent, colloids, 0.002, 5);
  const Slot& slot = sys.solvent().slot();
  SphereDynamics md(slot, solvent, colloids, 0.002);
  const Spheres& s = sys.spheres();
  md.beginInterval(s);
  SolventParticles3 p = sys.solvent().particles();
  const double dt = solvent.dt, base = md.solventRepulsion().reach() + md.margin() + 0.5 * 0.002 * dt * dt;
  std::size_t inside = 0;
  auto add = [&](double x, double y, double z, double v, double side, double th) {
    if (x <= 0.0 || x >= slot.lx() || z <= 0.0 || z >= slot.lz()) return;
    p.x.push_back(x), p.y.push_back(Box::wrap(y, slot.ly())), p.z.push_back(z);
    p.vx.push_back(0.6 * v * std::cos(th)), p.vy.push_back(0.6 * v * std::sin(th)), p.vz.push_back(0.8 * v);
    inside += side < 1.0;
  };
  for (std::size_t i = 0; i < s.size(); ++i)
    for (const double side : {1.0 - 1e-9, 1.0 + 1e-9}) {
      for (int a = 0; a < 40; ++a)
        for (const double v : {0.0, 0.7, 2.5, 6.0}) {
          const double d = (base + v * dt) * side, th = 0.157 * a, ph = 0.37 * a + 0.2 * static_cast<double>(i);
          add(s.x[i] + d * std::sin(th) * std::cos(ph), s.y[i] + d * std::sin(th) * std::sin(ph),
              s.z[i] + d * std::cos(th), v, side, ph);
        }
      for (int m = 1; m <= 4; ++m)
        for (int axis = 0; axis < 3; ++axis) {  // the near face of the cell m beyond the centre's along an axis
          const double c[3] = {s.x[i], s.y[i], s.z[i]};
          const double d = std::floor(c[axis]) - c[axis] + m, v = (d * side - base) / dt;
          if (v < 0.0 || v * dt > 0.9) continue;
          double r[3] = {c[0], c[1], c[2]};
          r[axis] += d;
          add(r[0], r[1], r[2], v, side, 0.3 * m);
        }
    }
  p.cell.resize(p.x.size());
  std::vector<std::uint8_t> flags;
  std::vector<std::uint32_t> near;
  md.collectNear(p, flags, near);
  std::size_t wrong = 0, marked = 0;
  for (std::size_t j = 0; j < p.size(); ++j) {
    const double speed = std::sqrt(p.vx[j] * p.vx[j] + p.vy[j] * p.vy[j] + p.vz[j] * p.vz[j]), r = base + speed * dt;
    bool within = false;
    for (std::size_t i = 0; i < s.size(); ++i)
      within = within || slot.distance2(p.x[j], p.y[j], p.z[j], s.x[i], s.y[i], s.z[i]) < r * r;
    wrong += (flags[j] != 0) != within;
    marked += flags[j];
  }
  CHECK(inside > 400);
  CHECK(marked > inside);
  CHECK(wrong == 0);
}

TEST_CASE("3-D spheres: the same run on 1 and 2 threads, bit for bit", "[spheres3d]") {
  std::array<std::vector<double>, 2> out;
  for (int t = 1; t <= 2; ++t) {
    omp_set_num_threads(t);
    SlotSystem sys({14, 20, 10, true, true}, solvent3(5.0, Thermostat::MaxwellBoltzmannScaling), spheres(6), 0.01, 23);
    sys.advance(60);
    const Spheres& s = sys.spheres();
    const SolventParticles3& p = sys.solvent().particles();
    for (std::size_t i = 0; i < s.size(); ++i) out[t - 1].insert(out[t - 1].end(), {s.x[i], s.y[i], s.z[i], s.vz[i]});
    for (std::size_t i = 0; i < p.size(); i += 97) out[t - 1].insert(out[t - 1].end(), {p.x[i], p.vy[i]});
  }
  omp_set_num_threads(2);
  CHECK(out[0] == out[1]);
}

TEST_CASE("3-D calibrate and flow.peclet: the spheres' D from their VACF drives a Peclet run", "[cli][spheres3d]") {
  const std::string dir = test::tempDir("calibrate-3d");
  const std::string box = "--set box.lx=12 --set box.ly=12 --set box.lz=12 ";
  std::string out;
  REQUIRE(test::runClogsim("calibrate " + box + "--colloids 2 --warmup 100 --steps 1500 --lags 100 -o " + dir +
                               "/cal.toml",
                           &out) == 0);
  INFO(out);
  CHECK(out.find("from 2 spheres") != std::string::npos);
  const std::string fragment = test::readText(std::filesystem::path(dir) / "cal.toml");
  const double D = std::stod(fragment.substr(fragment.find("colloid_diffusion = ") + 20));
  // Stokes-Einstein with the analytic eta = rho nu (M = 5, alpha 90: nu = 0.499) and R = 1.5 gives 0.028;
  // SRD adds an Enskog part and the short run its noise: a broad window, but a wrong d or D would leave it.
  CHECK(D > 0.015);
  CHECK(D < 0.06);
  // Pe = v R / D: a run at Pe = 2 is driven to the mean velocity 2 D / R.
  REQUIRE(test::runClogsim("run -q " + box + "--set colloids.count=2 --set flow.peclet=2 --set run.steps=20 -c " +
                               dir + "/cal.toml -o " + dir + "/run") == 0);
  const std::string summary = test::readText(std::filesystem::path(dir) / "run" / "summary.txt");
  char want[64];
  std::snprintf(want, sizeof want, "%.6g a0/t0", 2.0 * std::stod(fragment.substr(fragment.find("colloid_diffusion = ") + 20)) / 1.5);
  CHECK(summary.find(want) != std::string::npos);
}

TEST_CASE("3-D: flow.initial_profile = poiseuille starts the slot on the duct's series solution", "[cli][spheres3d]") {
  const std::string dir = test::tempDir("slot-profile");
  const std::string args = "run -q --set box.lx=10 --set box.ly=12 --set box.lz=6 --set solvent.density=10 "
                           "--set flow.mean_velocity=0.2 --set colloids.count=2 --set run.steps=10 "
                           "--set output.interval=10 --set output.vtk_interval=0";
  REQUIRE(test::runClogsim(args + " --set flow.initial_profile='\"poiseuille\"' -o " + dir + "/profile") == 0);
  REQUIRE(test::runClogsim(args + " -o " + dir + "/rest") == 0);
  auto firstK = [&](const std::string& run) {
    const std::string t = test::readText(std::filesystem::path(dir) / run / "timeseries.csv");
    std::size_t at = t.find("\n10,");
    REQUIRE(at != std::string::npos);
    for (int comma = 0; comma < 4; ++comma) at = t.find(',', at + 1);  // step,time,mean_vy,clean_mean_vy,k_over_k0
    return std::stod(t.substr(at + 1));
  };
  const double profile = firstK("profile"), rest = firstK("rest");
  INFO("k/k0 after 10 steps: " << profile << " (on the profile), " << rest << " (from rest)");
  CHECK(profile == Approx(1.0).margin(0.1));
  CHECK(rest < 0.5);
}
