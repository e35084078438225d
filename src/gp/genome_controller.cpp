#include "gp/genome_controller.h"

#include <cmath>
#include <stdexcept>

namespace snakebot::gp {

GenomeController::GenomeController(const Genome& genome, TerminalBinding binding) : genome_(genome), binding_(binding) {
  if (!well_formed(genome_.h, Gene::H) || !well_formed(genome_.v, Gene::V)) {
    throw std::invalid_argument("GenomeController: genome is not well formed: " + canonical(genome_));
  }
}

double GenomeController::finite_or_zero(double x) {
  if (std::isfinite(x)) return x;
  ++nonfinite_count_;
  return 0.0;
}

void GenomeController::desired_angles(int t, std::span<double> h, std::span<double> v) {
  if (h.size() != v.size()) throw std::invalid_argument("GenomeController: h and v differ in size");
  // By default the step index itself, as Fig. 2 passes it (not seconds), and the joint index.
  const double time = t * binding_.time_per_step;
  for (std::size_t j = 0; j < h.size(); ++j) {
    const double segment = static_cast<double>(j) + binding_.segment_id_offset;
    // ADF is GenH's raw value, before the non-finite guard: the seed equates ADF with GenH itself.
    const double raw_h = evaluate_expression(genome_.h, time, segment);
    h[j] = finite_or_zero(raw_h);
    v[j] = finite_or_zero(evaluate_expression(genome_.v, time, segment, raw_h));
  }
}

}  // namespace snakebot::gp
