// One trial of seed Fig. 2 (180 control steps, default sub-steps) with the shipped sidewinding genome,
// and the same trial with the controller replaced by a table of constants: the difference is the cost of
// the genome interpreter; the "ode_share" counter is the part of the wall time in ODE collide + step.
#include <benchmark/benchmark.h>

#include <chrono>
#include <memory>
#include <vector>

#include "core/config.h"
#include "gp/genome_controller.h"
#include "gp/genome_xml.h"
#include "sim/physics_time.h"
#include "sim/reference_gaits.h"
#include "sim/trial.h"

namespace {

using namespace snakebot;

template <class MakeController>
void run(benchmark::State& state, MakeController make, const Config& config = load_config()) {
  double wall = 0;
  long long ode = 0;
  for (auto _ : state) {
    auto controller = make();
    long long ode0 = sim::physics_time_ns();
    auto t0 = std::chrono::steady_clock::now();
    auto r = sim::run_trial(config, *controller);
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ode += sim::physics_time_ns() - ode0;
    benchmark::DoNotOptimize(r.distance);
  }
  state.counters["ode_share"] = ode * 1e-9 / wall;
  state.counters["trials_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_TrialShippedGenome(benchmark::State& state) {
  gp::Genome g = gp::read_genome_file(std::string(SNAKEBOT_SOURCE_DIR) + "/genomes/sidewinding.xml");
  run(state, [&] { return std::make_unique<gp::GenomeController>(g); });
}

// The genome's own desired angles, computed once and replayed from a table: the very same trial
// (bit-identical motion) with no expression evaluated.
class TableController : public sim::Controller {
 public:
  TableController(sim::Controller& source, int steps, int joints) : joints_(joints) {
    std::vector<double> h(joints), v(joints);
    for (int t = 0; t < steps; ++t) {
      source.desired_angles(t, h, v);
      h_.insert(h_.end(), h.begin(), h.end());
      v_.insert(v_.end(), v.begin(), v.end());
    }
  }
  void desired_angles(int t, std::span<double> h, std::span<double> v) override {
    std::copy_n(h_.begin() + t * joints_, joints_, h.begin());
    std::copy_n(v_.begin() + t * joints_, joints_, v.begin());
  }

 private:
  int joints_;
  std::vector<double> h_, v_;
};

void BM_TrialConstantController(benchmark::State& state) {
  Config config = load_config();
  gp::Genome g = gp::read_genome_file(std::string(SNAKEBOT_SOURCE_DIR) + "/genomes/sidewinding.xml");
  gp::GenomeController source(g);
  TableController table(source, config.trial.steps, config.body.segments - 1);
  run(state, [&] { return std::make_unique<TableController>(table); });
}

// The shipped sidewinding genome's trial in each engine at its step (docs/MODEL.md "MuJoCo", speed):
// ODE at the default 10 ms; MuJoCo at mujoco.inner_steps MuJoCo steps per 10 ms sub-step. "ode_share" is
// then the share inside the MuJoCo step.
// One trial of the shipped serpenoid in each engine, at the given settings (docs/PERFORMANCE.md, issue 15:
// each engine at its own step). The MuJoCo step is the 10 ms sub-step / mujoco.inner_steps.
void BM_TrialEngine(benchmark::State& state, std::vector<std::string> sets) {
  gp::Genome g = gp::read_genome_file(std::string(SNAKEBOT_SOURCE_DIR) + "/genomes/sidewinding.xml");
  run(
      state, [&] { return std::make_unique<gp::GenomeController>(g); }, load_config({}, sets));
}
const std::vector<std::string> kMujoco = {"physics.engine=\"mujoco\""};
std::vector<std::string> mujoco(std::vector<std::string> sets) {
  sets.insert(sets.begin(), kMujoco.begin(), kMujoco.end());
  return sets;
}
BENCHMARK_CAPTURE(BM_TrialEngine, ode, std::vector<std::string>{})->Unit(benchmark::kMillisecond)->MinTime(3.0);
BENCHMARK_CAPTURE(BM_TrialEngine, mujoco_2ms, mujoco({}))->Unit(benchmark::kMillisecond)->MinTime(3.0);
BENCHMARK_CAPTURE(BM_TrialEngine, mujoco_1ms, mujoco({"mujoco.inner_steps=10"}))
    ->Unit(benchmark::kMillisecond)
    ->MinTime(3.0);
BENCHMARK_CAPTURE(BM_TrialEngine, mujoco_explicit_2ms, mujoco({"mujoco.servo=\"explicit\""}))
    ->Unit(benchmark::kMillisecond)
    ->MinTime(3.0);
BENCHMARK_CAPTURE(BM_TrialEngine, mujoco_5ms_pgs,
                  mujoco({"mujoco.inner_steps=2", "mujoco.contact_timeconst=0.01", "mujoco.limit_timeconst=0.01",
                          "mujoco.servo_timeconst=0.01", "mujoco.solver=\"pgs\"", "mujoco.iterations=10"}))
    ->Unit(benchmark::kMillisecond)
    ->MinTime(3.0);

BENCHMARK(BM_TrialShippedGenome)->Unit(benchmark::kMillisecond)->MinTime(3.0);
BENCHMARK(BM_TrialConstantController)->Unit(benchmark::kMillisecond)->MinTime(3.0);

}  // namespace
