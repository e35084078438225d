#pragma once
// What a gait is, measured from its recording rather than read from its commands (docs/EXPERIMENTS.md
// "Gait shape"). The seed calls its evolved gait "a rolling helix" whose segments circle the centre of mass
// and whose track on the ground is "a series of diagonal lines" (Sec. 3.1, Fig. 4); biological sidewinding
// instead lifts the body between static contacts. Three things tell these apart:
//   - the body's shape along its length: straight, a planar arc, a helix (one-signed bend whose plane turns
//     along the body), or a travelling wave (the bend reverses along the body);
//   - its ground contacts: static (the segment stays where it touched down), rolling (the sphere turns on
//     its contact point like a free wheel) or sliding;
//   - the tracks' angle to the direction of travel (seed Fig. 4b).
// The thresholds below were fixed before any campaign gait was measured with them.
#include <numbers>
#include <string>
#include <vector>

#include "report/recording.h"

namespace snakebot::report {

enum class BodyShape { Straight, Arc, Helix, Wave };
enum class ContactMode { None, Static, Rolling, Sliding };
const char* shape_name(BodyShape s);           // "straight", "arc", "helix", "wave"
const char* contact_mode_name(ContactMode m);  // "none", "static", "rolling", "sliding"

namespace shape_rules {
// A body bending less than this in all (the sum of the angles between successive links) is straight.
inline constexpr double kStraightBendRad = std::numbers::pi / 4;
// A bend smaller than this at a joint has no defined plane; the joint is skipped when comparing planes.
inline constexpr double kMinBendRad = 0.02;
// The bend reverses (an inflection, as in an S) where its plane turns by more than a right angle from one
// bent joint to the next; a body whose pose reverses at least once in most frames is a wave.
inline constexpr double kReversalRad = std::numbers::pi / 2;
// A one-signed bend whose plane turns by at least a quarter turn along the body is a helix; less, an arc
// (for rolling, a helix twisted less than that is a planar arc).
inline constexpr double kHelixTwistRad = std::numbers::pi / 2;
// A contact is static when its segment's centre moves at less than this share of the body's speed.
inline constexpr double kStaticSpeedShare = 0.5;
// The body's speed for that test is at least this (units/s), so that a posture's contacts are static.
inline constexpr double kMinBodySpeed = 0.05;
// A moving contact rolls when its contact point moves over the ground at less than this share of its
// centre's speed (a sphere rolling without slip: 0; sliding without turning: 1).
inline constexpr double kRollingSlipShare = 0.5;
}  // namespace shape_rules

// One pose of the chain of segment centres.
struct BodyPose {
  double bend_rad = 0;   // sum of the angles between successive links
  double twist_rad = 0;  // |sum of the turns of the bend's plane| between bent joints, reversals left out
  int reversals = 0;     // joints where the bend's plane turns by more than kReversalRad
};
BodyPose body_pose(const std::vector<sim::Vec3>& centres);
// The shape of the rules above from a pose's figures (medians over frames for a gait).
BodyShape classify_shape(double bend_rad, double twist_rad, double reversals);

struct GaitShape {
  // The body, the median over the frames of the measured part.
  double bend_rad = 0, twist_rad = 0, reversals = 0;
  // The contacts, over every segment and frame of the measured part (but its first and last frame).
  double contact_share = 0;  // segment-frames touching a support: 1 = the whole body always down
  double static_share = 0, rolling_share = 0, sliding_share = 0;  // of the contacts; they add up to 1
  // The tracks: each contact leaves its trace along the body (a static contact: the body is laid along
  // the track) or along its own motion (a moving one); the mean angle of those traces to the travel, 0..90.
  double track_angle_deg = 0;
  BodyShape shape = BodyShape::Straight;
  ContactMode contacts = ContactMode::None;  // the most common kind of contact
  std::string name() const;                  // "rolling arc", "static-contact wave", ...
};

// Over the frames from `from_fraction` of the trial on (the fitness's measured part by default).
GaitShape gait_shape(const Recording& recording, double from_fraction = 0.5);

}  // namespace snakebot::report
