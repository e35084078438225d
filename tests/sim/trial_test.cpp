// Tests for src/sim/trial.cpp.
// The trial of seed Fig. 2 on the real simulator: the shipped gaits do what they are meant to, the
// results are reproducible and converged, and broken physics is a flagged result, not a crash.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <thread>
#include <tuple>

#include "core/config.h"
#include "gp/genome_xml.h"
#include "sim/reference_gaits.h"
#include "sim/scene.h"
#include "sim/trial.h"
#include "support/fixtures.h"
#include "tasks/evaluate.h"

namespace snakebot {
namespace {

const std::string kGenomes = std::string(SNAKEBOT_SOURCE_DIR) + "/genomes/";

gp::Score eval_file(const std::string& name, const std::vector<std::string>& sets = {}) {
  return tasks::scored_trial(load_config({}, sets), gp::read_genome_file(kGenomes + name));
}

bool same(const gp::Score& a, const gp::Score& b) {
  const sim::TrialResult &x = a.trial, &y = b.trial;
  return a.fitness == b.fitness && x.distance == y.distance && x.heading_deg == y.heading_deg &&
         x.com_end == y.com_end && x.valid == y.valid && x.flags == y.flags && x.max_com_rise == y.max_com_rise;
}

TEST(Trial, MotionlessGenomeStaysPut) {
  auto r = eval_file("motionless.xml");
  EXPECT_TRUE(r.trial.valid);
  const sim::Vec3 &from = r.trial.com_start, &to = r.trial.com_end;
  double drift = std::hypot(to[0] - from[0], to[1] - from[1], to[2] - from[2]);
  EXPECT_LT(drift, 1e-3);
  EXPECT_LT(r.fitness, 0.01);
}

TEST(Trial, SerpenoidSidewindsSideways) {
  auto r = eval_file("sidewinding.xml");
  EXPECT_TRUE(r.trial.valid) << r.trial.flags.size();
  EXPECT_GE(r.trial.heading_deg, 60.0);
  EXPECT_GT(r.fitness, 30.0);  // more than half a body length per 9 s
}

TEST(Trial, LateralUndulationMovesForward) {
  auto r = eval_file("forward.xml");
  EXPECT_TRUE(r.trial.valid);
  EXPECT_LE(r.trial.heading_deg, 30.0);
  EXPECT_GT(r.trial.distance, 0.2);
}

TEST(Trial, FitnessIsNormalizedToTwoBodyLengths) {
  // The seed's definition: the whole trial, one trial (docs/TASKS.md).
  auto r = eval_file("sidewinding.xml", {"fitness.measure_from=0", "fitness.confirm_finer=0"});
  EXPECT_DOUBLE_EQ(r.fitness, 100.0 * r.trial.distance / 12.0);  // body length 15 x 0.4 = 6
  EXPECT_DOUBLE_EQ(r.trial.velocity, r.trial.distance / 9.0);    // 180 steps x 50 ms
}

TEST(Trial, TheShippedEvolvedGaitSidewindsFasterThanTheSerpenoidAtEveryStepSize) {
  // genomes/evolved_sidewinding.xml: the best of a full Table 1 run (docs/RESULTS.md). If the model changes
  // under it, this says so.
  const auto evolved = eval_file("evolved_sidewinding.xml");
  const auto finer = eval_file("evolved_sidewinding.xml", {"physics.substeps=40", "fitness.confirm_finer=0"});
  const auto serpenoid = eval_file("sidewinding.xml");
  const auto serpenoid_finer = eval_file("sidewinding.xml", {"physics.substeps=40", "fitness.confirm_finer=0"});
  ASSERT_TRUE(evolved.trial.valid);
  EXPECT_NEAR(evolved.fitness, 87.06, 0.01);
  EXPECT_GT(evolved.trial.heading_deg, 60.0);
  EXPECT_NEAR(finer.fitness, evolved.fitness, 0.1 * evolved.fitness);
  EXPECT_GT(evolved.fitness, serpenoid.fitness);      // at the default step
  EXPECT_GT(finer.fitness, serpenoid_finer.fitness);  // and at 4x finer
}

TEST(Trial, TwoEvaluationsAreBitIdentical) {
  EXPECT_TRUE(same(eval_file("sidewinding.xml"), eval_file("sidewinding.xml")));
}

TEST(Trial, ParallelThreadsGiveTheSequentialResult) {
  auto reference = eval_file("sidewinding.xml");
  gp::Score a, b;
  std::thread ta([&] { a = eval_file("sidewinding.xml"); });
  std::thread tb([&] { b = eval_file("sidewinding.xml"); });
  ta.join();
  tb.join();
  EXPECT_TRUE(same(reference, a));
  EXPECT_TRUE(same(reference, b));
}

TEST(Trial, SidewindingIsConvergedInTheStepSize) {
  auto coarse = eval_file("sidewinding.xml");
  auto fine = eval_file("sidewinding.xml", {"physics.substeps=40"});  // 4x finer than the default 10
  ASSERT_TRUE(fine.trial.valid);
  EXPECT_LT(std::abs(fine.fitness - coarse.fitness) / fine.fitness, 0.15)
      << "default " << coarse.fitness << " vs 4x finer " << fine.fitness;
}

// Controllers that whip the body (PHYSICS-NOTES: GenH = segment_ID * (time - c) threw a light body 20
// units through the air). With the default masses none of them may be both valid and fast.
gp::Genome whip(double c, double time_scale, bool vertical) {
  using gp::Node;
  using gp::Op;
  gp::Expr e{{Node{Op::Mul}, Node{Op::SegmentId}, Node{Op::Sub}, Node{Op::Mul}, Node{Op::Const, time_scale},
              Node{Op::Time}, Node{Op::Const, c}}};
  gp::Expr zero{{Node{Op::Const, 0.0}}};
  return vertical ? gp::Genome{zero, e} : gp::Genome{e, zero};
}

// docs/MODEL.md "Segment mass": with mass 1 no whip leaves the ground or crawls fast, in either engine
// (docs/MODEL.md "MuJoCo": one of its calibration criteria). One case per engine and whip family (axis x
// time scale), each over 9 values of c; the single first trial (no confirming trial: it can only lower the
// fitness, so without it the bound is stricter).
class WhippingControllers : public ::testing::TestWithParam<std::tuple<std::string, bool, double>> {};

TEST_P(WhippingControllers, CannotFly) {
  const auto [engine, vertical, scale] = GetParam();
  const Config config = load_config({}, {"fitness.confirm_finer=0", "physics.engine=\"" + engine + "\""});
  for (double c = 0.0; c <= 2.0; c += 0.25) {
    auto r = tasks::scored_trial(config, whip(c, scale, vertical));
    EXPECT_FALSE(r.trial.valid && r.fitness > 10.0) << "c=" << c << " fitness " << r.fitness;
    EXPECT_LT(r.trial.max_com_rise, 0.6) << "c=" << c;
  }
}

INSTANTIATE_TEST_SUITE_P(Trial, WhippingControllers,
                         ::testing::Combine(::testing::Values("ode", "mujoco"), ::testing::Bool(),
                                            ::testing::Values(1.0, 0.2, 0.05)));

// The detector itself: with the light segments of PHYSICS-NOTES the same whips do fly, and are flagged
// as launches.
TEST(Trial, LaunchesOfLightBodiesAreFlaggedAndScoreZero) {
  Config light = load_config({}, {"body.segment_mass=0.034"});
  int launches = 0;
  for (double c = 0.0; c <= 2.0; c += 0.25) {
    auto r = tasks::scored_trial(light, whip(c, 1.0, true));
    if (!r.trial.valid) {
      ++launches;
      EXPECT_EQ(r.fitness, 0.0);
      EXPECT_EQ(r.trial.flags, std::vector<std::string>{"launch"}) << "c=" << c;
    }
  }
  EXPECT_GT(launches, 0);
}

class NanController : public sim::Controller {
 public:
  void desired_angles(int t, std::span<double> h, std::span<double> v) override {
    for (auto& x : h) x = t < 10 ? 0.0 : std::numeric_limits<double>::quiet_NaN();
    for (auto& x : v) x = 0.0;
  }
};

TEST(Trial, NonFinitePhysicsIsAFlaggedResult) {
  NanController nan;
  auto r = sim::run_trial(load_config(), nan);
  EXPECT_FALSE(r.valid);
  EXPECT_EQ(r.flags, std::vector<std::string>{"nonfinite"});
  EXPECT_EQ(tasks::scored_trial(load_config(), nan).fitness, 0.0);  // an invalid trial is not scored
}

TEST(Trial, ExplodingPhysicsIsAFlaggedResult) {
  // A speed bound below what the gait reaches stands in for an exploding simulation.
  auto r = eval_file("sidewinding.xml", {"validity.max_segment_speed=0.05"});
  EXPECT_FALSE(r.trial.valid);
  EXPECT_EQ(r.trial.flags, std::vector<std::string>{"explosion"});
  EXPECT_EQ(r.fitness, 0.0);
}

// Records every frame's joint-relevant geometry to check the stops hold.
class MaxBend : public sim::FrameSink {
 public:
  double max_angle = 0;
  void frame(const sim::Frame& f) override {
    for (std::size_t i = 0; i + 2 < f.position.size(); ++i) {
      // The angle between consecutive links around sphere i+1 is at most the combined joint bend.
      double a[3], b[3];
      for (int k = 0; k < 3; ++k) {
        a[k] = f.position[i + 1][k] - f.position[i][k];
        b[k] = f.position[i + 2][k] - f.position[i + 1][k];
      }
      double dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
      double na = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]),
             nb = std::sqrt(b[0] * b[0] + b[1] * b[1] + b[2] * b[2]);
      max_angle = std::max(max_angle, std::acos(std::clamp(dot / (na * nb), -1.0, 1.0)));
    }
  }
};

TEST(Trial, DesiredAnglesBeyondTheStopsAreClamped) {
  sim::ConstantController bend(0.0, 10.0);  // 10 rad of sideways bend, far beyond the 50 degree stops
  MaxBend sink;
  auto r = sim::run_trial(load_config(), bend, &sink);
  EXPECT_TRUE(r.valid);
  // A link bends about one joint axis: at most 50 degrees (plus ODE's small constraint slack).
  EXPECT_LT(sink.max_angle * 180 / std::numbers::pi, 52.0);
  EXPECT_GT(sink.max_angle * 180 / std::numbers::pi, 45.0);
}

TEST(Trial, SinkSeesEveryControlStep) {
  test::FrameCounter count;
  sim::ConstantController still(0, 0);
  sim::run_trial(load_config({}, {"trial.steps=30"}), still, &count);
  EXPECT_EQ(count.frames, 31);
  EXPECT_EQ(count.segments, 15);
}

// The step-level trial (TrialStepper, the loop run_trial runs): its result after k steps is that of a trial
// of k steps, bit for bit, and every frame carries the joints' angles.
TEST(TrialStepper, TheTrialSoFarIsATrialOfThatLength) {
  const Config config = load_config({}, {"trial.steps=30"});
  const Config shorter = load_config({}, {"trial.steps=12"});
  sim::SerpenoidController gait({0.3, 0.3, 0.2, 0.8, std::numbers::pi / 2});
  test::LastFrame last;
  sim::TrialStepper trial(config, &last);
  std::vector<double> h(trial.joints()), v(trial.joints());
  while (trial.steps_taken() < 12) {
    gait.desired_angles(trial.steps_taken(), h, v);
    trial.step(h, v);
  }
  sim::SerpenoidController again({0.3, 0.3, 0.2, 0.8, std::numbers::pi / 2});
  const sim::TrialResult whole = sim::run_trial(shorter, again);
  const sim::TrialResult so_far = trial.result();
  EXPECT_EQ(so_far.com_end, whole.com_end);
  EXPECT_EQ(so_far.velocity, whole.velocity);
  EXPECT_EQ(so_far.max_com_rise, whole.max_com_rise);
  EXPECT_FALSE(trial.done());
  ASSERT_EQ(last.last.angle_h.size(), 14u);
  EXPECT_EQ(last.last.angle_v[3], trial.scene()->angle_v(3));
}

TEST(TrialStepper, ANonFiniteAngleEndsTheTrialInvalidAndNothingSteps) {
  sim::TrialStepper trial(load_config({}, {"trial.steps=10"}));
  std::vector<double> h(trial.joints(), 0.0), v(trial.joints(), 0.0);
  trial.step(h, v);
  v[5] = std::numeric_limits<double>::quiet_NaN();
  trial.step(h, v);
  EXPECT_TRUE(trial.done());
  const sim::TrialResult r = trial.result();
  EXPECT_FALSE(r.valid);
  EXPECT_EQ(r.flags, std::vector<std::string>{"nonfinite"});
  EXPECT_THROW(trial.step(h, v), std::logic_error);  // over: no step after the end
}

}  // namespace
}  // namespace snakebot
