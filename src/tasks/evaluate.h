#pragma once
// The fitness evaluation of seed Fig. 2: scored_trial runs the trial in the config's world with its damage
// (sim::Scene) and scores it by the config's task (tasks::make_task, docs/TASKS.md). The engine's
// gp::Engine::evaluate_population scores a whole population through it (genome_evaluator).
//
// Launch in obstacle worlds: with validity.launch_world = "flat", a trial in boxes, burial, rugged or pen
// is run without the launch rule, and the gait is judged by it in a trial of its own on flat ground (same
// body, damage and physics); a launch there makes the trial invalid with the flag "flat:launch". An
// obstacle that lifts the body or lets it fall is the world's doing, not the gait's (docs/MODEL.md
// "Validity").
//
// Launch of a damaged body: with validity.launch_damage = "controller" and limp damaged joints, the trial
// runs without the launch rule; if its flights or rise exceed the rule's bounds, the same controller is run
// with those joints frozen straight (damage.mode "frozen") and, if it launches not there, with them
// working (no damage): a launch in either makes the trial invalid, flag "frozen:launch" or
// "healthy:launch". A limp joint that lets the body hop is the damage's doing; a controller that bounds or
// flies does so in one of the two (docs/MODEL.md "Validity"). In an obstacle world both apply: the flat
// trial is judged so ("flat:frozen:launch").
//
// With fitness.confirm_finer = F > 0, a valid trial that scored above 0 is run again with F times the
// physics sub-steps (the confirming trial) and the score is the first trial's with
//   fitness = the lower of the two fitnesses; trial.valid = both valid, flags of an invalid confirming
//   trial added as "confirm:FLAG"; extra["fitness_first"], extra["fitness_confirm"] = the two fitnesses.
// Evolution selects the luckiest of thousands of trials, so a gait whose speed depends on the step size
// (chaotic bang-bang gaits, integrator artefacts) would otherwise win on a number the physics does not
// give it (docs/TASKS.md "Confirming trial"). The sink sees the first trial only.
//
// With fitness.min_joint_spread = S > 0, a genome whose commanded_joint_spread is below S (its joints in
// unison: one arc, rolling) scores 0 with the flag "unison" and is not simulated -- unless a sink records
// it, which then sees its trial (docs/TASKS.md "Joints in unison").
#include "core/config.h"
#include "gp/evaluator.h"
#include "gp/genome.h"
#include "gp/genome_controller.h"
#include "gp/score.h"
#include "sim/controller.h"
#include "sim/trial.h"
#include "tasks/task.h"
#include "tasks/terminal_binding.h"

namespace snakebot::tasks {

// Any controller (hand-designed gaits and postures, tests). Its desired angles must depend on (t, j) only:
// the confirming trial asks it again.
gp::Score scored_trial(const Config& config, sim::Controller& controller, sim::FrameSink* sink = nullptr,
                       sim::TrialOptions options = {});
// A genome: its controller, and the count of its non-finite outputs (in the first trial) in
// trial.nonfinite_outputs.
gp::Score scored_trial(const Config& config, const gp::Genome& genome, sim::FrameSink* sink = nullptr,
                       sim::TrialOptions options = {});

// The two halves of scored_trial(genome), for evolution's lazy confirmation (gp::Evaluator):
// the first trial, scored;
gp::Score first_trial(const Config& config, const gp::Genome& genome, sim::TrialOptions options = {});
// whether `first` still waits for its confirming trial (a valid trial scoring above 0, not yet confirmed);
bool confirmation_pending(const Config& config, const gp::Score& first);
// the result of scored_trial(genome) given the first trial's result.
gp::Score confirm(const Config& config, const gp::Genome& genome, const gp::Score& first);

// A first trial run by the caller one control step at a time (sim::TrialStepper; the Python environment,
// python/), scored as scored_trial scores one:
// the options it runs with (the launch rule judged in it, or afterwards by a trial of its own, as above);
sim::TrialOptions first_trial_options(const Config& config);
// its score, `task` (make_task(config)) having watched its frames: its launch judged with the damaged
// joints frozen or on flat ground where the config says so, then confirmed, each by running `replay`, a
// controller commanding at every step what the first trial was commanded.
gp::Score score_first_trial(const Config& config, sim::Controller& replay, const Task& task, sim::TrialResult first);

// gp::Engine's scoring of genomes by the config: scored_trial(), confirmed down to fitness.confirm_top.
gp::Evaluator genome_evaluator(const Config& config);

}  // namespace snakebot::tasks
