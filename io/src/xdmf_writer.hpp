#pragma once
// The XDMF sidecar of a run file: a temporal collection of Polyvertex grids, one per frame, whose
// heavy data are the HDF5 datasets of that frame. ParaView opens it as a time series. A run with
// bonds gets a second temporal collection, "bonds": one Polyline grid per frame (two nodes per
// line, the frame's particle positions as the points), with the bond magnitudes as cell data.
// Frames with meshes (a landing's lander) add one temporal collection per mesh name,
// "mesh_NAME": a Triangle (or Polyline, for beams) grid per frame on the mesh's own vertices, with
// cell data mesh_id, body and, where the mesh carries stress, von_mises. Frames with clumps give
// the particles point data `clump` (each member's clump, -1 for a free sphere).

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "touchdown/io/scene_file.hpp"

namespace touchdown::io::detail {

struct XdmfMesh {
  std::string name;      ///< the mesh's name (collection "mesh_NAME")
  std::string group;     ///< its group under the frame group ("meshes/mesh_000")
  bool triangles = true;  ///< Triangle topology, else Polyline of two nodes
  std::size_t vertex_count = 0;
  std::size_t cell_count = 0;
  bool has_von_mises = false;
};

struct XdmfFrame {
  std::string group;  ///< frame group under /frames
  double time = 0.0;
  std::size_t particle_count = 0;
  FrameFields fields;
  bool has_bonds = false;       ///< the frame has a bonds group
  std::size_t bond_count = 0;   ///< intact bonds in it
  std::vector<XdmfMesh> meshes;  ///< the frame's meshes (empty without)
  bool has_clumps = false;  ///< the frame has a clumps group: point data `clump` (member_clump)
};

/// Writes the whole sidecar to a temporary file and renames it over `path`, so the sidecar on
/// disk is always complete. `hdf5_name` is the run file's name relative to the sidecar.
void write_xdmf(const std::filesystem::path& path, const std::string& hdf5_name,
                const std::vector<XdmfFrame>& frames);

}  // namespace touchdown::io::detail
