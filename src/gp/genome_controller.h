#pragma once
// The controller of seed Fig. 2 lines 18-20: at control step t, joint j's desired angles are
// GenH(time = t, segment_ID = j) and GenV(t, j, ADF = that GenH value). See docs/GENOME.md.
#include <cstdint>
#include <span>

#include "gp/genome.h"
#include "sim/controller.h"

namespace snakebot::gp {

// How the genome's terminals are bound at control step t and joint j (config section [genome],
// docs/GENOME.md): time = t · time_per_step (1: the step counter, as Fig. 2 passes it), segment_ID =
// j + segment_id_offset (0: the joint index, ours; 1: the index of the segment the joint turns, Fig. 1).
struct TerminalBinding {
  double segment_id_offset = 0;
  double time_per_step = 1;
};

class GenomeController : public sim::Controller {
 public:
  // The genome must be well formed (as read_genome_file and the GP operators guarantee);
  // throws std::invalid_argument otherwise.
  explicit GenomeController(const Genome& genome, TerminalBinding binding = {});

  // Fills h and v (same size: one entry per joint). A non-finite value (inf, NaN from a runaway
  // expression) becomes 0, the neutral angle; clamping to the joint stops is the trial's job.
  void desired_angles(int t, std::span<double> h, std::span<double> v) override;

  // How many outputs were non-finite and replaced by 0 so far (a trial may report it).
  std::int64_t nonfinite_count() const { return nonfinite_count_; }

 private:
  double finite_or_zero(double x);

  Genome genome_;
  TerminalBinding binding_;
  std::int64_t nonfinite_count_ = 0;
};

}  // namespace snakebot::gp
