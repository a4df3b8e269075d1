#pragma once
// The whole method behind one call: scale, decompose, parameterize, spiral, ribbon, unfold, plan.
// `zipit make` is this plus file writing; library users can call the stages one by one instead.
#include <cstddef>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "zipit/atlas/cylinder_atlas.hpp"
#include "zipit/decompose/decomposition.hpp"
#include "zipit/mesh/simplify.hpp"
#include "zipit/mesh/fill_holes.hpp"
#include "zipit/mesh/remesh.hpp"
#include "zipit/decompose/edge_cuts.hpp"
#include "zipit/plan/fabrication.hpp"
#include "zipit/plan/sewability.hpp"
#include "zipit/param/parameterization.hpp"
#include "zipit/pipeline/budget.hpp"
#include "zipit/ribbon/ribbon.hpp"
#include "zipit/ribbon/ribbon_boundary.hpp"
#include "zipit/spiral/spiral.hpp"
#include "zipit/unfold/unfold.hpp"

namespace zipit {

/// The stages of run_pipeline(), in order.
enum class PipelineStage { decompose, param, spiral, ribbon, unfold, plan };

/// "decompose", "param", ...: the names stage_started() reports.
const char* stage_name(PipelineStage stage);

/// What run_pipeline() does with a mesh finer than the work needs (WorkLimits in budget.hpp).
enum class Simplify {
  /// Simplify to working_faces() a mesh above limits.max_faces, or above far_above_factor times
  /// working_faces() (not with labels: they name the input's faces).
  automatic,
  /// Never; a mesh above limits.max_faces is refused (OptionError "simplify").
  off,
  /// Simplify to simplify_faces a mesh above it (at most limits.max_faces; not with labels).
  to_faces
};

struct PipelineOptions {
  double size_mm = 500;   ///< the mesh is scaled so its bounding box's largest side is this long
  /// Ribbon width in mm; 0 picks default_width().
  double width_mm = 0;
  std::vector<int> labels; ///< per face; empty: automatic decomposition into auto_k cylinders
  /// Cylinders of the automatic decomposition; -1 picks them from the shape (its boundaries,
  /// cut handles and tips), 0 with empty labels is an error. A surface of genus > 0 has its
  /// handles cut first (find_handle_cuts()).
  int auto_k = 0;
  /// Edge cuts to open before the labels are read (a labels file's `cut` lines), in the input
  /// mesh's vertices.
  std::vector<EdgeCut> cuts;
  SpiralOptions spiral;    ///< order, windings, passing points (its width is set from width_mm)
  ParamOptions param;
  UnfoldOptions unfold;
  PlanOptions plan;
  SewabilityBounds sewability; ///< what check_sewability() holds the flat pieces to
  /// Bounds on the work, checked before the heavy stages (budget.hpp).
  WorkLimits limits;
  Simplify simplify = Simplify::automatic;
  std::size_t simplify_faces = 0; ///< the target of Simplify::to_faces
  /// Remeshing of the scaled mesh before decomposition (its edge_length in mm); automatic:
  /// only when too coarse or uneven for the cylinders and the ribbon (detail/intake_remesh.hpp).
  RemeshOptions remesh;
  /// Boundary loops of the scaled mesh at most this long (mm) are closed at intake, before
  /// simplifying and remeshing (fill_holes()); 0 closes none. Not with `labels` (the new faces
  /// would have none).
  double fill_holes_mm = 0;
  /// The last stage to run; the result's later fields stay empty (`zipit make --stop-after`).
  PipelineStage stop_after = PipelineStage::plan;
  /// Called when a stage starts, with stage_name() of it.
  std::function<void(const std::string& stage)> stage_started;
  /// Throws zipit::OptionError naming the field ("size_mm", "width_mm", "labels", "spiral.windings",
  /// ...), after checking the nested options' own validate(). Ranges: size_mm 1 to 100000,
  /// width_mm 0 or limits.min_width_mm to 100000, windings 0 (from the
  /// width) or positive, bed sides up to 100000 mm, plan.seam_allowance 0 to 10 mm,
  /// simplify_faces 4 to limits.max_faces (detail::check_option_ranges()); run_pipeline() checks the
  /// work the mesh makes of them (budget.hpp) before each heavy stage.
  void validate() const;
};

struct PipelineResult {
  Mesh mesh;               ///< the input scaled to mm (simplified, remeshed), cut open along `cuts` (same faces)
  SimplifyResult simplified; ///< faces_before == faces_after when the mesh was used as given
  RemeshReport remesh;     ///< what remeshing at intake did
  HoleFilling filled_holes; ///< what PipelineOptions::fill_holes_mm closed
  double scale = 1;        ///< mm per input unit
  Decomposition decomposition;
  std::vector<EdgeCut> cuts;            ///< edge cuts made (given or handle cuts), lengths in mm
  std::vector<std::string> decomposition_notes; ///< what the decomposition decided (cuts, K)
  Parameterization param;
  CylinderAtlas atlas;     ///< the parameterization as the later stages read it
  double width_mm = 0;     ///< the width used
  Spiral spiral;
  std::vector<std::string> spiral_notes; ///< what the spiral and ribbon stages decided
  Ribbon ribbon;
  RibbonMetrics ribbon_metrics;
  Layout layout;
  CutPlan plan;
  Sewability sewability;   ///< the flat pieces checked against PipelineOptions::sewability
  std::map<std::string, double> seconds; ///< per stage, and "total"
};

/// The width that gives about the paper's zipper length (10 m for a 500 mm model): surface
/// area / 10 m, scaled with the model's size, and narrow enough for every cylinder to hold its
/// line (Fermat pairs: two) with room to spare (widest_default_width()).
double default_width(const Mesh& mesh_mm, const Decomposition& decomposition, const Parameterization& param,
                     const std::vector<int>& order);

/// Scales `mesh` by `factor` about the origin.
void scale_mesh(Mesh& mesh, double factor);

PipelineResult run_pipeline(const Mesh& mesh, const PipelineOptions& options);

} // namespace zipit
