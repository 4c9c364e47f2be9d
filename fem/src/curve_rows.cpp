#include "curve_rows.hpp"

#include <sstream>

#include <fmt/format.h>

namespace cellbreak::fem {

std::string curve_text(const std::vector<CurveRow>& rows) {
  std::ostringstream out;
  out << "time,platen_displacement,force_top,force_bottom,broken_bonds,yielding_bonds,"
         "platen_work,elastic,bond_dissipation,friction_dissipation,viscous,lateral_expansion,"
         "newton_iterations,step\n";
  for (const auto& r : rows)
    out << fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", r.lambda, r.lambda,
                       r.force_top, r.force_bottom, r.broken_bonds, r.yielding_bonds, r.platen_work,
                       r.elastic, r.dissipated, r.friction, r.viscous, r.lateral, r.newton, r.step);
  return out.str();
}

}  // namespace cellbreak::fem
