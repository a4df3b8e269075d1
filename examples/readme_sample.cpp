// The library sample shown in README.md (a test checks that the README holds this file's body).
#include <iostream>
#include <zipit/zipit.hpp>

int main() {
  zipit::TShape tee = zipit::make_t_shape();                        // or read_mesh + read_labels
  zipit::Decomposition d = zipit::decompose(tee.mesh, tee.labels);  // or auto_decompose(mesh, k)
  zipit::Parameterization p = zipit::parameterize(tee.mesh, d);     // Newton; options.solver = slim
  zipit::CylinderAtlas atlas = zipit::cylinder_atlas_from_param(tee.mesh, d, p); // checked charts

  zipit::SpiralOptions curve;
  curve.width = 0.3;                                                // in mesh units
  zipit::Spiral s = zipit::make_spiral(atlas, curve);
  zipit::Ribbon r = zipit::make_ribbon(tee.mesh, atlas, s);         // developable: no inner vertex

  zipit::UnfoldOptions bed;
  bed.bed_width = bed.bed_height = 100;                             // same units as the mesh
  bed.margin = 1;
  zipit::Layout flat = zipit::unfold(r, bed);
  zipit::CutPlan plan = zipit::make_cut_plan(r, flat);
  for (std::size_t k = 0; k < plan.sheets.size(); ++k) {
    zipit::write_sheet_svg("sheet-" + std::to_string(k + 1) + ".svg", plan.sheets[k]);
  }
  std::cout << s.length << " long, " << flat.pieces.size() << " pieces, edge error "
            << flat.max_edge_error << "\n";
  return flat.max_edge_error < 1e-9 ? 0 : 1;
}
