// SPDX-License-Identifier: MIT
// Temporary file + fsync + rename (see durable_file.hpp). POSIX calls, because std::ofstream can neither fsync nor
// say why a write failed.
#include "meniscus/io/durable_file.hpp"

#include <fcntl.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include <fmt/format.h>

#include "meniscus/core/error.hpp"

namespace meniscus {
namespace {

constexpr std::size_t buffer_bytes = 1 << 20;

std::string human_bytes(double b) {
  const char* unit[] = {"B", "KiB", "MiB", "GiB", "TiB"};
  int u = 0;
  while (b >= 1024.0 && u < 4) b /= 1024.0, ++u;
  return u == 0 ? fmt::format("{:.0f} {}", b, unit[u]) : fmt::format("{:.1f} {}", b, unit[u]);
}

}  // namespace

std::string describe_free_space(const std::filesystem::path& where) {
  struct statvfs fs {};
  std::error_code ec;
  std::filesystem::path folder = where;
  if (!std::filesystem::is_directory(folder, ec)) folder = folder.parent_path();
  if (folder.empty()) folder = ".";
  if (::statvfs(folder.c_str(), &fs) != 0) return {};
  return fmt::format("{} free on the file system of {}",
                     human_bytes(static_cast<double>(fs.f_bavail) * static_cast<double>(fs.f_frsize)), folder.string());
}

std::string describe_write_failure(int error_number, const std::filesystem::path& where) {
  std::string why = error_number != 0 ? std::strerror(error_number) : "the write failed";
  if (const std::string free = describe_free_space(where); !free.empty()) why += "; " + free;
  return why;
}

void sync_file(const std::filesystem::path& file) {
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw OutputError(fmt::format("cannot open {} to sync it: {}", file.string(), std::strerror(errno)));
  const int rc = ::fsync(fd), err = errno;
  ::close(fd);
  if (rc != 0 && err != EINVAL)  // EINVAL: a file system without fsync (some pseudo file systems)
    throw OutputError(fmt::format("cannot sync {}: {}", file.string(), describe_write_failure(err, file)));
}

void sync_folder(const std::filesystem::path& folder) {
  const int fd = ::open(folder.empty() ? "." : folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  (void)::fsync(fd);
  ::close(fd);
}

AtomicFile::AtomicFile(std::filesystem::path file) : file_(std::move(file)), tmp_(file_.string() + ".tmp") {
  fd_ = ::open(tmp_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) fail("cannot create", errno);
  buffer_.reserve(buffer_bytes);
}

AtomicFile::~AtomicFile() {
  if (fd_ < 0) return;
  ::close(fd_);
  std::error_code ignored;
  std::filesystem::remove(tmp_, ignored);
}

void AtomicFile::fail(const char* what, int error_number) {
  const std::string message =
      fmt::format("{} {}: {}", what, tmp_.string(), describe_write_failure(error_number, tmp_.parent_path()));
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  std::error_code ignored;
  std::filesystem::remove(tmp_, ignored);
  throw OutputError(message + fmt::format(" ({} is unchanged)", file_.string()));
}

void AtomicFile::flush_buffer() {
  std::size_t done = 0;
  while (done < buffer_.size()) {
    const ssize_t n = ::write(fd_, buffer_.data() + done, buffer_.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) fail("cannot write", n < 0 ? errno : ENOSPC);
    done += static_cast<std::size_t>(n);
  }
  buffer_.clear();
}

void AtomicFile::write(const void* data, std::size_t bytes) {
  if (fd_ < 0) throw OutputError(fmt::format("{}: write after commit", tmp_.string()));
  const char* p = static_cast<const char*>(data);
  while (bytes > 0) {
    const std::size_t n = std::min(bytes, buffer_bytes - buffer_.size());
    buffer_.insert(buffer_.end(), p, p + n);
    p += n, bytes -= n;
    if (buffer_.size() == buffer_bytes) flush_buffer();
  }
}

void AtomicFile::commit() {
  flush_buffer();
  if (::fsync(fd_) != 0 && errno != EINVAL) fail("cannot sync", errno);
  if (::close(fd_) != 0) {
    fd_ = -1;
    fail("cannot close", errno);
  }
  fd_ = -1;
  std::error_code ec;
  std::filesystem::rename(tmp_, file_, ec);
  if (ec) {
    std::filesystem::remove(tmp_, ec);
    throw OutputError(fmt::format("cannot rename {} to {}: {}", tmp_.string(), file_.string(), ec.message()));
  }
  sync_folder(file_.parent_path());
}

std::string agree_on_output_error(const Communicator& comm, const std::string& local_error) {
  return comm.broadcast_from_lowest(!local_error.empty(), local_error);
}

void throw_output_error(const std::string& message) { throw OutputError(message); }

void write_file_atomically(const std::filesystem::path& file, std::string_view bytes) {
  AtomicFile f(file);
  f.write(bytes.data(), bytes.size());
  f.commit();
}

}  // namespace meniscus
