#pragma once
// Conversions between zipit::Mesh and libigl-style matrices.
#include <Eigen/Core>

#include "zipit/mesh/mesh.hpp"
#include "zipit/mesh/mesh_build.hpp"

namespace zipit {

/// V: #V by 3 vertex positions, F: #F by 3 vertex indices (rows follow the mesh's index order;
/// removed elements, if any, are skipped and the rest renumbered).
void mesh_to_matrices(const Mesh& mesh, Eigen::MatrixXd& V, Eigen::MatrixXi& F);

/// Builds and validates a mesh from V (#V by 3) and F (#F by 3 or more columns, one polygon per
/// row) exactly like the file readers do (see build_mesh()). Throws zipit::Error on bad input,
/// including matrices of the wrong shape.
BuiltMesh mesh_from_matrices(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                             const MeshCheckOptions& options = {});

} // namespace zipit
