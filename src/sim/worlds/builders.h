#pragma once
// One builder per world of build_world_layout (layout.cpp); each in its own file.
#include "sim/worlds/layout.h"

namespace snakebot::sim::worlds {

WorldLayout boxes(const Config& config);
WorldLayout burial(const Config& config);
WorldLayout rugged(const Config& config);
WorldLayout pen(const Config& config);
WorldLayout tunnel(const Config& config);

}  // namespace snakebot::sim::worlds
