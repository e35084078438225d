#pragma once
// Population seeding (docs/GP.md "Seeding"): genomes from files fill the first slots of generation 0,
// e.g. the 10 best of earlier runs plus 190 random ones for the adaptation experiment.
#include <string>
#include <vector>

#include "core/config.h"
#include "gp/genome.h"

namespace snakebot::gp {

// Every *.xml file of `dir`, in file-name order, read and validated (gp/genome_xml.h). Throws
// snakebot::UserError for a missing or unreadable directory, a directory without *.xml files, an invalid
// genome (its file and line), a genome over gp.max_depth or gp.max_nodes, or more files than gp.population.
std::vector<Genome> load_seed_genomes(const std::string& dir, const GpParams& gp);

// Throws snakebot::UserError, naming `where` and the expression, if `g` is over gp.max_depth or gp.max_nodes.
void check_seed_limits(const Genome& g, const GpParams& gp, const std::string& where);

}  // namespace snakebot::gp
