#pragma once
// Which joints are damaged (seed Section 3.3: "the damaged segments are evenly distributed along the
// body"; a damaged joint loses both its actuators). The spec is the config string damage.spec:
//   ""          no damage
//   "k:N"       N joints spread evenly: joint ((i+1)(J+1) / (N+1), rounded half up) - 1 for i = 0..N-1,
//               where J is the number of joints, i.e. N points at equal spacing strictly inside the body
//               with equal gaps at both ends (J = 14: k:1 -> 7, k:2 -> 4 9, k:4 -> 2 5 8 11,
//               k:8 -> 1 2 4 6 7 9 11 12); symmetric about the middle except for the tie at k:1
//   "3,7,11"    explicit joint indices, 0 .. J-1, each at most once (joint j links segments j and j+1)
#include <string>
#include <vector>

namespace snakebot {

// The damaged joints in increasing order. Throws UserError (a message without the source, which the
// caller adds) for a spec that is malformed or names joints the body does not have.
std::vector<int> damaged_joints(const std::string& spec, int joints);

}  // namespace snakebot
