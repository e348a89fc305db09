// SPDX-License-Identifier: MIT
// Block row distribution (row_blocks.hpp): the blocks tile [0, N) in order with sizes that differ by at most one,
// row_block_owner agrees with them, and RowRedistribution delivers every row of a randomly permuted, randomly
// dealt id list exactly once to the right place of the right block, and none of the ghost rows (id −1) mixed
// in — for rows of several widths through one plan. ctest runs it on 3 ranks (and on 1).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <random>
#include <stdexcept>
#include <vector>

#include "meniscus/parallel/row_blocks.hpp"

namespace meniscus {
namespace {

TEST(RowBlocks, TileTheRowsInOrderAndBalanced) {
  for (std::int64_t rows : {0, 1, 2, 3, 7, 100, 1001}) {
    for (int parts : {1, 2, 3, 4, 7}) {
      std::int64_t next = 0, smallest = rows, largest = 0;
      for (int p = 0; p < parts; ++p) {
        const RowBlock b = row_block(rows, parts, p);
        EXPECT_EQ(b.first, next) << rows << " rows, part " << p << " of " << parts;
        next += b.count;
        smallest = std::min(smallest, b.count), largest = std::max(largest, b.count);
        for (std::int64_t r = b.first; r < b.first + b.count; ++r) EXPECT_EQ(row_block_owner(rows, parts, r), p);
      }
      EXPECT_EQ(next, rows);
      EXPECT_LE(largest - smallest, 1);
    }
  }
}

/// Row data from which the global id can be read back: `width` doubles per row, all distinct.
double value(std::int64_t id, int c) { return 1000.0 * static_cast<double>(id) + c + 0.25; }

TEST(RowRedistribution, RandomPermutationLandsOnceInPlace) {
  const auto comm = Communicator::world();
  const int size = comm.size(), rank = comm.rank();
  for (std::int64_t rows : {1, 2, 5, 997}) {  // fewer rows than ranks, too
    // The same seed on every rank: a random permutation of the ids, each dealt to a random rank.
    std::mt19937 rng(1234 + static_cast<unsigned>(rows));
    std::vector<std::int64_t> perm(static_cast<std::size_t>(rows));
    std::iota(perm.begin(), perm.end(), 0);
    std::shuffle(perm.begin(), perm.end(), rng);
    std::uniform_int_distribution<int> deal(0, size - 1);
    std::vector<std::int64_t> mine;
    for (std::int64_t id : perm) {
      if (deal(rng) == (rank + 1) % size) mine.push_back(-1);  // a ghost copy: not sent
      if (deal(rng) == rank) mine.push_back(id);
    }

    const RowRedistribution plan(comm, mine, rows);
    const RowBlock expected = row_block(rows, size, rank);
    EXPECT_EQ(plan.block().first, expected.first);
    EXPECT_EQ(plan.block().count, expected.count);
    EXPECT_EQ(plan.num_local_rows(), mine.size());

    for (int width : {1, 3, 6, 1}) {  // one plan, rows of several widths, reused
      std::vector<double> local;
      for (std::int64_t id : mine)
        for (int c = 0; c < width; ++c) local.push_back(id < 0 ? -1.0 : value(id, c));
      const std::vector<double> block = plan.move<double>(local, width);
      ASSERT_EQ(block.size(), static_cast<std::size_t>(expected.count * width));
      for (std::int64_t k = 0; k < expected.count; ++k)
        for (int c = 0; c < width; ++c)
          EXPECT_EQ(block[k * width + c], value(expected.first + k, c)) << "row " << expected.first + k;
    }
    // Odd row sizes in bytes go through the same plan.
    std::vector<char> bytes;
    for (std::int64_t id : mine)
      for (int b = 0; b < 5; ++b) bytes.push_back(id < 0 ? '?' : static_cast<char>((id * 7 + b) % 127));
    std::vector<char> got(static_cast<std::size_t>(expected.count) * 5, 0);
    plan.move(bytes, 5, got);
    for (std::int64_t k = 0; k < expected.count; ++k)
      for (int b = 0; b < 5; ++b) EXPECT_EQ(got[k * 5 + b], static_cast<char>(((expected.first + k) * 7 + b) % 127));
  }
}

TEST(RowRedistribution, MissingOrRepeatedRowThrowsOnEveryRank) {
  const auto comm = Communicator::world();
  const int size = comm.size(), rank = comm.rank();
  const std::int64_t rows = 10;
  std::vector<std::int64_t> mine;
  for (std::int64_t id = rank; id < rows; id += size) mine.push_back(id);
  EXPECT_NO_THROW(RowRedistribution(comm, mine, rows));

  std::vector<std::int64_t> missing = mine;
  if (rank == 0) missing.erase(missing.begin());  // row 0 is held by nobody
  EXPECT_THROW(RowRedistribution(comm, missing, rows), std::invalid_argument);

  std::vector<std::int64_t> repeated = mine;
  if (rank == size - 1) repeated.push_back(0);  // row 0 twice (on one rank, or on two)
  EXPECT_THROW(RowRedistribution(comm, repeated, rows), std::invalid_argument);

  std::vector<std::int64_t> outside = mine;
  if (rank == 0) outside.back() = rows;  // one past the end
  EXPECT_THROW(RowRedistribution(comm, outside, rows), std::invalid_argument);
}

}  // namespace
}  // namespace meniscus
