#pragma once
// The pipeline's remeshing step, before decomposition: decides from the options (cylinders,
// ribbon width, labels) whether the scaled mesh is too coarse or uneven, and remeshes it.
#include "zipit/mesh/remesh.hpp"
#include "zipit/pipeline/pipeline.hpp"

namespace zipit::detail {

/// The needs of an automatic run with `auto_k` cylinders and a ribbon `width_mm` wide on a
/// surface of `area_mm2`: at least max(2000, 2 faces_per_auto_cylinder k) faces, no edge longer
/// than half the width; the edge length to remesh to gives 25 % more faces than that and is at
/// most a quarter of the width (and never so short as to give more than 100000 faces).
RemeshNeeds ribbon_needs(double area_mm2, int auto_k, double width_mm, const WorkLimits& limits);

/// Remeshes `mesh_mm` in place as `options.remesh` asks. Labels name the input's faces, so with
/// labels the automatic mode leaves the mesh alone and an explicit edge length is refused
/// (OptionError "remesh.edge_length").
RemeshReport remesh_at_intake(Mesh& mesh_mm, const PipelineOptions& options);

} // namespace zipit::detail
