// SPDX-License-Identifier: MIT
// results.xdmf: the XML index that lets ParaView (Xdmf3 readers) open results.h5 as a time series.
//
// One temporal collection; every step is a Uniform grid that points at the shared /mesh datasets and at the
// step's fields. Scalars are Scalar attributes, 3-component fields Vector, 6-component fields (Voigt
// xx yy zz yz xz xy) six Scalar attributes name_xx … name_xy, each pointing at the 1-D dataset of that component
// that the writer stores next to the E × 6 one, other widths Matrix. No HyperSlab or Function items: ParaView's
// Xdmf3 readers skip them and meshio cannot read them; and a 6-component attribute (Tensor6 or Matrix) is
// labelled XX YY ZZ XY YZ XZ by ParaView, which would mislabel our shear components.
#pragma once
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "meniscus/io/results_writer.hpp"

namespace meniscus {

struct XdmfMesh {
  std::string h5_name;  ///< the HDF5 file, relative to the .xdmf (results.h5)
  CellKind kind = CellKind::quad4;
  std::int64_t nodes = 0;
  std::int64_t cells = 0;
};

/// Writes `file` atomically (temporary file, then rename) so that a reader never sees half a file.
void write_xdmf_file(const std::filesystem::path& file, const XdmfMesh& mesh,
                     const std::vector<ResultsWriter::StepInfo>& steps);

}  // namespace meniscus
