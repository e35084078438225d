#pragma once
// head (seed Section 3.1, Fig. 7): a standstill posture that holds the head as high as it can while the
// body stays in place. The head is the last segment (segments - 1, the +Y end at rest; genomes tell the
// ends apart by segment_ID). Its elevation is the height of its centre above its resting height R (= the
// height of its underside above the ground), averaged over the frames of the final fitness.head_window of
// the trial (20 %: a posture held, not a head thrown up at the end); the drift is the horizontal
// displacement of the centre of mass over the whole trial:
//   fitness = max(0, 100 * (elevation - head_drift_weight * drift) / (head_target_diameters * diameter))
// so 100 = the seed's ~3 diameters, held in place. Figures in extra:
//   head_elevation_diameters, head_elevation_pct_length (of the body length), head_drift (units).
#include <vector>

#include "tasks/task.h"

namespace snakebot::tasks {

class HeadElevation : public Task {
 public:
  explicit HeadElevation(const Config& config);
  void watch(const sim::Frame& f) override;
  gp::Score score(const sim::TrialResult& trial) const override;

 private:
  int first_step_;  // the first frame of the averaging window
  double radius_, body_length_, target_, drift_weight_;
  double sum_ = 0;
  int count_ = 0;
};

}  // namespace snakebot::tasks
