// SPDX-License-Identifier: MIT
// Files that are either wholly old or wholly new, whatever moment a run is killed at.
//
// The pattern is the classic one: write FILE.tmp, fsync it, rename it over FILE (atomic on POSIX), fsync the
// folder. A reader, a restart or a run killed with SIGKILL at any instruction therefore sees the previous FILE or
// the complete new one, never a mix; after a power cut the fsyncs give the same on the file systems that honour
// them. A failure (disk full, quota, I/O error) throws OutputError naming the file and the system's reason, and
// leaves FILE as it was (the temporary is removed).
#pragma once
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "meniscus/parallel/communicator.hpp"

namespace meniscus {

/// Writes `bytes` to `file` through FILE.tmp + fsync + rename + folder fsync. Throws OutputError.
void write_file_atomically(const std::filesystem::path& file, std::string_view bytes);

/// Flushes an existing file's data to the storage (fsync). Throws OutputError.
void sync_file(const std::filesystem::path& file);
/// Flushes a folder's entries (after a rename into it). Errors are ignored: some file systems refuse it.
void sync_folder(const std::filesystem::path& folder);

/// "No space left on device; 0 B free on the file system of DIR": errno's text and the free space, for messages.
std::string describe_write_failure(int error_number, const std::filesystem::path& where);
/// "0 B free on the file system of DIR" (empty if it cannot be told).
std::string describe_free_space(const std::filesystem::path& where);

/// Runs `write` (files that rank 0 writes alone) on rank 0; every rank then throws the OutputError it raised, so
/// that no rank goes on to a collective call that rank 0 will never make. Collective.
template <class Write>
void write_on_root(const Communicator& comm, Write&& write);

/// A file written in pieces through its temporary: write() appends (buffered), commit() flushes, fsyncs and renames
/// it into place. Destroyed without commit() (an exception on the way), the temporary is removed and FILE stays as
/// it was. Throws OutputError.
class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path file);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  void write(const void* data, std::size_t bytes);
  void commit();
  const std::filesystem::path& temporary() const { return tmp_; }

 private:
  void flush_buffer();
  [[noreturn]] void fail(const char* what, int error_number);

  std::filesystem::path file_, tmp_;
  int fd_ = -1;
  std::vector<char> buffer_;
};

/// The first rank's error, on every rank ("" if none). Collective.
std::string agree_on_output_error(const Communicator& comm, const std::string& local_error);
[[noreturn]] void throw_output_error(const std::string& message);

template <class Write>
void write_on_root(const Communicator& comm, Write&& write) {
  std::string error;
  if (comm.is_root()) {
    try {
      write();
    } catch (const std::exception& e) {
      error = e.what();
    }
  }
  if (const std::string message = agree_on_output_error(comm, error); !message.empty()) throw_output_error(message);
}

}  // namespace meniscus
