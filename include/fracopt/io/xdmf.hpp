#pragma once
/// @file
/// @brief The XDMF 3 sidecar that lets ParaView (Xdmf3ReaderS) open a results file as two time
/// series: particles as Polyvertex with an explicit 0..n−1 connectivity (without it ParaView
/// loads 0 cells), the fluid as 3DCoRectMesh with cell-centred attributes.

#include <string>
#include <vector>

#include "fracopt/io/results_types.hpp"

namespace fracopt::io {

/// @brief What the sidecar needs to know about one snapshot.
struct XdmfSnapshot {
  std::size_t index = 0;  ///< k of /snapshots/<k>
  double time_s = 0.0;
  std::size_t particles = 0;
  bool has_fluid = false;
};

/// @brief The sidecar's XML. `h5_name` is the results file's name relative to the sidecar
/// (both live in the same folder). Snapshots without particles are left out of the particle
/// series (an empty Polyvertex breaks the reader); those without fluid out of the fluid series.
std::string xdmf_document(const std::string& h5_name, const GridInfo& grid,
                          const std::vector<XdmfSnapshot>& snapshots);

}  // namespace fracopt::io
