// SPDX-License-Identifier: MIT
// check_msh_text: the .msh files gmsh writes pass (4.1 and 2.2 text, from the repository's .geo files); each kind of
// damage the fuzzer fed gmsh is refused with the file, the line and the section, before gmsh could see it.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "meniscus/core/error.hpp"
#include "meniscus/mesh/msh_check.hpp"

namespace {

using namespace meniscus;

// The two unit quads of test_gmsh_reader.cpp, with a curve group: 4.1 text as gmsh writes it.
const std::string good_41 =
    "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n"
    "$PhysicalNames\n2\n1 2 \"edge\"\n2 1 \"plate\"\n$EndPhysicalNames\n"
    "$Entities\n0 1 1 0\n1 0 0 0 2 1 0 1 2 0\n1 0 0 0 2 1 0 1 1 0\n$EndEntities\n"
    "$Nodes\n1 6 10 60\n2 1 0 6\n10\n20\n30\n40\n50\n60\n0 0 0\n1 0 0\n2 0 0\n0 1 0\n1 1 0\n2 1 0\n$EndNodes\n"
    "$Elements\n2 3 1 3\n2 1 3 2\n1 10 20 50 40\n2 20 30 60 50\n1 1 1 1\n3 40 10\n$EndElements\n";

std::string error_of(const std::string& text) {
  try {
    check_msh_text(text, "m.msh");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

TEST(MshCheck, GmshOutputPasses) {
  EXPECT_EQ(error_of(good_41), "(no error)");
  // gmsh's own files, 4.1 and 2.2, from the repository's meshes.
  const std::filesystem::path dir = std::filesystem::path(MENISCUS_BINARY_DIR) / "test_output" / "msh_check";
  std::filesystem::create_directories(dir);
  for (const char* format : {"msh41", "msh22"}) {
    const auto file = dir / (std::string(format) + ".msh");
    const std::string cmd = "gmsh " + std::string(MENISCUS_SOURCE_DIR) + "/meshes/unit_cube.geo -3 -setnumber n 2 -format " +
                            format + " -v 0 -o " + file.string() + " > /dev/null";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
    EXPECT_NO_THROW(check_msh_file(file)) << format;
  }
}

TEST(MshCheck, NegativeCountNamesLineAndSection) {
  // The input that corrupted gmsh's heap: a block header with a negative element count.
  const std::string e = error_of(replace(good_41, "2 1 3 2\n1 10", "2 1 3 -5\n1 10"));
  EXPECT_NE(e.find("m.msh:32: $Elements: number of elements in the block: -5 is outside"), std::string::npos) << e;
}

TEST(MshCheck, CountsMustFitTheFile) {
  const std::string e = error_of(replace(good_41, "$Nodes\n1 6 10 60", "$Nodes\n1 99999999 10 60"));
  EXPECT_NE(e.find("number of nodes 99999999 is more than"), std::string::npos) << e;
  EXPECT_NE(error_of(replace(good_41, "2 1 0 6\n", "2 1 0 7\n")).find("$Nodes"), std::string::npos);
  EXPECT_NE(error_of(good_41.substr(0, good_41.size() / 2)).find("the file ends"), std::string::npos);
}

TEST(MshCheck, ReferencesMustBeDefined) {
  EXPECT_NE(error_of(replace(good_41, "2 20 30 60 50", "2 20 30 60 55")).find("refers to node 55"), std::string::npos);
  EXPECT_NE(error_of(replace(good_41, "2 1 3 2\n", "2 7 3 2\n")).find("entity (2, 7) is not defined"), std::string::npos);
  EXPECT_NE(error_of(replace(good_41, "1 1 1 1\n3 40 10", "1 1 3 1\n3 40 10 20 30")).find("in a block of dimension 1"),
            std::string::npos);
}

TEST(MshCheck, UnsupportedFormsAreNamed) {
  EXPECT_NE(error_of(replace(good_41, "4.1 0 8", "4.1 1 8")).find("binary"), std::string::npos);
  EXPECT_NE(error_of(replace(good_41, "4.1 0 8", "3.0 0 8")).find("only 4.1 and 2.2"), std::string::npos);
  EXPECT_NE(error_of(good_41 + "$NodeData\n$EndNodeData\n").find("$NodeData: this section is not read"),
            std::string::npos);
  EXPECT_EQ(error_of(good_41 + "$Comments\nanything $at all\n$EndComments\n"), "(no error)");  // skipped, as by gmsh
}

}  // namespace
