#pragma once
// A mesh written to HDF5 (group /mesh) with an XDMF file beside it that
// ParaView opens: triangles with vertex tags, patch areas and minimum angles,
// and the tagged edges as a second grid of line segments.
#include <filesystem>

#include "sdgfrac/io/hdf5_file.hpp"
#include "sdgfrac/mesh/mesh.hpp"

namespace sdgfrac::mesh {

/// Datasets /mesh/vertices (N x 2), /mesh/triangles (M x 3), /mesh/edge_vertices
/// (E x 2), /mesh/edge_tags (E), /mesh/edge_perforation (E), /mesh/vertex_tags (N),
/// /mesh/patch_area (N), /mesh/triangle_min_angle (M, degrees),
/// /mesh/perforation_tips, /mesh/perforation_roots.
void write_mesh(io::Hdf5File& file, const Mesh& mesh);

/// Reads back what write_mesh wrote (and rebuilds the topology).
Mesh read_mesh(const io::Hdf5File& file);

/// `path`.h5 written by write_mesh plus `path` with .xdmf beside it.
void write_mesh_files(const std::filesystem::path& h5_path, const Mesh& mesh);

}  // namespace sdgfrac::mesh
