#pragma once
// One builder per world of build_world_layout (layout.cpp); each in its own file.
#include "sim/worlds/layout.h"

namespace snakebot::sim::worlds {

WorldLayout boxes(const WorldParams& w, const BodyParams& snake);
WorldLayout burial(const WorldParams& w, const BodyParams& snake);
WorldLayout rugged(const WorldParams& w, const BodyParams& snake);
WorldLayout pen(const WorldParams& w, const BodyParams& snake);
WorldLayout tunnel(const WorldParams& w, const BodyParams& snake);

}  // namespace snakebot::sim::worlds
