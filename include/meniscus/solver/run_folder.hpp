// SPDX-License-Identifier: MIT
// The output folder of a run beyond results.h5: the resolved deck, the run's identity, and the bookkeeping that
// lets a run be stopped, restarted and continued in the same folder.
//
//   DIR/deck.resolved.toml  the deck as the run used it: every default and generated table, the contacts (with a
//                           mold moved by `adjust`), mesh.file relative to DIR. `meniscus run DIR/deck.resolved.toml`
//                           repeats the run bit for bit.
//   DIR/summary.json        written with status "running" when the run starts and again at its end; its run_id
//                           is also in every checkpoint the run writes, so that a checkpoint left over from an
//                           earlier run in a reused folder is recognised at restart.
#pragma once
#include <filesystem>
#include <string>

#include "meniscus/input/deck.hpp"

namespace meniscus {

/// A new run identity: 16 hexadecimal digits, different for every run.
std::string new_run_id();

/// The "run_id" of DIR/summary.json, or "" if the file or the key is absent.
std::string summary_run_id(const std::filesystem::path& dir);

/// Writes DIR/deck.resolved.toml (describe_deck with mesh.file relative to DIR).
void write_resolved_deck(const Deck& deck, const std::filesystem::path& dir);

/// Writes DIR/summary.json = { "status": "running", "run_id": … } (a run that dies leaves this behind).
void write_running_summary(const std::filesystem::path& dir, const std::string& run_id);

/// Refuses (InputError) a restart from DIR/checkpoint.bin, written by run `checkpoint_run` at `checkpoint_time`,
/// that cannot go on: a stale checkpoint (DIR/summary.json names a later run, which wrote none), a time.end or a
/// --stop-time (`stop_time` > 0) not after the checkpoint time.
void check_restart(const std::filesystem::path& dir, const std::string& checkpoint_run, double checkpoint_time,
                   const Deck& deck, double stop_time);

/// The probe files of a run that continues at output index `first_index`: every DIR/probes/<name>_NNNNNN.csv
/// with NNNNNN ≥ first_index is removed, and times.csv and the shell-front series keep only their rows before it
/// (times ≤ `time`). first_index = 0 clears every probe file of an earlier run in a reused folder.
void trim_probe_files(const std::filesystem::path& dir, int first_index, double time);

}  // namespace meniscus
