// SPDX-License-Identifier: MIT
// Which deck values differ between the run that wrote a checkpoint and the run that restarts from it.
//
// Both sides are deck echoes (describe_deck: every key resolved, defaults included), flattened to key paths
// (`material.steel.density`, `block[0].integration`, `thermal_bc[1].h.value`). A restart continues the same
// physical problem, so every key must agree except the run-control ones a continuation may change: time.end,
// time.checkpoint_every, time.progress_interval, time.energy_ratio_warning, output.* and parallel.* (they steer
// when the run stops and what it writes, not the state it evolves); mesh.* is compared through the mesh itself
// (mesh_fingerprint.hpp), since the same mesh can be named by another path.
#pragma once
#include <string>
#include <string_view>
#include <vector>

namespace meniscus {

/// "key: <then> → <now>" for every differing key a restart may not change, in key order ("(absent)" for a key
/// only one side has). Empty when the decks describe the same problem. Text that is not TOML yields one entry
/// saying so.
std::vector<std::string> restart_deck_differences(std::string_view then_echo, std::string_view now_echo);

}  // namespace meniscus
