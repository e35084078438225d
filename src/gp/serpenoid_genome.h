#pragma once
// The compound serpenoid (sim/reference_gaits.h, Tesch et al. 2009) written as a genome of the grammar:
//   GenH = amp_h sin(omega_t time + omega_s segment_ID),  GenV = amp_v sin(omega_t time + omega_s segment_ID + phase)
// It is the human design the GP is measured against (experiment serpenoid) and, opt-in, a family of
// untuned starting points for the GP (gp.init_serpenoids, docs/GP.md "Beyond Table 1"), so both are
// built here, below the experiments.
#include <string>
#include <vector>

#include "gp/genome.h"
#include "gp/rng.h"
#include "sim/reference_gaits.h"

namespace snakebot::gp {

// The range of one serpenoid parameter, in the order of sim::SerpenoidParams.
struct SerpenoidRange {
  const char* name;
  double lo, hi;
};

// The box a roboticist would search (the serpenoid optimizer's): every bound one of the model's.
// Amplitudes up to the joint stop `stop_deg` (a larger one is clipped by the stops, so it is no new
// gait) and within the schema's constants (<= 2); omega_t in [0.05, pi/2] rad/step (a period of 4 control
// steps; the servo's 10 rad/s cap flattens faster waves); omega_s in [0.2, pi] rad/joint (beyond it a
// wave aliases to the mirrored one of 2 pi - omega_s); phase in [0, pi] (the other half mirrors the
// direction of travel).
std::vector<SerpenoidRange> serpenoid_box(double stop_deg);

// One gait drawn uniformly in `box` (five draws from `rng`, in the order of sim::SerpenoidParams).
sim::SerpenoidParams random_serpenoid(Rng& rng, const std::vector<SerpenoidRange>& box);

// The genome of one serpenoid gait, as XML and parsed (schema-checked). The genome holds exactly these
// parameters where they fit the schema's constants ([0, 2]); the phase is written as a multiple of Pi,
// a frequency above 2 likewise.
std::string serpenoid_genome_xml(const sim::SerpenoidParams& p);
Genome serpenoid_genome(const sim::SerpenoidParams& p);

}  // namespace snakebot::gp
