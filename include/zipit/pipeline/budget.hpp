#pragma once
// Bounded work: what a run will take, estimated from the options and the mesh before the heavy
// stages, and refused (zipit::OptionError naming the option and a value that works) when it
// exceeds the limits below. The checks are cheap: each runs in well under a second, so a run
// that cannot finish in reasonable time and memory is refused at once instead of after minutes.
// The figures behind the defaults (time and memory per sample and per face) are in the README,
// section "Limits".
#include <cstddef>
#include <vector>

#include "zipit/decompose/decomposition.hpp"
#include "zipit/mesh/mesh.hpp"
#include "zipit/param/parameterization.hpp"
#include "zipit/spiral/spiral.hpp"

namespace zipit {

struct WorkLimits {
  /// The narrowest ribbon that can be cut and zipped, mm (laser kerf, zipper tape).
  double min_width_mm = 3;
  /// Curve samples: the measure of the work after the parameterization (the ribbon has about
  /// two triangles per sample; ribbon, unfold and plan cost about the same per sample).
  double max_samples = 1e6;
  /// Estimated peak memory, bytes: per input face (decomposition, parameterization) plus per
  /// curve sample (see estimate_work()).
  double max_memory_bytes = 4e9;
  /// Cylinders of an automatic decomposition: at most this many ...
  int max_auto_k = 64;
  /// ... and at most one per this many faces of the mesh.
  int faces_per_auto_cylinder = 100;
  /// Explicit windings may not space a cylinder's lines wider than this fraction of its loop
  /// length: the ribbon then hardly winds at all and the later stages degenerate.
  double max_spacing_fraction = 0.8;
  /// Faces the heavy stages work on (decomposition, parameterization): a larger mesh is
  /// simplified first or refused (PipelineOptions::simplify).
  double max_faces = 1e6;
  /// The working resolution: faces per square of the ribbon width (edges about an eighth of
  /// the width; the ribbon samples the surface four times per width along the curve).
  double faces_per_width_squared = 150;
  /// A mesh with more than this many times its working resolution is far above it: simplified
  /// by default (Simplify::automatic).
  double far_above_factor = 10;
  /// The fewest faces a simplification to the working resolution leaves.
  double min_simplified_faces = 20000;
  /// The most faces zipit simplifies (reading and edge collapse take about 7 s per million).
  double max_input_faces = 8e6;
  /// Sheets of the bed the cut plan may take.
  double max_sheets = 100;
  /// A parameterization above this normalized symmetric Dirichlet energy (4: no stretch; the
  /// meshes zipit zips end below 30) stretches its cylinders hundreds of times: the curve on it
  /// would need millions of samples to keep its spacing, and would not follow the surface.
  double max_param_energy = 1000;

  /// Throws zipit::OptionError("limits.<field>") for a limit that is not a positive number
  /// (max_spacing_fraction: in (0, 1]).
  void validate() const;
};

/// What a run will take.
struct WorkEstimate {
  double width_mm = 0;          ///< the ribbon width: explicit, or at most area / 10 m (the default's rule)
  double zipper_length_mm = 0;  ///< area / width: the ribbon covers the surface once
  double samples = 0;           ///< four per width along the curve (the spiral's sample spacing)
  double ribbon_triangles = 0;  ///< two per sample
  double memory_bytes = 0;      ///< per face and per sample, as measured (README "Limits")
};

/// The estimate for a surface of `area_mm2` with `faces` faces and a ribbon `width_mm` wide
/// (0: the default's rule, area / 10 m).
WorkEstimate estimate_work(double area_mm2, std::size_t faces, double width_mm);

/// The largest auto_k `mesh` allows: max_auto_k, and one cylinder per faces_per_auto_cylinder.
int max_auto_k(const Mesh& mesh, const WorkLimits& limits);

/// Throws OptionError("auto_k") naming max_auto_k(mesh) when `k` exceeds it.
void check_auto_k(const Mesh& mesh, int k, const WorkLimits& limits);

/// Before decomposition, from the mesh scaled to mm (`size_mm` its largest side) and the ribbon
/// width (0: default): the default ribbon narrower than min_width_mm (OptionError "size_mm" with
/// a size that works), more samples than max_samples (OptionError "width_mm" with a width that
/// works), more memory than max_memory_bytes (zipit::Error: too many faces). Returns the estimate.
WorkEstimate check_work_before_decomposition(const Mesh& mesh_mm, double size_mm, double width_mm,
                                             const WorkLimits& limits);

/// The faces a surface of `area_mm2` needs for a ribbon `width_mm` wide: faces_per_width_squared
/// area / width^2, within [min_simplified_faces, max_faces].
std::size_t working_faces(double area_mm2, double width_mm, const WorkLimits& limits);

/// Before decomposition, from the surface's area (mm^2; the ribbon covers it once) and the bed
/// with `margin_mm` kept free at its edges: at least area / (bed less margins) sheets, against
/// max_sheets. Throws OptionError("unfold.bed_width") naming a bed that holds it.
void check_sheets_before_decomposition(double area_mm2, double bed_width_mm, double bed_height_mm, double margin_mm,
                                       const WorkLimits& limits);

/// After nesting: `sheets` against max_sheets (OptionError "unfold.bed_width").
void check_sheets(int sheets, double bed_width_mm, double bed_height_mm, const WorkLimits& limits);

/// After decomposition: the samples that explicit `spiral.windings` make (each line winds
/// w times around a loop as long as its cylinder's loops, sampled four times per `width_mm`)
/// against max_samples. Throws OptionError("spiral.windings") with a winding count that works.
void check_windings_work(const Decomposition& decomposition, const SpiralOptions& spiral, double width_mm,
                         const WorkLimits& limits);

/// After the parameterization: its energy against max_param_energy. Throws zipit::Error naming
/// the most stretched cylinder (uv area over surface area) and what to try instead.
void check_param_stretch(const Decomposition& decomposition, const Parameterization& param, const WorkLimits& limits);

/// The widest ribbon every cylinder holds with room to spare: 40% of its loop length l (20% on
/// a Fermat cylinder, which holds two lines). default_width() is the smaller of this and area / 10 m.
double widest_default_width(const Decomposition& decomposition, const Parameterization& param,
                            const std::vector<int>& order);

/// After the parameterization, with every cylinder's loop length l and height h known: the
/// default width (when `width_mm` is 0) against min_width_mm (OptionError "size_mm" with a size
/// that works), and the spacing each explicit winding count gives, l h / sqrt((w l)^2 + h^2),
/// against min_width_mm and max_spacing_fraction * l (OptionError "spiral.windings").
void check_ribbon_widths(const Mesh& mesh_mm, const Decomposition& decomposition, const Parameterization& param,
                         const SpiralOptions& spiral, double size_mm, double width_mm, const WorkLimits& limits);

} // namespace zipit
