// Tests for src/sim/trial.cpp in the worlds of src/sim/worlds/.
// Trials in the worlds of docs/WORLDS.md on the real simulator: every world runs the shipped sidewinder to a
// valid result, bit-identically run to run and across threads, and a replay sees every obstacle.
#include <gtest/gtest.h>

#include <thread>

#include "core/config.h"
#include "gp/genome_xml.h"
#include "sim/settle.h"
#include "sim/worlds/layout.h"
#include "tasks/evaluate.h"

namespace snakebot {
namespace {

const gp::Genome& sidewinder() {
  static const gp::Genome g = gp::read_genome_file(std::string(SNAKEBOT_SOURCE_DIR) + "/genomes/sidewinding.xml");
  return g;
}

gp::Score run(const std::vector<std::string>& sets, sim::FrameSink* sink = nullptr) {
  return tasks::scored_trial(load_config({}, sets), sidewinder(), sink);
}

bool same(const gp::Score& a, const gp::Score& b) {
  const sim::TrialResult &x = a.trial, &y = b.trial;
  return a.fitness == b.fitness && x.distance == y.distance && x.heading_deg == y.heading_deg &&
         x.com_start == y.com_start && x.com_end == y.com_end && x.valid == y.valid && x.flags == y.flags &&
         x.max_com_rise == y.max_com_rise && x.max_airborne_s == y.max_airborne_s;
}

// Keeps the obstacles and the last frame's box poses.
struct Scenery : sim::FrameSink {
  int obstacle_calls = 0, frames = 0;
  std::vector<sim::Obstacle> all;
  std::vector<std::size_t> poses_per_frame;
  std::vector<sim::ObstaclePose> last;
  void obstacles(const std::vector<sim::Obstacle>& o) override {
    ++obstacle_calls;
    all = o;
  }
  void frame(const sim::Frame& f) override {
    ++frames;
    poses_per_frame.push_back(f.obstacles.size());
    last = f.obstacles;
  }
};

TEST(WorldTrial, EveryWorldRunsTheSidewinderToAValidResult) {
  for (const char* world : {"flat", "boxes", "burial", "rugged", "pen", "tunnel"}) {
    auto r = run({std::string("world.name=") + world, "trial.steps=60"});
    EXPECT_TRUE(r.trial.valid) << world << " " << (r.trial.flags.empty() ? "" : r.trial.flags[0]);
    EXPECT_GT(r.trial.distance, 0.05) << world;
    EXPECT_GT(r.fitness, 0.0) << world;
  }
}

TEST(WorldTrial, ObstaclesOutOfReachLeaveTheFlatResultUnchanged) {
  // Settling boxes with the body held, and colliding against the obstacle spaces, must not touch the body.
  const auto flat = run({});
  EXPECT_TRUE(same(flat, run({"world.name=boxes", "world.pile_gap_diameters=60"})));
  EXPECT_TRUE(same(flat, run({"world.name=pen", "world.pen_margin_diameters=100"})));
}

TEST(WorldTrial, BoxesPushedAroundAreBitIdenticalRunToRunAndAcrossThreads) {
  const std::vector<std::string> sets = {"world.name=boxes", "trial.steps=80"};
  Scenery first;
  const auto reference = run(sets, &first);
  // The gait reaches the pile and moves boxes: the test is about dynamic obstacles.
  int moved = 0;
  for (std::size_t i = 0; i < first.last.size(); ++i) moved += first.last[i].position != first.all[i].position;
  ASSERT_GT(moved, 0);
  Scenery again, a, b;
  EXPECT_TRUE(same(reference, run(sets, &again)));
  EXPECT_EQ(first.last, again.last);
  gp::Score ra, rb;
  std::thread ta([&] { ra = run(sets, &a); });
  std::thread tb([&] { rb = run({"world.name=rugged", "trial.steps=80"}); });  // another world at the same time
  ta.join();
  tb.join();
  EXPECT_TRUE(same(reference, ra));
  EXPECT_EQ(first.last, a.last);
  EXPECT_TRUE(same(rb, run({"world.name=rugged", "trial.steps=80"})));
}

TEST(WorldTrial, SettlingIsDeterministicInAnyThreadAndIsWhatTrialsStartFrom) {
  // A world of its own (seed 5), so that no earlier test has settled it into the cache.
  const Config c = load_config({}, {"world.name=burial", "world.seed=5", "world.box_count=30"});
  std::vector<sim::Obstacle> a, b;
  std::thread ta([&] { a = sim::settle_obstacles(c.world, sim::scene_config(c)); });
  std::thread tb([&] { b = sim::settle_obstacles(c.world, sim::scene_config(c)); });
  ta.join();
  tb.join();
  EXPECT_EQ(a, b);
  EXPECT_NE(a, sim::build_world_layout(c.world, c.body).obstacles);  // the boxes did fall into place
  EXPECT_EQ(sim::start_obstacles(c.world, sim::scene_config(c)), a);
}

TEST(WorldTrial, ASinkSeesEveryObstacleOnceAndTheBoxesEveryFrame) {
  Scenery boxes;
  run({"world.name=boxes", "trial.steps=10"}, &boxes);
  EXPECT_EQ(boxes.obstacle_calls, 1);
  EXPECT_EQ(boxes.all.size(), 80u);
  EXPECT_EQ(boxes.frames, 11);
  for (std::size_t n : boxes.poses_per_frame) EXPECT_EQ(n, 80u);

  Scenery pen;
  run({"world.name=pen", "trial.steps=10"}, &pen);
  EXPECT_EQ(pen.obstacle_calls, 1);
  EXPECT_EQ(pen.all.size(), 4u);
  for (std::size_t n : pen.poses_per_frame) EXPECT_EQ(n, 0u);  // static walls are sent once only
}

}  // namespace
}  // namespace snakebot
