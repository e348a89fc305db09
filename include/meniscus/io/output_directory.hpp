// SPDX-License-Identifier: MIT
// The output folder is checked before anything is computed: it must be a folder this process can write into, or,
// when missing, the nearest folder above it that exists must be (the run creates the rest when it first writes).
// A read-only file system, a missing permission, or a file where a folder should be is an InputError (exit 2)
// naming the folder and the system's reason, so a run never computes for hours towards a folder it cannot write.
// Nothing is created here.
#pragma once
#include <filesystem>

#include "meniscus/parallel/communicator.hpp"

namespace meniscus {

/// Rank 0 tests the folder (a probe file created, written and removed); every rank then throws the same
/// InputError if it failed. Collective.
void prepare_output_directory(const std::filesystem::path& dir, const Communicator& comm);

}  // namespace meniscus
