// SPDX-License-Identifier: MIT
#include "meniscus/io/output_directory.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

#include <fmt/format.h>

#include "meniscus/core/error.hpp"

namespace meniscus {
namespace {

/// Empty when a file can be created in `folder` (an existing folder), else why not. Permission bits say nothing
/// to root or on a read-only mount: it tries, with a probe file it removes.
std::string try_write(const std::filesystem::path& folder) {
  const std::filesystem::path probe = folder / fmt::format(".meniscus-write-test-{}", ::getpid());
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) return std::strerror(errno);
  const bool wrote = ::write(fd, "x", 1) == 1;
  const int err = errno;
  ::close(fd);
  ::unlink(probe.c_str());
  return wrote ? std::string() : std::strerror(err);
}

/// Empty when `dir` is, or can be created as, a writable folder; else why not. Creates nothing: a run refused
/// later for bad input (a wrong checkpoint) must not leave a folder behind.
std::string check(const std::filesystem::path& dir) {
  std::error_code ec;
  const std::filesystem::path full = std::filesystem::absolute(dir, ec);
  if (ec) return fmt::format("output folder {}: {}", dir.string(), ec.message());
  // The nearest part of the path that exists must be a folder we can write into; the rest is created later.
  std::filesystem::path existing = full;
  while (!std::filesystem::exists(existing, ec) && existing.has_parent_path() && existing != existing.parent_path())
    existing = existing.parent_path();
  if (!std::filesystem::is_directory(existing, ec))
    return existing == full ? fmt::format("output folder {}: a file of that name is in the way", dir.string())
                            : fmt::format("cannot create the output folder {}: {} is a file, not a folder",
                                          dir.string(), existing.string());
  if (const std::string why = try_write(existing); !why.empty())
    return existing == full ? fmt::format("the output folder {} is not writable: {}", dir.string(), why)
                            : fmt::format("cannot create the output folder {}: {} is not writable: {}", dir.string(),
                                          existing.string(), why);
  return {};
}

}  // namespace

void prepare_output_directory(const std::filesystem::path& dir, const Communicator& comm) {
  const std::string problem = comm.is_root() ? check(dir) : std::string();
  const std::string message = comm.broadcast_from_lowest(!problem.empty(), problem);
  if (!message.empty()) throw InputError(message);
}

}  // namespace meniscus
