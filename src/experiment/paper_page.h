#pragma once
// DIR/paper.html of `snakebot experiment paper` (docs/EXPERIMENTS.md): one self-contained page that sets
// the seed's Section 3 beside the results in DIR, section by section as the paper (3.1 sidewinding,
// forward, tunnel, head; 3.2 robustness; 3.3 adaptation; and the human design), each with the verdicts of
// experiment/verdicts.h, the section's figures beside the seed's (its summary.json), its convergence or
// recovery plot and the seed's gait figures of its best gait, with a link to that gait's 3D replay.
// Sections not run yet say so. Built only from the files in DIR (and one recorded trial per best gait).
#include <string>

namespace snakebot::experiment {

std::string paper_page_html(const std::string& dir);
// paper_page_html, written atomically to DIR/paper.html.
void write_paper_page(const std::string& dir);

}  // namespace snakebot::experiment
