#include "gp/serpenoid_genome.h"

#include <fmt/format.h>

#include <algorithm>
#include <numbers>
#include <stdexcept>

#include "gp/genome_xml.h"

namespace snakebot::gp {
namespace {

// A frequency as a genome term: the constant itself, or, beyond the schema's constants (within [0, 2]), a
// multiple of Pi. {} prints a double in its shortest round-trip form, so a constant is exactly the value.
std::string frequency_xml(double omega) {
  if (omega <= 2.0) return fmt::format("<const value=\"{}\"/>", omega);
  return fmt::format("<mul><const value=\"{}\"/><Pi/></mul>", omega / std::numbers::pi);
}

}  // namespace

std::vector<SerpenoidRange> serpenoid_box(double stop_deg) {
  const double stop = std::min(2.0, stop_deg * std::numbers::pi / 180);
  return {{"amp_h", 0, stop},
          {"amp_v", 0, stop},
          {"omega_t", 0.05, std::numbers::pi / 2},
          {"omega_s", 0.2, std::numbers::pi},
          {"phase", 0, std::numbers::pi}};
}

sim::SerpenoidParams random_serpenoid(Rng& rng, const std::vector<SerpenoidRange>& box) {
  if (box.size() != 5) throw std::invalid_argument("random_serpenoid: a box of the five serpenoid parameters");
  sim::SerpenoidParams p;
  p.amp_h = rng.uniform(box[0].lo, box[0].hi);
  p.amp_v = rng.uniform(box[1].lo, box[1].hi);
  p.omega_t = rng.uniform(box[2].lo, box[2].hi);
  p.omega_s = rng.uniform(box[3].lo, box[3].hi);
  p.phase = rng.uniform(box[4].lo, box[4].hi);
  return p;
}

std::string serpenoid_genome_xml(const sim::SerpenoidParams& p) {
  const std::string wave = fmt::format("<add><mul>{}<time/></mul><mul>{}<segment_ID/></mul></add>",
                                       frequency_xml(p.omega_t), frequency_xml(p.omega_s));
  return fmt::format(
      "<genome>\n  <GenH><mul><const value=\"{}\"/><sin>{}</sin></mul></GenH>\n"
      "  <GenV><mul><const value=\"{}\"/><sin><add>{}<mul><const value=\"{}\"/><Pi/></mul></add></sin></mul></GenV>\n"
      "</genome>\n",
      p.amp_h, wave, p.amp_v, wave, p.phase / std::numbers::pi);
}

Genome serpenoid_genome(const sim::SerpenoidParams& p) {
  return parse_genome_xml(serpenoid_genome_xml(p), "serpenoid");
}

}  // namespace snakebot::gp
