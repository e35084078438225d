#include "step_environment.h"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "core/error.h"
#include "sim/controller.h"
#include "sim/joint_stops.h"
#include "sim/scene.h"
#include "tasks/evaluate.h"

namespace snakebot::python {
namespace {

// The episode's commands again, for the trials that judge it after its end (on flat ground, at finer
// physics): control step t commands what step t of the episode was commanded.
class RecordedActions : public sim::Controller {
 public:
  explicit RecordedActions(const std::vector<std::vector<double>>& actions) : actions_(actions) {}
  void desired_angles(int t, std::span<double> h, std::span<double> v) override {
    // Only a trial that ran every step is judged again, so every step the replay asks for was recorded.
    const std::vector<double>& a = actions_.at(static_cast<std::size_t>(t));
    std::copy(a.begin(), a.begin() + static_cast<std::ptrdiff_t>(h.size()), h.begin());
    std::copy(a.begin() + static_cast<std::ptrdiff_t>(h.size()), a.end(), v.begin());
  }

 private:
  const std::vector<std::vector<double>>& actions_;
};

}  // namespace

class StepEnvironment::Watcher : public sim::FrameSink {
 public:
  explicit Watcher(tasks::Task& task) : task_(task) {}
  void obstacles(const std::vector<sim::Obstacle>& all) override { task_.obstacles(all); }
  void frame(const sim::Frame& f) override {
    task_.frame(f);
    last = f;
  }
  sim::Frame last;

 private:
  tasks::Task& task_;
};

StepEnvironment::StepEnvironment(const Config& config) : config_(config) {}
StepEnvironment::~StepEnvironment() = default;

double StepEnvironment::stop_radians() const { return sim::stop_radians(config_.actuator); }

std::vector<double> StepEnvironment::reset() {
  trial_.reset();  // before the watcher it reports to
  task_ = tasks::make_task(config_);
  watcher_ = std::make_unique<Watcher>(*task_);
  watcher_->last = sim::Frame{};
  trial_ = std::make_unique<sim::TrialStepper>(config_, watcher_.get(), tasks::first_trial_options(config_));
  actions_.clear();
  previous_fitness_ = 0;
  over_ = false;
  previous_h_ = watcher_->last.angle_h;
  previous_v_ = watcher_->last.angle_v;
  return observe();
}

std::vector<double> StepEnvironment::observe() const {
  const int J = joints(), S = segments();
  std::vector<double> obs(observation_size(), 0.0);
  const sim::Frame& f = watcher_->last;
  const sim::Scene* scene = trial_->scene();
  if (!scene || f.angle_h.empty()) return obs;  // the world could not be built: nothing to observe
  const double dt = config_.trial.control_dt();
  for (int j = 0; j < J; ++j) {
    obs[j] = f.angle_h[j];
    obs[J + j] = f.angle_v[j];
    obs[2 * J + j] = (f.angle_h[j] - previous_h_[j]) / dt;
    obs[3 * J + j] = (f.angle_v[j] - previous_v_[j]) / dt;
  }
  for (int k = 0; k < 3; ++k) obs[4 * J + k] = f.com[k];
  for (int i = 0; i < S; ++i) {
    const sim::Vec3 v = scene->linear_velocity(i);
    for (int k = 0; k < 3; ++k) obs[4 * J + 3 + k] += v[k] / S;
    obs[4 * J + 6 + i] = f.ground_contact[i] ? 1.0 : 0.0;
  }
  return obs;
}

double StepEnvironment::fitness_so_far() const {
  const sim::TrialResult so_far = trial_->result();
  if (!so_far.valid || !task_->measuring()) return 0;
  return task_->score(so_far).fitness;
}

StepOutcome StepEnvironment::step(std::span<const double> action) {
  if (!trial_) throw std::logic_error("step: call reset() first");
  if (over_) throw std::logic_error("step: the episode is over; call reset()");
  if (action.size() != static_cast<std::size_t>(action_size()))
    throw UserError(fmt::format("action: expected {} desired joint angles, got {}", action_size(), action.size()));
  const int J = joints();
  for (int k = 0; k < action_size(); ++k)
    if (!std::isfinite(action[k]))
      throw UserError(fmt::format("action[{}] (angle_{} of joint {}): not a finite number ({})", k, k < J ? 'h' : 'v',
                                  k % J, action[k]));

  StepOutcome out;
  if (!trial_->done()) {  // done already only when the world could not be built
    previous_h_ = watcher_->last.angle_h;
    previous_v_ = watcher_->last.angle_v;
    actions_.emplace_back(action.begin(), action.end());
    trial_->step(action.first(J), action.subspan(J));
  }
  if (trial_->done()) {
    RecordedActions replay(actions_);
    out.score = tasks::score_first_trial(config_, replay, *task_, trial_->result());
    out.terminated = !out.score.trial.valid;
    out.truncated = !out.terminated;
    out.reward = out.score.fitness - previous_fitness_;
    over_ = true;
  } else {
    const double fitness = fitness_so_far();
    out.reward = fitness - previous_fitness_;
    previous_fitness_ = fitness;
    out.score = {trial_->result(), fitness, {}};
  }
  out.observation = observe();
  return out;
}

}  // namespace snakebot::python
