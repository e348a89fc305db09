// SPDX-License-Identifier: MIT
// write_file_atomically / AtomicFile: a new file appears whole, an old one is replaced whole, an AtomicFile given up
// before commit leaves the old file and no temporary, and a file that cannot be created is an OutputError naming it.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "meniscus/core/error.hpp"
#include "meniscus/io/durable_file.hpp"
#include "meniscus/parallel/communicator.hpp"

namespace {

namespace fs = std::filesystem;
using namespace meniscus;

fs::path scratch(const std::string& name) {
  // One folder per rank: test_io also runs on two ranks at once.
  const fs::path dir = fs::path(MENISCUS_BINARY_DIR) / "test_output" / "durable" /
                       (name + "_rank" + std::to_string(Communicator::world().rank()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string read(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(DurableFile, WritesAndReplacesWhole) {
  const fs::path f = scratch("replace") / "a.txt";
  write_file_atomically(f, "first");
  EXPECT_EQ(read(f), "first");
  const std::string big(3 << 20, 'x');  // more than the 1 MiB buffer: several writes
  write_file_atomically(f, big);
  EXPECT_EQ(read(f), big);
  EXPECT_FALSE(fs::exists(f.string() + ".tmp"));
}

TEST(DurableFile, UncommittedLeavesTheOldFile) {
  const fs::path f = scratch("uncommitted") / "b.bin";
  write_file_atomically(f, "old");
  {
    AtomicFile a(f);
    a.write("new and longer", 14);
    EXPECT_TRUE(fs::exists(a.temporary()));
  }  // destroyed without commit, as when an exception passes
  EXPECT_EQ(read(f), "old");
  EXPECT_FALSE(fs::exists(f.string() + ".tmp"));
}

TEST(DurableFile, FailureNamesTheFile) {
  const fs::path f = scratch("missing") / "no_such_folder" / "c.txt";
  try {
    write_file_atomically(f, "x");
    FAIL() << "no exception";
  } catch (const OutputError& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_folder/c.txt.tmp"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("No such file or directory"), std::string::npos) << e.what();
  }
}

}  // namespace
