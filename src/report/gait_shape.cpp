#include "report/gait_shape.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>

namespace snakebot::report {
namespace {

using sim::Vec3;
using namespace shape_rules;

Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec3 add(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
Vec3 scale(const Vec3& a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }
double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }
double horizontal_norm(const Vec3& a) { return std::hypot(a[0], a[1]); }
std::optional<Vec3> unit(const Vec3& a) {
  const double n = norm(a);
  if (!(n > 1e-12)) return std::nullopt;
  return scale(a, 1 / n);
}

// The angle between two horizontal directions, folded into 0..90 degrees (a track has no sense).
double line_angle_deg(const Vec3& a, const Vec3& b) {
  const double na = horizontal_norm(a), nb = horizontal_norm(b);
  const double c = std::abs(a[0] * b[0] + a[1] * b[1]) / (na * nb);
  return std::acos(std::clamp(c, 0.0, 1.0)) * 180 / std::numbers::pi;
}

// The angular velocity (world frame) that turns orientation q0 into q1 in dt; quaternions as ODE's (w, x, y, z),
// body to world.
Vec3 angular_velocity(const sim::Quat& q0, const sim::Quat& q1, double dt) {
  // q = q1 * conj(q0): the rotation in the world frame between the two poses.
  const double w0 = q0[0], x0 = -q0[1], y0 = -q0[2], z0 = -q0[3];
  double w = q1[0] * w0 - q1[1] * x0 - q1[2] * y0 - q1[3] * z0;
  Vec3 v = {q1[0] * x0 + q1[1] * w0 + q1[2] * z0 - q1[3] * y0, q1[0] * y0 - q1[1] * z0 + q1[2] * w0 + q1[3] * x0,
            q1[0] * z0 + q1[1] * y0 - q1[2] * x0 + q1[3] * w0};
  if (w < 0) w = -w, v = scale(v, -1);  // the shorter way round
  const double s = norm(v);
  if (s < 1e-12) return {0, 0, 0};
  const double angle = 2 * std::atan2(s, w);
  return scale(v, angle / (s * dt));
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

}  // namespace

const char* shape_name(BodyShape s) {
  switch (s) {
    case BodyShape::Straight: return "straight";
    case BodyShape::Arc: return "arc";
    case BodyShape::Helix: return "helix";
    case BodyShape::Wave: return "wave";
  }
  return "?";
}

const char* contact_mode_name(ContactMode m) {
  switch (m) {
    case ContactMode::None: return "none";
    case ContactMode::Static: return "static";
    case ContactMode::Rolling: return "rolling";
    case ContactMode::Sliding: return "sliding";
  }
  return "?";
}

std::string GaitShape::name() const {
  const char* how = contacts == ContactMode::Static    ? "static-contact"
                    : contacts == ContactMode::Rolling ? "rolling"
                    : contacts == ContactMode::Sliding ? "sliding"
                                                       : "airborne";
  return fmt::format("{} {}", how, shape_name(shape));
}

BodyPose body_pose(const std::vector<Vec3>& centres) {
  BodyPose pose;
  std::vector<Vec3> links;
  for (std::size_t i = 1; i < centres.size(); ++i)
    if (auto t = unit(sub(centres[i], centres[i - 1]))) links.push_back(*t);
  // The plane of each bent joint by its normal; consecutive bent joints compared about the link between.
  std::optional<Vec3> last_normal;
  double twist = 0;
  for (std::size_t i = 1; i < links.size(); ++i) {
    const Vec3 n = cross(links[i - 1], links[i]);
    const double bend = std::atan2(norm(n), dot(links[i - 1], links[i]));
    pose.bend_rad += bend;
    if (bend < kMinBendRad) continue;
    const Vec3 normal = scale(n, 1 / norm(n));
    if (last_normal) {
      const double turn = std::atan2(dot(cross(*last_normal, normal), links[i - 1]), dot(*last_normal, normal));
      if (std::abs(turn) > kReversalRad)
        ++pose.reversals;
      else
        twist += turn;
    }
    last_normal = normal;
  }
  pose.twist_rad = std::abs(twist);
  return pose;
}

BodyShape classify_shape(double bend_rad, double twist_rad, double reversals) {
  if (bend_rad < kStraightBendRad) return BodyShape::Straight;
  if (reversals >= 1) return BodyShape::Wave;
  return twist_rad >= kHelixTwistRad ? BodyShape::Helix : BodyShape::Arc;
}

GaitShape gait_shape(const Recording& r, double from_fraction) {
  GaitShape g;
  if (r.frames.size() < 3 || r.segments <= 0 || r.control_hz <= 0) return g;
  const auto first = static_cast<std::size_t>(std::clamp(from_fraction, 0.0, 1.0) * (r.frames.size() - 1));
  const std::size_t last = r.frames.size() - 1;

  std::vector<double> bend, twist, reversals;
  for (std::size_t k = first; k <= last; ++k) {
    const BodyPose p = body_pose(r.frames[k].position);
    bend.push_back(p.bend_rad), twist.push_back(p.twist_rad), reversals.push_back(p.reversals);
  }
  g.bend_rad = median(bend), g.twist_rad = median(twist), g.reversals = median(reversals);
  g.shape = classify_shape(g.bend_rad, g.twist_rad, g.reversals);

  // The body's speed over the measured part, and its direction (the start's long axis, +Y, for a posture).
  const double seconds = static_cast<double>(last - first) / r.control_hz;
  const Vec3 moved = sub(r.frames[last].com, r.frames[first].com);
  const double body_speed = std::max(horizontal_norm(moved) / std::max(seconds, 1e-9), kMinBodySpeed);
  const Vec3 travel = horizontal_norm(moved) > 1e-9 ? moved : Vec3{0, 1, 0};

  const double dt = 2 / r.control_hz;  // central differences over frames k-1 .. k+1
  long samples = 0, contacts = 0, still = 0, rolling = 0, sliding = 0;
  double angle_sum = 0;
  for (std::size_t k = std::max<std::size_t>(first, 1); k < last; ++k) {
    const sim::Frame &before = r.frames[k - 1], &now = r.frames[k], &after = r.frames[k + 1];
    const auto n = static_cast<int>(now.position.size());
    for (int s = 0; s < n; ++s) {
      ++samples;
      if (!now.ground_contact[s]) continue;
      ++contacts;
      const Vec3 v = scale(sub(after.position[s], before.position[s]), 1 / dt);
      const double speed = horizontal_norm(v);
      Vec3 trace;
      if (speed < kStaticSpeedShare * body_speed) {
        ++still;
        // The body is laid along a static contact's track: the line through its neighbours.
        trace = sub(now.position[std::min(s + 1, n - 1)], now.position[std::max(s - 1, 0)]);
      } else {
        // The contact point, under the centre, moves at v + w x (0, 0, -R).
        const Vec3 w = angular_velocity(before.orientation[s], after.orientation[s], dt);
        const Vec3 point = add(v, cross(w, Vec3{0, 0, -r.radius}));
        ++(horizontal_norm(point) < kRollingSlipShare * speed ? rolling : sliding);
        trace = v;
      }
      if (horizontal_norm(trace) > 1e-12) angle_sum += line_angle_deg(trace, travel);
    }
  }
  if (samples > 0) g.contact_share = static_cast<double>(contacts) / samples;
  if (contacts > 0) {
    g.static_share = static_cast<double>(still) / contacts;
    g.rolling_share = static_cast<double>(rolling) / contacts;
    g.sliding_share = static_cast<double>(sliding) / contacts;
    g.track_angle_deg = angle_sum / contacts;
    g.contacts = still >= rolling && still >= sliding ? ContactMode::Static
                 : rolling >= sliding                 ? ContactMode::Rolling
                                                      : ContactMode::Sliding;
  }
  return g;
}

}  // namespace snakebot::report
