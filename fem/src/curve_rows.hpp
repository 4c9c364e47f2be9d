// The rows of a FEM Brazilian run's curve.csv (private to fem/): one per committed load step,
// the platen's displacement and forces, the bond counts, the energies and the Newton
// iterations, and their text with the column names docs/design.md gives.
#pragma once

#include <string>
#include <vector>

namespace cellbreak::fem {

struct CurveRow {
  int step = 0;
  double lambda = 0.0;
  double lateral = 0.0;
  double force_top = 0.0;
  double force_bottom = 0.0;
  int broken_bonds = 0;
  int yielding_bonds = 0;
  double platen_work = 0.0;
  double elastic = 0.0;
  double dissipated = 0.0;
  double friction = 0.0;
  double viscous = 0.0;
  int newton = 0;
};

// The whole file, header line first; doubles in the shortest form that reads back exactly.
std::string curve_text(const std::vector<CurveRow>& rows);

}  // namespace cellbreak::fem
