#pragma once
// The sections of report.json (see ARCHITECTURE.md, "report.json"), one function per section, so
// every subcommand that writes a report (`param`, later `make`) writes the same keys.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "zipit/decompose/decomposition.hpp"
#include "zipit/decompose/open_loops.hpp"
#include "zipit/mesh/mesh.hpp"
#include "zipit/param/parameterization.hpp"
#include "zipit/pipeline/pipeline.hpp"

namespace zipit::cli {

/// "input": vertices, faces, edges, components, boundary_loops, genus of the input surface.
nlohmann::json input_report(const Mesh& mesh);

/// Adds to "input" what intake changed: "repairs" (one line per repair), "remeshed_faces" (the
/// face count after remeshing, 0 when not remeshed) and "remesh" (remeshed, reason, edge_length_mm,
/// faces_before, faces_after, sharp_edges).
void add_intake_report(nlohmann::json& input, const std::vector<std::string>& repairs, const RemeshReport& remesh);

/// "decomposition": cylinders, interfaces, junctions (counts), order (the cylinder traversal),
/// faces per cylinder and removed faces.
nlohmann::json decomposition_report(const Decomposition& decomposition, const std::vector<int>& order);

/// A cylinder's open loop and what it is: "hole" (punched, faces removed), "cut" (along one of
/// the edge cuts, closed by a second zipper or tape) or "open end" (a boundary of the input).
struct ClassifiedLoop {
  OpenLoopSummary loop;
  std::string kind;
};
std::vector<ClassifiedLoop> classified_open_loops(const Mesh& mesh, const Decomposition& decomposition,
                                                const std::vector<EdgeCut>& cuts);

/// "decomposition.holes": per open loop its cylinder, kind, centre_mm, diameter_mm, perimeter_mm
/// and removed_faces. Lengths in the mesh's units (mm in make).
nlohmann::json holes_report(const std::vector<ClassifiedLoop>& loops);

/// "param": solver, linear_solver, iterations, converged, seconds (elimination + init + solve)
/// and each part, energy, initial_energy, energy_history (normalized, 4 for an isometry), flipped,
/// constraint_residual, constraint_rows, redundant_rows, free_variables, and per cylinder its
/// width l and height h.
nlohmann::json param_report(const Parameterization& param);

/// "spiral": length_mm, windings (per cylinder), spacing_mean_mm, spacing_cv, passing, kink_degrees,
/// crossing_turn_degrees, samples, lines, heights ("parameter" or "surface").
nlohmann::json spiral_report(const Spiral& spiral);

/// "ribbon", "unfold" and "zipper" sections of a whole run (see ARCHITECTURE.md).
nlohmann::json ribbon_report(const PipelineResult& run);
nlohmann::json unfold_report(const PipelineResult& run);
nlohmann::json zipper_report(const PipelineResult& run);
/// The `plan` section: labels on the sheets, those left out for want of room, collisions.
nlohmann::json plan_report(const CutPlan& plan);
/// The `sewability` section: the bounds applied, the smallest measures, every violation.
nlohmann::json sewability_report(const Sewability& s);

/// "pieces": per flat piece (numbered from 1 like the plan's "Pn") its sheet (from 1), position
/// (lower left of its box on the sheet, mm), size_mm, rotation (degrees from its unfolding frame),
/// area_mm2, markers per side (arc_mm range and the zipper marker numbers in it) and neighbours
/// (previous and next along the zipper, and all pieces it shares a cut with).
nlohmann::json pieces_report(const PipelineResult& run);

} // namespace zipit::cli
