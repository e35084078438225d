// Tests for report/gait_shape.cpp: the body's shape of constructed chains (a line, an arc, a helix, an
// S-wave), the contacts of constructed motions (a sphere rolling without slip, one sliding, one standing), and
// the gait classes of real trials of constructed genomes, one of each kind.
#include "report/gait_shape.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>

#include "gp/genome_xml.h"
#include "report/record_trial.h"

namespace snakebot::report {
namespace {

using sim::Vec3;
constexpr double kPi = std::numbers::pi;
constexpr double kLink = 0.4;  // one diameter between centres

std::vector<Vec3> line_chain(int n) {
  std::vector<Vec3> c;
  for (int i = 0; i < n; ++i) c.push_back({0, kLink * i, 0.2});
  return c;
}

// A chain along a circle in the ground plane: every joint bent by `bend` the same way.
std::vector<Vec3> arc_chain(int n, double bend) {
  std::vector<Vec3> c{{0, 0, 0.2}};
  double heading = 0;
  for (int i = 1; i < n; ++i) {
    c.push_back({c.back()[0] + kLink * std::sin(heading), c.back()[1] + kLink * std::cos(heading), 0.2});
    heading += bend;
  }
  return c;
}

// Points on a helix around the Y axis: radius a, `turns` turns over the chain, pitch chosen so the links are
// one diameter long.
std::vector<Vec3> helix_chain(int n, double a, double per_link_angle) {
  const double chord = 2 * a * std::sin(per_link_angle / 2);
  const double rise = std::sqrt(kLink * kLink - chord * chord);
  std::vector<Vec3> c;
  for (int i = 0; i < n; ++i)
    c.push_back({a * std::cos(per_link_angle * i), rise * i, 0.2 + a + a * std::sin(per_link_angle * i)});
  return c;
}

// A planar S: the heading swings as a sine along the body (a lateral wave).
std::vector<Vec3> wave_chain(int n, double amplitude, double cycles) {
  std::vector<Vec3> c{{0, 0, 0.2}};
  for (int i = 1; i < n; ++i) {
    const double heading = amplitude * std::sin(2 * kPi * cycles * i / (n - 1));
    c.push_back({c.back()[0] + kLink * std::sin(heading), c.back()[1] + kLink * std::cos(heading), 0.2});
  }
  return c;
}

TEST(BodyPose, AStraightChainHasNoBend) {
  const BodyPose p = body_pose(line_chain(15));
  EXPECT_NEAR(p.bend_rad, 0, 1e-12);
  EXPECT_EQ(p.reversals, 0);
  EXPECT_EQ(classify_shape(p.bend_rad, p.twist_rad, p.reversals), BodyShape::Straight);
}

TEST(BodyPose, AnArcBendsOneWayInOnePlane) {
  const BodyPose p = body_pose(arc_chain(15, 0.2));
  EXPECT_NEAR(p.bend_rad, 13 * 0.2, 1e-9);
  EXPECT_NEAR(p.twist_rad, 0, 1e-9);
  EXPECT_EQ(p.reversals, 0);
  EXPECT_EQ(classify_shape(p.bend_rad, p.twist_rad, p.reversals), BodyShape::Arc);
}

TEST(BodyPose, AHelixBendsOneWayInAPlaneThatTurns) {
  const BodyPose p = body_pose(helix_chain(15, 0.3, 0.9));
  EXPECT_GT(p.bend_rad, shape_rules::kStraightBendRad);
  EXPECT_EQ(p.reversals, 0);
  EXPECT_GT(p.twist_rad, shape_rules::kHelixTwistRad);
  EXPECT_EQ(classify_shape(p.bend_rad, p.twist_rad, p.reversals), BodyShape::Helix);
}

TEST(BodyPose, AnSWaveReversesItsBend) {
  const BodyPose p = body_pose(wave_chain(15, 0.8, 1.0));
  EXPECT_GE(p.reversals, 1);
  EXPECT_EQ(classify_shape(p.bend_rad, p.twist_rad, p.reversals), BodyShape::Wave);
}

// A recording of a body of 3 segments, its frames as `frame_at(k)` gives them.
Recording moving_recording(const std::function<sim::Frame(int)>& frame_at, int frames) {
  Recording r;
  r.control_hz = 20, r.segments = 3, r.radius = 0.2;
  for (int k = 0; k < frames; ++k) r.frames.push_back(frame_at(k));
  return r;
}

// A rotation of `angle` about the X axis as ODE's (w, x, y, z).
sim::Quat about_x(double angle) { return {std::cos(angle / 2), std::sin(angle / 2), 0, 0}; }

sim::Frame straight_frame(double y_offset, double roll, bool touching) {
  sim::Frame f;
  for (int s = 0; s < 3; ++s) {
    f.position.push_back({kLink * s, y_offset, 0.2});
    f.orientation.push_back(about_x(roll));
    f.ground_contact.push_back(touching);
  }
  f.com = {kLink, y_offset, 0.2};
  return f;
}

TEST(GaitShape, ALogRollingWithoutSlipRolls) {
  // Sideways along +Y at 1 unit/s; a sphere of radius 0.2 rolling without slip turns at v / R about +X.
  const Recording r = moving_recording([](int k) { return straight_frame(k / 20.0, -k / 20.0 / 0.2, true); }, 40);
  const GaitShape g = gait_shape(r, 0);
  EXPECT_EQ(g.shape, BodyShape::Straight);
  EXPECT_NEAR(g.contact_share, 1, 1e-12);
  EXPECT_NEAR(g.rolling_share, 1, 1e-12);
  EXPECT_EQ(g.contacts, ContactMode::Rolling);
  EXPECT_EQ(g.name(), "rolling straight");
  EXPECT_NEAR(g.track_angle_deg, 0, 1e-6);  // each sphere's trace runs along the travel
}

TEST(GaitShape, ALogSlidingWithoutTurningSlides) {
  const Recording r = moving_recording([](int k) { return straight_frame(k / 20.0, 0, true); }, 40);
  const GaitShape g = gait_shape(r, 0);
  EXPECT_NEAR(g.sliding_share, 1, 1e-12);
  EXPECT_EQ(g.contacts, ContactMode::Sliding);
}

TEST(GaitShape, ContactsThatStayWhereTheyTouchedAreStaticAndLieAlongTheBody) {
  // The body (along X) travels along +Y touching with one segment at a time, which stands still from the
  // frame before to the frame after; the track of a static contact is the body's line, here across the travel.
  const auto frame_at = [](int k) {
    sim::Frame f = straight_frame(0, 0, false);
    const int down = k % 3;
    for (int s = 0; s < 3; ++s) {
      f.position[s][1] = k / 20.0;
      f.ground_contact[s] = s == down;
    }
    f.com[1] = k / 20.0;
    return f;
  };
  Recording r = moving_recording(frame_at, 61);
  for (std::size_t k = 1; k + 1 < r.frames.size(); ++k) {
    const int down = static_cast<int>(k % 3);
    r.frames[k - 1].position[down][1] = r.frames[k].position[down][1];
    r.frames[k + 1].position[down][1] = r.frames[k].position[down][1];
  }
  const GaitShape g = gait_shape(r, 0);
  EXPECT_NEAR(g.contact_share, 1.0 / 3, 0.02);
  EXPECT_GT(g.static_share, 0.9);
  EXPECT_EQ(g.contacts, ContactMode::Static);
  EXPECT_GT(g.track_angle_deg, 80);
}

// Real trials of constructed genomes: the classes the issue names, measured from the simulator. A body lying
// on ground of mu = 5 cannot bend in place (the friction of half the body against one joint's 12 N m), so the
// constant shapes are formed on slippery ground (mu = 0.05), where the commanded shape is what the body takes.
GaitShape shape_of(const std::string& genh, const std::string& genv, std::vector<std::string> sets = {}) {
  const std::string xml = "<?xml version=\"1.0\"?><genome><GenH>" + genh + "</GenH><GenV>" + genv + "</GenV></genome>";
  const Config config = load_config({}, sets);
  return gait_shape(record_trial(config, gp::parse_genome_xml(xml, "constructed.xml"), "constructed.xml"));
}

TEST(GaitShapeTrials, ABodyHeldStraightIsStraightOnStaticContacts) {
  const GaitShape g = shape_of("<const value=\"0\"/>", "<const value=\"0\"/>");
  EXPECT_EQ(g.shape, BodyShape::Straight);
  EXPECT_EQ(g.contacts, ContactMode::Static);
  EXPECT_NEAR(g.contact_share, 1, 1e-12);
}

TEST(GaitShapeTrials, TheSameBendAtEveryJointIsAnArc) {
  const GaitShape g = shape_of("<const value=\"0\"/>", "<const value=\"0.3\"/>", {"contact.mu=0.05"});
  EXPECT_EQ(g.shape, BodyShape::Arc);
  EXPECT_NEAR(g.bend_rad, 13 * 0.3, 0.1);
}

TEST(GaitShapeTrials, TheSameBendAndLiftAtEveryJointIsAHelix) {
  // Equal horizontal and vertical angles at every joint: a discrete helix, its plane turning by the
  // second-order twist of the two rotations at each joint.
  const GaitShape g = shape_of("<const value=\"0.8\"/>", "<const value=\"0.8\"/>", {"contact.mu=0.05"});
  EXPECT_EQ(g.shape, BodyShape::Helix);
}

TEST(GaitShapeTrials, AHorizontalWaveAlongTheBodyIsAWave) {
  // GenH = 0.8 sin(0.3 time + segment_ID): a wave of about two cycles along the 14 joints.
  const GaitShape g = shape_of(
      "<mul><const value=\"0.8\"/><sin><add><mul><const value=\"0.3\"/><time/></mul><segment_ID/></add></sin></mul>",
      "<const value=\"0\"/>");
  EXPECT_EQ(g.shape, BodyShape::Wave);
  EXPECT_GE(g.reversals, 1);
}

}  // namespace
}  // namespace snakebot::report
