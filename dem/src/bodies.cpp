#include "cellbreak/dem/bodies.hpp"

#include <algorithm>
#include <limits>

#include "cellbreak/meshes/geometry.hpp"

namespace cellbreak::dem {

Bodies make_bodies(const meshes::Sample& sample, double platen_mass) {
  Bodies b;
  b.n_cells = static_cast<int>(sample.cells.size());
  const auto n = static_cast<std::size_t>(b.size());
  for (auto* v : {&b.x, &b.y, &b.angle, &b.vx, &b.vy, &b.omega, &b.mass_x, &b.mass_y, &b.inertia,
                  &b.inv_mass_x, &b.inv_mass_y, &b.inv_inertia}) {
    v->assign(n, 0.0);
  }
  const double rho = sample.material.density;
  double y_min = std::numeric_limits<double>::infinity();
  double y_max = -y_min;
  b.vertex_begin.push_back(0);
  for (int c = 0; c < b.n_cells; ++c) {
    const std::vector<meshes::Vec2> polygon = meshes::cell_polygon(sample, c);
    const meshes::Vec2 g = meshes::centroid(polygon);
    const meshes::SecondMoment j = meshes::second_moment(polygon);
    const double area = meshes::signed_area(polygon);
    b.x[c] = g.x;
    b.y[c] = g.y;
    b.mass_x[c] = b.mass_y[c] = rho * area;
    b.inertia[c] = rho * (j.jxx + j.jyy);
    b.inv_mass_x[c] = b.inv_mass_y[c] = 1.0 / b.mass_x[c];
    b.inv_inertia[c] = 1.0 / b.inertia[c];
    for (std::size_t k = 0; k < polygon.size(); ++k) {
      b.local.push_back(polygon[k] - g);
      b.vertex_id.push_back(sample.cells[c][k]);
      y_min = std::min(y_min, polygon[k].y);
      y_max = std::max(y_max, polygon[k].y);
    }
    b.vertex_begin.push_back(static_cast<int>(b.local.size()));
  }
  b.y[b.bottom_platen()] = y_min;
  b.y[b.top_platen()] = y_max;
  b.mass_y[b.top_platen()] = platen_mass;
  b.inv_mass_y[b.top_platen()] = 1.0 / platen_mass;
  return b;
}

double cells_mass(const Bodies& bodies) {
  double m = 0.0;
  for (int c = 0; c < bodies.n_cells; ++c) m += bodies.mass_x[c];
  return m;
}

}  // namespace cellbreak::dem
