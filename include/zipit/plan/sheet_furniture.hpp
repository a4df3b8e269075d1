#pragma once
// What every sheet says about itself: a title (model, sheet n of N, bed), a 100 mm scale bar to
// check the cutter's scale with, and a legend of its layers, each put where no piece is.
#include <string>

#include "zipit/plan/cut_plan.hpp"

namespace zipit {

struct SheetFurniture {
  std::string model = "zipit"; ///< the model's name, for the title
  int sheet = 1, sheets = 1;   ///< this sheet's number (from 1) and how many there are
  double marker_spacing = 50;  ///< mm, for the legend
  double text_mm = 4;          ///< height of the legend's text; the title is 1.5 times as tall
};

/// The title's text: "MODEL - sheet n of N - bed W x H mm".
std::string sheet_title(const SheetFurniture& f, const PlanSheet& sheet);

/// Adds the title (sheet.title), the scale bar (sheet.scale_bar: a 100 mm engraved line with end
/// ticks, and "100 mm" over it) and the legend to the sheet, each at the first place, scanning
/// from the top left, that meets no cut or engraved line and no label and lies outside every
/// piece. Call it before the pieces' labels are placed. Returns how many of the three found no
/// place (they are then left out).
int add_sheet_furniture(PlanSheet& sheet, const SheetFurniture& f);

} // namespace zipit
