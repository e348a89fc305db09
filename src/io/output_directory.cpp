// SPDX-License-Identifier: MIT
// The up-front check of an output folder (see output_directory.hpp). access(2) asks the kernel whether this
// process may create entries in a folder, read-only mounts included, without creating one.
#include "meniscus/io/output_directory.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <system_error>

#include "meniscus/core/error.hpp"

namespace meniscus {

void check_output_directory(const std::filesystem::path& dir, std::string_view option) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path target = fs::absolute(dir, ec).lexically_normal();
  // The folder itself if it exists, else its nearest existing ancestor, which will hold the new folders.
  fs::path existing = target;
  while (!fs::exists(existing, ec) && existing.has_parent_path() && existing != existing.parent_path())
    existing = existing.parent_path();
  if (!fs::is_directory(existing, ec)) {
    if (existing == target)
      throw InputError(fmt::format("{}: {} exists and is not a directory", option, dir.string()));
    throw InputError(fmt::format("{}: cannot create {}: {} is not a directory", option, dir.string(), existing.string()));
  }
  if (::access(existing.c_str(), W_OK | X_OK) != 0) {
    const char* why = std::strerror(errno);
    if (existing == target) throw InputError(fmt::format("{}: cannot write into {} ({})", option, dir.string(), why));
    throw InputError(fmt::format("{}: cannot create {}: {} is not writable ({})", option, dir.string(),
                                 existing.string(), why));
  }
}

}  // namespace meniscus
