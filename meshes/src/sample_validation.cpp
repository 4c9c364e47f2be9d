#include "cellbreak/meshes/sample_validation.hpp"

#include <cmath>
#include <map>
#include <numbers>
#include <string>
#include <utility>

#include "cellbreak/meshes/error.hpp"
#include "cellbreak/meshes/geometry.hpp"
#include "cellbreak/meshes/quantity_range.hpp"

namespace cellbreak::meshes {

namespace {

[[noreturn]] void fail(const std::string& source, const std::string& field,
                       const std::string& what) {
  throw InputError(source + ": " + field + ": " + what);
}

std::string idx(const std::string& name, std::size_t i) {
  return name + "[" + std::to_string(i) + "]";
}

// Directed edge a -> b of cell c (counter-clockwise around c).
struct EdgeUse {
  int cell;
  int from;
  int to;
};

}  // namespace

void validate_material(const Material& m, const std::string& source) {
  if (m.law != "plateau" && m.law != "mohr-brittle") {
    fail(source, "material.law", "unknown bond law '" + m.law + "' (plateau, mohr-brittle)");
  }
  require_in_range(m.cn, ranges::cn, source, "material.cn");
  require_in_range(m.ct, ranges::ct, source, "material.ct");
  require_in_range(m.gamma, ranges::gamma, source, "material.gamma");
  require_in_range(m.mu, ranges::friction, source, "material.mu");
  require_in_range(m.density, ranges::density, source, "material.density");
  require_in_range(m.young, ranges::young, source, "material.young");
  require_in_range(m.poisson, ranges::poisson, source, "material.poisson");
}

void validate_loading(const Loading& l, const std::string& source) {
  require_in_range(l.load_increment, ranges::load_increment, source, "loading.load_increment");
  require_in_range(l.time_step, ranges::time_step, source, "loading.time_step");
  require_in_range(l.platen_friction, ranges::friction, source, "loading.platen_friction");
}

namespace {

using EdgeMap = std::map<std::pair<int, int>, std::vector<EdgeUse>>;  // ordered: deterministic

void validate_generation(const Sample& s, const std::string& source) {
  const Generation& g = s.generation;
  require_in_range(g.eta_target, ranges::eta, source, "generation.eta_target");
  require_in_range(g.eta_measured, ranges::eta_measured, source, "generation.eta_measured");
  require_in_range(g.stretch, ranges::stretch, source, "generation.stretch");
  require_in_range(g.theta_deg, ranges::theta_deg, source, "generation.theta_deg");
  require_in_range(g.configuration, ranges::configuration, source, "generation.configuration");
  require_in_range(g.n_reference, ranges::n_reference, source, "generation.n_reference");
  require_in_range(g.n_cells, ranges::n_cells, source, "generation.n_cells");
  require_in_range(g.lloyd_iterations, ranges::lloyd_iterations, source,
                   "generation.lloyd_iterations");
  require_in_range(g.boundary_segments, ranges::polygon_sides, source,
                   "generation.boundary_segments");
  require_in_range(g.total_bond_length, ranges::bond_length_total, source,
                   "generation.total_bond_length");
  require_in_range(g.reference_bond_length, ranges::bond_length_total, source,
                   "generation.reference_bond_length");
}

void validate_vertices(const Sample& s, const std::string& source) {
  const double radius = 0.5 * s.diameter;
  for (std::size_t i = 0; i < s.vertices.size(); ++i) {
    const Vec2 v = s.vertices[i];
    if (!std::isfinite(v.x) || !std::isfinite(v.y)) {
      fail(source, idx("geometry.vertices", i), "not finite");
    }
    if (norm(v) > radius * (1.0 + 1e-9)) {
      fail(source, idx("geometry.vertices", i), "lies outside the disk of the given diameter");
    }
  }
  if (s.cells.empty()) fail(source, "geometry.cells", "no cells");
}

// Every cell convex, counter-clockwise and of positive area; its edges collected.
EdgeMap validate_cells(const Sample& s, const std::string& source, double& cell_area_sum) {
  const int nv = static_cast<int>(s.vertices.size());
  EdgeMap edges;
  cell_area_sum = 0.0;
  for (std::size_t c = 0; c < s.cells.size(); ++c) {
    const auto& cell = s.cells[c];
    const std::string field = idx("geometry.cells", c);
    if (cell.size() < 3) fail(source, field, "a cell needs at least 3 vertices");
    for (int v : cell) {
      if (v < 0 || v >= nv) fail(source, field, "vertex " + std::to_string(v) + " does not exist");
    }
    const std::vector<Vec2> polygon = cell_polygon(s, static_cast<int>(c));
    const double area = signed_area(polygon);
    if (!(area > 0.0)) fail(source, field, "non-positive area (clockwise or degenerate cell)");
    if (!is_strictly_convex_ccw(polygon)) fail(source, field, "cell is not strictly convex");
    cell_area_sum += area;
    for (std::size_t k = 0; k < cell.size(); ++k) {
      const int a = cell[k];
      const int b = cell[(k + 1) % cell.size()];
      if (a == b) fail(source, field, "repeated vertex");
      edges[{std::min(a, b), std::max(a, b)}].push_back({static_cast<int>(c), a, b});
    }
  }

  return edges;
}

void validate_tiling(const Sample& s, const std::string& source, const EdgeMap& edges,
                     double cell_area_sum) {
  const double radius = 0.5 * s.diameter;
  const Generation& g = s.generation;
  // Tiling: every edge is used once (boundary) or twice in opposite directions (interior);
  // the boundary edges form one closed loop whose area equals the sum of cell areas.
  std::map<std::pair<int, int>, const EdgeUse*> interior;  // (cell_i, cell_j) pairs below
  std::map<int, int> boundary_next;                        // from -> to along the boundary
  for (const auto& [key, uses] : edges) {
    const std::string what = "edge " + std::to_string(key.first) + "-" + std::to_string(key.second);
    if (uses.size() > 2) fail(source, "geometry.cells", what + " is shared by more than two cells");
    if (uses.size() == 2) {
      if (uses[0].from != uses[1].to || uses[0].cell == uses[1].cell) {
        fail(source, "geometry.cells", "cells overlap along " + what);
      }
    } else {
      if (!boundary_next.emplace(uses[0].from, uses[0].to).second) {
        fail(source, "geometry.cells",
             "cells do not tile the disk (boundary branches at vertex " +
                 std::to_string(uses[0].from) + ")");
      }
    }
  }
  if (boundary_next.empty())
    fail(source, "geometry.cells", "cells do not tile the disk (no boundary)");
  std::vector<Vec2> loop;
  const int start = boundary_next.begin()->first;
  int at = start;
  do {
    loop.push_back(s.vertices[at]);
    const auto it = boundary_next.find(at);
    if (it == boundary_next.end() || loop.size() > boundary_next.size()) {
      fail(source, "geometry.cells", "cells do not tile the disk (open boundary)");
    }
    at = it->second;
  } while (at != start);
  if (loop.size() != boundary_next.size()) {
    fail(source, "geometry.cells", "cells do not tile the disk (holes or several pieces)");
  }
  const double boundary_area = signed_area(loop);
  // Non-finite sums (overflowing coordinates) fail too: inf <= inf would pass.
  if (!std::isfinite(boundary_area) || !std::isfinite(cell_area_sum) ||
      !(std::abs(cell_area_sum - boundary_area) <= 1e-9 * boundary_area)) {
    fail(source, "geometry.cells", "cell areas do not sum to the area they enclose (overlap)");
  }
  // The region tiled is the disk: the regular boundary polygon inscribed in the circle.
  const int m = g.boundary_segments;
  const double polygon_area = 0.5 * m * radius * radius * std::sin(2.0 * std::numbers::pi / m);
  if (!std::isfinite(polygon_area) ||
      !(std::abs(boundary_area - polygon_area) <= 1e-9 * polygon_area)) {
    fail(source, "geometry.cells",
         "cells do not tile the disk (area " + std::to_string(boundary_area) + " m^2 instead of " +
             std::to_string(polygon_area) + " m^2)");
  }
}

void validate_bonds(const Sample& s, const std::string& source, const EdgeMap& edges) {
  const int nv = static_cast<int>(s.vertices.size());
  // Bonds: exactly the interior edges, each once, cell_i < cell_j, v0 -> v1 CCW around i.
  const int nc = static_cast<int>(s.cells.size());
  std::map<std::pair<int, int>, int> seen;  // edge -> bond index
  for (std::size_t k = 0; k < s.bonds.size(); ++k) {
    const Bond& b = s.bonds[k];
    const std::string field = idx("geometry.bonds", k);
    for (int c : {b.cell_i, b.cell_j}) {
      if (c < 0 || c >= nc)
        fail(source, field + ".cells", "cell " + std::to_string(c) + " does not exist");
    }
    if (b.cell_i >= b.cell_j) fail(source, field + ".cells", "expected cell_i < cell_j");
    if (b.v0 < 0 || b.v0 >= nv || b.v1 < 0 || b.v1 >= nv) {
      fail(source, field + ".vertices", "vertex does not exist");
    }
    const std::pair<int, int> key{std::min(b.v0, b.v1), std::max(b.v0, b.v1)};
    const auto it = edges.find(key);
    if (it == edges.end() || it->second.size() != 2) {
      fail(source, field, "is not an interior edge shared by two cells");
    }
    const auto& uses = it->second;
    const EdgeUse& ui = uses[0].cell == b.cell_i ? uses[0] : uses[1];
    const EdgeUse& uj = uses[0].cell == b.cell_i ? uses[1] : uses[0];
    if (ui.cell != b.cell_i || uj.cell != b.cell_j) {
      fail(source, field + ".cells", "do not match the cells sharing that edge");
    }
    if (ui.from != b.v0 || ui.to != b.v1) {
      fail(source, field + ".vertices", "must run counter-clockwise around cell_i");
    }
    if (!seen.emplace(key, static_cast<int>(k)).second) fail(source, field, "duplicate bond");
    const Vec2 d = s.vertices[b.v1] - s.vertices[b.v0];
    const double length = norm(d);
    if (!(std::abs(b.length - length) <= 1e-9 * length)) {
      fail(source, field + ".length", "does not match the edge length");
    }
    const Vec2 expected{d.y / length, -d.x / length};  // outward from cell_i
    if (!(norm(b.normal - expected) <= 1e-9)) {
      fail(source, field + ".normal", "is not the unit normal from cell_i to cell_j");
    }
  }
  for (const auto& [key, uses] : edges) {
    if (uses.size() == 2 && !seen.contains(key)) {
      fail(source, "geometry.bonds",
           "interior edge " + std::to_string(key.first) + "-" + std::to_string(key.second) +
               " has no bond");
    }
  }
}

}  // namespace

void validate_sample(const Sample& s, const std::string& source) {
  require_in_range(s.diameter, ranges::diameter, source, "geometry.diameter");
  validate_material(s.material, source);
  validate_loading(s.loading, source);
  validate_generation(s, source);
  validate_vertices(s, source);
  double cell_area_sum = 0.0;
  const EdgeMap edges = validate_cells(s, source, cell_area_sum);
  validate_tiling(s, source, edges, cell_area_sum);
  validate_bonds(s, source, edges);
}
}  // namespace cellbreak::meshes
