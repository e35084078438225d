// Tests for report/gait_measures.cpp: the central segment's loop around the centre of mass in the vertical plane
// of travel, its extents up and along in body diameters over the steady part of the trial, and their ratio.
#include "report/gait_measures.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace snakebot::report {
namespace {

// Three segments (the central one is #1) of radius 0.5, frames 0..20, the centre of mass moving 0.1 a frame
// along `travel` (a unit horizontal vector, or zero for a posture). Relative to it, the central segment is at
// `early` in frames 0..9; from frame 10 on it turns around the centre of mass, 45° a frame, `along` times the
// cosine along the travel (or +X) plus `up` times the sine upwards, plus `side` across.
Recording looping(sim::Vec3 travel, double along, double up, sim::Vec3 early = {3, 0, 3}, double side = 0) {
  Recording r;
  r.segments = 3, r.radius = 0.5, r.control_hz = 20;
  const sim::Vec3 ahead = travel[0] == 0 && travel[1] == 0 ? sim::Vec3{1, 0, 0} : travel;
  const sim::Vec3 across{-ahead[1], ahead[0], 0};
  for (int k = 0; k <= 20; ++k) {
    sim::Frame f;
    f.step = k;
    f.com = {0.1 * k * travel[0], 0.1 * k * travel[1], 0.5};
    sim::Vec3 d = early;
    if (k >= 10) {
      const double a = std::numbers::pi / 4 * (k - 10);
      const double u = along * std::cos(a);
      d = {u * ahead[0] + side * across[0], u * ahead[1] + side * across[1], up * std::sin(a)};
    }
    f.position = {f.com, {f.com[0] + d[0], f.com[1] + d[1], f.com[2] + d[2]}, f.com};
    r.frames.push_back(f);
  }
  return r;
}

TEST(GaitMeasures, TheLoopOfTheSecondHalfInDiametersAndItsRatio) {
  // Frames 10..20 hold the whole turn: along 2 * 0.4, up 2 * 0.2, in diameters of 1.
  const LoopShape s = central_segment_loop(looping({1, 0, 0}, 0.4, 0.2));
  EXPECT_NEAR(s.along_diameters, 0.8, 1e-12);
  EXPECT_NEAR(s.up_diameters, 0.4, 1e-12);
  EXPECT_NEAR(s.ratio, 0.5, 1e-12);
  // A circle has a ratio of 1.
  EXPECT_NEAR(central_segment_loop(looping({1, 0, 0}, 0.3, 0.3)).ratio, 1, 1e-12);
}

TEST(GaitMeasures, FromFractionChoosesTheFirstFrameMeasured) {
  const Recording r = looping({1, 0, 0}, 0.4, 0.2);
  // From the start, frames 0..9 count too: along -0.4 .. 3, up -0.2 .. 3.
  const LoopShape all = central_segment_loop(r, 0);
  EXPECT_NEAR(all.along_diameters, 3.4, 1e-12);
  EXPECT_NEAR(all.up_diameters, 3.2, 1e-12);
  // Out of range is clamped: below 0 is the start, above 1 the last frame alone (no extent).
  EXPECT_NEAR(central_segment_loop(r, -1).along_diameters, 3.4, 1e-12);
  const LoopShape last = central_segment_loop(r, 2);
  EXPECT_EQ(last.along_diameters, 0);
  EXPECT_EQ(last.up_diameters, 0);
  EXPECT_EQ(last.ratio, 0);  // no extent along: the ratio is 0, not a division by zero
}

TEST(GaitMeasures, AlongIsTheDirectionOfTravelAndTheSideDoesNotCount) {
  // Travelling along +Y the loop lies in the plane of y and z; a large swing across (x) is not "along".
  const LoopShape s = central_segment_loop(looping({0, 1, 0}, 0.4, 0.2, {0, 0, 0}, 0.9));
  EXPECT_NEAR(s.along_diameters, 0.8, 1e-12);
  EXPECT_NEAR(s.up_diameters, 0.4, 1e-12);
}

TEST(GaitMeasures, APostureMeasuresAlongPlusX) {
  // Not travelling (less than a diameter): "along" is +X.
  const LoopShape s = central_segment_loop(looping({0, 0, 0}, 0.4, 0.2, {0, 0, 0}, 0.9));
  EXPECT_NEAR(s.along_diameters, 0.8, 1e-12);
  EXPECT_NEAR(s.up_diameters, 0.4, 1e-12);
}

TEST(GaitMeasures, ExtentsAreInDiameters) {
  Recording r = looping({1, 0, 0}, 0.4, 0.2);
  r.radius = 0.25;  // half the radius: the same loop is twice as many diameters
  const LoopShape s = central_segment_loop(r);
  EXPECT_NEAR(s.along_diameters, 1.6, 1e-12);
  EXPECT_NEAR(s.up_diameters, 0.8, 1e-12);
  EXPECT_NEAR(s.ratio, 0.5, 1e-12);
}

TEST(GaitMeasures, AnEmptyRecordingMeasuresNothing) {
  const LoopShape s = central_segment_loop(Recording{});
  EXPECT_EQ(s.up_diameters, 0);
  EXPECT_EQ(s.along_diameters, 0);
  EXPECT_EQ(s.ratio, 0);
}

}  // namespace
}  // namespace snakebot::report
