// The rigid bodies of a DEM run: the sample's cells as rigid convex polygons (mass rho A,
// polar inertia rho (Jxx + Jyy) about the centroid, per unit thickness) followed by the
// two platens: the bottom one fixed (no degree of freedom), the top one with a single
// vertical degree of freedom. Structure of arrays; every body has three velocity
// components (vx, vy, omega) and per-component inverse masses, zero where a platen has no
// freedom, so the solver treats all bodies alike.
#pragma once

#include <vector>

#include "cellbreak/meshes/sample.hpp"

namespace cellbreak::dem {

struct Bodies {
  int n_cells = 0;
  // per body (n_cells + 2): position of the centroid (platens: y of the line), rotation
  std::vector<double> x, y, angle;
  std::vector<double> vx, vy, omega;
  std::vector<double> mass_x, mass_y, inertia;  // 0 where there is no freedom
  std::vector<double> inv_mass_x, inv_mass_y, inv_inertia;
  // cell polygons in the body frame: vertices of cell c are local[begin[c] .. begin[c+1])
  std::vector<int> vertex_begin;
  std::vector<int> vertex_id;  // sample vertex index of each local vertex
  std::vector<meshes::Vec2> local;

  int bottom_platen() const { return n_cells; }
  int top_platen() const { return n_cells + 1; }
  int size() const { return n_cells + 2; }
};

// `platen_mass` is the mass of the top platen (kg per m of thickness).
Bodies make_bodies(const meshes::Sample& sample, double platen_mass);

// Total mass of the cells.
double cells_mass(const Bodies& bodies);

// World position of a body-frame offset of body i at configuration (x, y, angle).
inline meshes::Vec2 to_world(double x, double y, double cos_a, double sin_a, meshes::Vec2 r) {
  return {x + cos_a * r.x - sin_a * r.y, y + sin_a * r.x + cos_a * r.y};
}

// World direction of a body-frame direction of a body at angle a.
inline meshes::Vec2 rotate_to_world(double cos_a, double sin_a, meshes::Vec2 r) {
  return {cos_a * r.x - sin_a * r.y, sin_a * r.x + cos_a * r.y};
}

}  // namespace cellbreak::dem
