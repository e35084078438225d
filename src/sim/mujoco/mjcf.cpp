#include "sim/mujoco/mjcf.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <numbers>

#include "sim/joint_stops.h"
#include "sim/rest_pose.h"

namespace snakebot::sim::mujoco {
namespace {

// The shortest text that reads back to the same double (MuJoCo parses with strtod).
std::string num(double x) { return fmt::format("{}", x); }

std::string vec(const Vec3& v) { return fmt::format("{} {} {}", v[0], v[1], v[2]); }
std::string quat(const Quat& q) { return fmt::format("{} {} {} {}", q[0], q[1], q[2], q[3]); }

// MuJoCo's solver reference (time constant, damping ratio) and impedance, as attribute values.
std::string solref(double timeconst, double dampratio) { return fmt::format("{} {}", timeconst, dampratio); }
std::string solimp(const MujocoParams& p) {
  return fmt::format("{} {} {} 0.5 2", p.solimp_dmin, p.solimp_dmax, p.solimp_width);
}

// MJCF's spellings of the mujoco section's integrators and solvers (MuJoCo's XML reference), which are not
// ours; its cones are spelled as ours.
constexpr auto kMjcfIntegrators = std::to_array<ChoiceName<MujocoIntegrator>>(
    {{MujocoIntegrator::Euler, "Euler"}, {MujocoIntegrator::Implicit, "implicit"}, {MujocoIntegrator::Rk4, "RK4"}});
constexpr auto kMjcfSolvers = std::to_array<ChoiceName<MujocoSolver>>(
    {{MujocoSolver::Newton, "Newton"}, {MujocoSolver::Cg, "CG"}, {MujocoSolver::Pgs, "PGS"}});

std::string option(const SceneConfig& c, const MjcfOptions& o) {
  const auto& p = c.mujoco;
  return fmt::format(
      "  <option timestep=\"{}\" gravity=\"0 0 {}\" integrator=\"{}\" solver=\"{}\" iterations=\"{}\" "
      "tolerance=\"{}\" cone=\"{}\" impratio=\"{}\"/>\n",
      num(o.timestep), num(-c.physics.gravity), name_in(kMjcfIntegrators, p.integrator),
      name_in(kMjcfSolvers, p.solver), p.iterations, num(p.tolerance), p.cone, num(p.impratio));
}

// Buffers sized for every contact the scene can have, so that MuJoCo never drops one (it would warn, and
// the trial would be flagged): every contact involves a moving body, and a sphere or a box in a pile touches
// at most a dozen points at once. The stack holds the solver's matrices for that many constraint rows
// (dense up to 64 degrees of freedom, sparse beyond).
std::string size(const SceneConfig& c, const std::vector<Obstacle>& obstacles) {
  long long dynamic = 0;
  for (const Obstacle& o : obstacles) dynamic += o.dynamic ? 1 : 0;
  const long long moving = c.body.segments + dynamic;
  const long long nv = 6 + 2 * (c.body.segments - 1) + 6 * dynamic;
  const long long nconmax = 12 * moving + 64;
  const long long njmax = 4 * nconmax + 4 * c.body.segments + 64;  // 4 rows per pyramidal contact, stops
  const long long nstack = 4 * njmax * std::min(nv, 64LL) + 10 * nv * nv + 100000;
  return fmt::format("  <size nconmax=\"{}\" njmax=\"{}\" nstack=\"{}\"/>\n", nconmax, njmax, nstack);
}

std::string obstacle_xml(const Obstacle& b, int k, const std::string& indent) {
  const Vec3 half{b.size[0] / 2, b.size[1] / 2, b.size[2] / 2};
  if (!b.dynamic)
    return fmt::format("{}<geom name=\"box{}\" type=\"box\" size=\"{}\" pos=\"{}\" quat=\"{}\"/>\n", indent, k,
                       vec(half), vec(b.position), quat(b.orientation));
  return fmt::format(
      "{0}<body name=\"box{1}\" pos=\"{2}\" quat=\"{3}\">\n{0}  <freejoint/>\n"
      "{0}  <geom name=\"box{1}\" type=\"box\" size=\"{4}\" mass=\"{5}\"/>\n{0}</body>\n",
      indent, k, vec(b.position), quat(b.orientation), vec(half), num(b.mass));
}

bool damaged(const MjcfOptions& o, int joint) {
  return std::find(o.damaged.begin(), o.damaged.end(), joint) != o.damaged.end();
}

// mujoco.servo = "constraint": a powered hinge's servo is a dry-friction constraint row bounded by max_force,
// whose target velocity the scene sets at every step (MujocoScene::apply_servo). A damaged joint has none.
std::string servo_constraint(const SceneConfig& c, const MjcfOptions& o, int joint) {
  if (c.mujoco.servo != MujocoServo::Constraint || damaged(o, joint)) return "";
  return fmt::format(" frictionloss=\"{}\" solreffriction=\"{}\" solimpfriction=\"{}\"", num(c.actuator.max_force),
                     solref(c.mujoco.servo_timeconst, 1.0), solimp(c.mujoco));
}

}  // namespace

std::string snake_mjcf(const SceneConfig& c, const std::vector<Obstacle>& obstacles, const MjcfOptions& o) {
  const auto& b = c.body;
  const auto& p = c.mujoco;
  const double r = b.radius;
  const double stop = stop_radians(c.actuator);
  const double inertia = 0.4 * b.segment_mass * r * r;  // a solid sphere's, as ODE's dMassSetSphereTotal
  std::string x = "<mujoco model=\"snakebot\">\n  <compiler angle=\"radian\"/>\n";
  x += option(c, o);
  x += size(c, obstacles);
  x += fmt::format(
      "  <default>\n"
      "    <geom condim=\"3\" friction=\"{} 0 0\" solref=\"{}\" solimp=\"{}\"/>\n"
      "    <joint type=\"hinge\" limited=\"true\" range=\"{} {}\" solreflimit=\"{}\" solimplimit=\"{}\"/>\n"
      "    <motor ctrllimited=\"true\" ctrlrange=\"{} {}\"/>\n"
      "    <velocity kv=\"{}\" forcelimited=\"true\" forcerange=\"{} {}\"/>\n"
      "  </default>\n",
      num(c.contact.mu), solref(p.contact_timeconst, p.contact_dampratio), solimp(p), num(-stop), num(stop),
      solref(p.limit_timeconst, 1.0), solimp(p), num(-c.actuator.max_force), num(c.actuator.max_force),
      num(p.servo_gain), num(-c.actuator.max_force), num(c.actuator.max_force));
  x += "  <worldbody>\n    <geom name=\"ground\" type=\"plane\" size=\"0 0 1\"/>\n";
  const std::string sphere = fmt::format("type=\"sphere\" size=\"{}\"", num(r));
  const std::string inertial = fmt::format("<inertial pos=\"0 0 0\" mass=\"{}\" diaginertia=\"{} {} {}\"/>",
                                           num(b.segment_mass), num(inertia), num(inertia), num(inertia));
  if (o.held) {
    // Held still: the spheres are part of the world (boxes settle on them; nothing moves them).
    for (int i = 0; i < b.segments; ++i)
      x += fmt::format("    <geom name=\"seg{}\" {} pos=\"{}\"/>\n", i, sphere, vec(rest_position(b, i)));
  } else {
    std::string indent = "    ";
    for (int i = 0; i < b.segments; ++i) {
      const Vec3 pos = i == 0 ? rest_position(b, 0) : Vec3{0, 2 * r, 0};
      x += fmt::format("{}<body name=\"seg{}\" pos=\"{}\">\n", indent, i, vec(pos));
      if (i == 0) {
        x += indent + "  <freejoint/>\n";
      } else {
        const std::string servo = servo_constraint(c, o, i - 1);
        x += fmt::format("{}  <joint name=\"h{}\" axis=\"-1 0 0\" pos=\"0 {} 0\"{}/>\n", indent, i - 1, num(-r), servo);
        x += fmt::format("{}  <joint name=\"v{}\" axis=\"0 0 -1\" pos=\"0 {} 0\"{}/>\n", indent, i - 1, num(-r), servo);
      }
      x += fmt::format("{}  {}\n{}  <geom name=\"seg{}\" {}/>\n", indent, inertial, indent, i, sphere);
      indent += "  ";
    }
    for (int i = b.segments - 1; i >= 0; --i) {
      indent.resize(indent.size() - 2);
      x += indent + "</body>\n";
    }
  }
  for (std::size_t k = 0; k < obstacles.size(); ++k) x += obstacle_xml(obstacles[k], static_cast<int>(k), "    ");
  x += "  </worldbody>\n";
  if (!o.held) {
    // A damaged joint has no actuators at all: nothing drives it, nothing damps it.
    const char* kind = p.servo == MujocoServo::Actuator ? "velocity" : "motor";
    x += "  <actuator>\n";
    for (int j = 0; j + 1 < b.segments && p.servo != MujocoServo::Constraint; ++j)
      if (!damaged(o, j))
        x += fmt::format("    <{1} name=\"ah{0}\" joint=\"h{0}\"/>\n    <{1} name=\"av{0}\" joint=\"v{0}\"/>\n", j,
                         kind);
    x += "  </actuator>\n";
    if (!o.frozen.empty()) {
      // A frozen joint is held straight by an equality constraint on each hinge (q = 0), as hard as a stop.
      x += "  <equality>\n";
      for (int j : o.frozen)
        for (const char* axis : {"h", "v"})
          x += fmt::format("    <joint joint1=\"{}{}\" polycoef=\"0 0 0 0 0\" solref=\"{}\" solimp=\"{}\"/>\n", axis, j,
                           solref(p.limit_timeconst, 1.0), solimp(p));
      x += "  </equality>\n";
    }
  }
  x += "</mujoco>\n";
  return x;
}

}  // namespace snakebot::sim::mujoco
