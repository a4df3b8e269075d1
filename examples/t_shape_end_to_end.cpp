// The paper's T shape end to end through the library: labels -> cylinders -> parameterization ->
// spiral -> ribbon -> unfolding -> cut plan, then one sheet written as SVG and DXF. This is
// what `zipit make` does, minus the command line. Usage: t_shape_end_to_end [OUT_DIR]
#include <cstdio>
#include <filesystem>

#include <zipit/zipit.hpp>

int main(int argc, char** argv) {
  const std::filesystem::path out = argc > 1 ? argv[1] : std::filesystem::temp_directory_path() / "zipit-example";
  std::filesystem::create_directories(out);

  zipit::TShape tee = zipit::make_t_shape();
  zipit::PipelineOptions options;
  options.labels = tee.labels; // the paper's three cylinders
  options.size_mm = 500;       // the largest side of the model, as fabricated in the paper
  const zipit::PipelineResult r = zipit::run_pipeline(tee.mesh, options);

  for (std::size_t k = 0; k < r.plan.sheets.size(); ++k) {
    const std::string name = "sheet-" + std::to_string(k + 1);
    zipit::write_sheet_svg(out / (name + ".svg"), r.plan.sheets[k]);
    zipit::write_sheet_dxf(out / (name + ".dxf"), r.plan.sheets[k]);
  }
  std::printf("T shape: %zu cylinders, width %.1f mm, zipper %.2f m, %zu pieces on %d sheets (%s)\n",
              r.decomposition.cylinders.size(), r.width_mm, r.spiral.length / 1000, r.layout.pieces.size(),
              r.layout.sheets, out.string().c_str());
  std::printf("interior vertices %zu, largest unfolding edge error %.2e mm, distance to the T %.2f%% of its size\n",
              r.ribbon_metrics.interior_vertices, r.layout.max_edge_error,
              100 * r.ribbon_metrics.hausdorff / r.ribbon_metrics.bbox_diagonal);
  return r.ribbon_metrics.interior_vertices == 0 && r.layout.max_edge_error < 1e-6 ? 0 : 1;
}
