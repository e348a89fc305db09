// SPDX-License-Identifier: MIT
// Shared by the fuzz harnesses (libFuzzer entry points; replay_main.cpp feeds files to the same functions in a build
// without libFuzzer). A harness accepts InputError as the answer to bad input and aborts on anything else that
// escapes, or on a broken invariant, so that libFuzzer (or the replay) reports it with the input that caused it.
#pragma once
#include <mpi.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <algorithm>
#include <string_view>

#include <unistd.h>

namespace meniscus::fuzz {

/// The repository root (compiled in), for the meshes and decks the inputs refer to.
inline std::filesystem::path source_dir() { return MENISCUS_SOURCE_DIR; }

/// MPI once per process (the solver's objects take a communicator); finalized at exit.
inline void init_mpi() {
  int initialized = 0;
  MPI_Initialized(&initialized);
  if (initialized) return;
  MPI_Init(nullptr, nullptr);
  std::atexit([] {
    int finalized = 0;
    MPI_Finalized(&finalized);
    if (!finalized) MPI_Finalize();
  });
}

/// A broken invariant: say which and abort (libFuzzer saves the input as a crash).
[[noreturn]] inline void broken(std::string_view what) {
  std::fprintf(stderr, "fuzz invariant broken: %.*s\n", static_cast<int>(what.size()), what.data());
  std::abort();
}

/// The first line where two texts differ, both ways, cut to 300 characters (for a readable report).
inline std::string first_difference(std::string_view a, std::string_view b) {
  std::size_t line = 1, start = 0;
  for (std::size_t i = 0; i < a.size() && i < b.size() && a[i] == b[i]; ++i)
    if (a[i] == '\n') ++line, start = i + 1;
  const auto cut = [&](std::string_view s) {
    const std::string_view rest = s.substr(std::min(start, s.size()));
    return std::string(rest.substr(0, std::min<std::size_t>({rest.find('\n'), 300, rest.size()})));
  };
  return "line " + std::to_string(line) + ":\n  " + cut(a) + "\n  " + cut(b);
}

/// A scratch file of this process in /dev/shm (or the temp folder) for harnesses whose code under test reads files.
inline std::filesystem::path scratch_file(const std::string& name) {
  std::filesystem::path dir = std::filesystem::exists("/dev/shm") ? std::filesystem::path("/dev/shm")
                                                                   : std::filesystem::temp_directory_path();
  dir /= "meniscus-fuzz-" + std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  return dir / name;
}

}  // namespace meniscus::fuzz
