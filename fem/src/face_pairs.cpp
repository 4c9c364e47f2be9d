// Face pairing by coordinates (sorted by face midpoint) and the matching of the two sides'
// quadrature points.
#include "face_pairs.hpp"

#include <deal.II/fe/fe_values.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>

#include "cellbreak/meshes/error.hpp"

namespace cellbreak::fem {

using namespace dealii;

namespace {

struct BoundaryFace {
  CellIterator cell;
  unsigned int face;
  Point<2> a;
  Point<2> b;
  Point<2> middle;
};

std::vector<BoundaryFace> boundary_faces(const DoFHandler<2>& dof_handler, double& extent) {
  std::vector<BoundaryFace> faces;
  extent = 0.0;
  for (const auto& cell : dof_handler.active_cell_iterators())
    for (const unsigned int f : cell->face_indices())
      if (cell->face(f)->at_boundary()) {
        const Point<2> a = cell->face(f)->vertex(0);
        const Point<2> b = cell->face(f)->vertex(1);
        faces.push_back({cell, f, a, b, 0.5 * (a + b)});
        extent = std::max({extent, std::abs(a[0]), std::abs(a[1])});
      }
  return faces;
}

struct FaceEnds {
  Point<2> a;
  Point<2> b;
};

bool same_segment(const BoundaryFace& f, const BoundaryFace& g, double tolerance) {
  const bool same = f.a.distance(g.a) <= tolerance && f.b.distance(g.b) <= tolerance;
  const bool reversed = f.a.distance(g.b) <= tolerance && f.b.distance(g.a) <= tolerance;
  return same || reversed;
}

// Pairs the faces on the same segment (either orientation); the others are outer faces.
void pair_faces(const std::vector<BoundaryFace>& faces, const std::vector<meshes::Bond>& bonds,
                double tolerance, GrainBoundaries& boundaries) {
  std::vector<std::size_t> order(faces.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) {
    return faces[i].middle[0] < faces[j].middle[0] ||
           (faces[i].middle[0] == faces[j].middle[0] && faces[i].middle[1] < faces[j].middle[1]);
  });
  std::map<std::pair<int, int>, int> bond_of;
  for (std::size_t b = 0; b < bonds.size(); ++b)
    bond_of[{std::min(bonds[b].cell_i, bonds[b].cell_j),
             std::max(bonds[b].cell_i, bonds[b].cell_j)}] = static_cast<int>(b);
  std::vector<bool> used(faces.size(), false);
  for (std::size_t oi = 0; oi < order.size(); ++oi) {
    const std::size_t i = order[oi];
    if (used[i]) continue;
    for (std::size_t oj = oi + 1; oj < order.size(); ++oj) {
      const std::size_t j = order[oj];
      if (faces[j].middle[0] - faces[i].middle[0] > tolerance) break;
      if (used[j] || faces[i].middle.distance(faces[j].middle) > tolerance) continue;
      if (!same_segment(faces[i], faces[j], tolerance)) continue;
      const int gi = static_cast<int>(faces[i].cell->material_id());
      const int gj = static_cast<int>(faces[j].cell->material_id());
      if (gi == gj) throw std::logic_error("fem: two faces of one grain coincide");
      const auto found = bond_of.find({std::min(gi, gj), std::max(gi, gj)});
      if (found == bond_of.end())
        throw InputError("sample: bonds: cells " + std::to_string(std::min(gi, gj)) + " and " +
                         std::to_string(std::max(gi, gj)) + " share an edge but have no bond");
      const auto& lo = gi < gj ? faces[i] : faces[j];
      const auto& hi = gi < gj ? faces[j] : faces[i];
      boundaries.pairs.push_back({lo.cell, hi.cell, lo.face, hi.face, found->second, {}});
      used[i] = used[j] = true;
      break;
    }
  }
  for (std::size_t i = 0; i < faces.size(); ++i)
    if (!used[i])
      boundaries.outer.push_back({faces[i].cell, faces[i].face, faces[i].middle[1] >= 0 ? 1 : -1});
}

// Quadrature points of the two sides matched by coordinates (a reversed pair lists side 1's
// points in the opposite order); side 0's weights and normals.
void match_points(const Discretisation& d, double tolerance, GrainBoundaries& boundaries,
                  std::vector<Point<2>>& positions) {
  FEFaceValues<2> side0(d.mapping, d.fe, d.face_quadrature,
                        update_quadrature_points | update_JxW_values | update_normal_vectors);
  FEFaceValues<2> side1(d.mapping, d.fe, d.face_quadrature, update_quadrature_points);
  const unsigned int nq = d.face_quadrature.size();
  boundaries.points.per_pair = nq;
  for (auto& pair : boundaries.pairs) {
    side0.reinit(pair.cell0, pair.face0);
    side1.reinit(pair.cell1, pair.face1);
    pair.match.resize(nq);
    for (unsigned int q = 0; q < nq; ++q) {
      unsigned int best = 0;
      double best_distance = std::numeric_limits<double>::max();
      for (unsigned int r = 0; r < nq; ++r) {
        const double distance = side0.quadrature_point(q).distance(side1.quadrature_point(r));
        if (distance < best_distance) {
          best_distance = distance;
          best = r;
        }
      }
      if (best_distance > tolerance)
        throw std::logic_error("fem: interface quadrature points do not coincide");
      pair.match[q] = best;
      boundaries.points.weight.push_back(side0.JxW(q));
      boundaries.points.normal.push_back(side0.normal_vector(q));
      positions.push_back(side0.quadrature_point(q));
    }
  }
  FEFaceValues<2> boundary(d.mapping, d.fe, d.face_quadrature, update_JxW_values);
  for (const auto& face : boundaries.outer) {
    boundary.reinit(face.cell, face.face);
    for (unsigned int q = 0; q < nq; ++q) boundaries.outer_weight.push_back(boundary.JxW(q));
  }
}

// The DEM's bond on the FEM interface: all of a bond's weight at the two ends of its shared
// edge, lc/2 each, none inside. A bond's ends are the face end points that only one of its
// faces has (the edge midpoint and any refinement nodes are shared by two faces). On a
// straight edge with a linear jump this rule is exact, as the trapezoid rule is; what it
// changes is that the edge can only open or break at its two ends, like the DEM's bond.
void lump_weights_at_bond_ends(const std::vector<FaceEnds>& ends,
                               const std::vector<Point<2>>& positions, double tolerance,
                               GrainBoundaries& boundaries) {
  const unsigned int nq = boundaries.points.per_pair;
  std::map<int, std::vector<std::size_t>> pairs_of_bond;
  for (std::size_t i = 0; i < boundaries.pairs.size(); ++i)
    pairs_of_bond[boundaries.pairs[i].bond].push_back(i);
  for (const auto& [bond, pairs] : pairs_of_bond) {
    double length = 0.0;
    std::vector<Point<2>> points;
    for (const std::size_t i : pairs) {
      for (unsigned int q = 0; q < nq; ++q) length += boundaries.points.weight[i * nq + q];
      points.push_back(ends[i].a);
      points.push_back(ends[i].b);
    }
    std::vector<Point<2>> bond_ends;
    for (const Point<2>& p : points) {
      int count = 0;
      for (const Point<2>& o : points) count += p.distance(o) <= tolerance ? 1 : 0;
      if (count == 1) bond_ends.push_back(p);
    }
    if (bond_ends.size() != 2)
      throw std::logic_error("fem: bond " + std::to_string(bond) + " has " +
                             std::to_string(bond_ends.size()) + " ends, not 2");
    for (const std::size_t i : pairs)
      for (unsigned int q = 0; q < nq; ++q) {
        const Point<2>& x = positions[i * nq + q];
        const bool at_end =
            x.distance(bond_ends[0]) <= tolerance || x.distance(bond_ends[1]) <= tolerance;
        boundaries.points.weight[i * nq + q] = at_end ? 0.5 * length : 0.0;
      }
  }
}

}  // namespace

GrainBoundaries find_grain_boundaries(const Discretisation& d,
                                      const std::vector<meshes::Bond>& bonds,
                                      InterfaceWeights weights) {
  double extent = 0.0;
  const std::vector<BoundaryFace> faces = boundary_faces(d.dof_handler, extent);
  // Matched geometrically: same end points (either order) within a tolerance far below
  // any edge length and far above round-off.
  const double tolerance = 1e-9 * std::max(extent, 1e-300);
  GrainBoundaries boundaries;
  pair_faces(faces, bonds, tolerance, boundaries);
  std::vector<Point<2>> positions;
  match_points(d, tolerance, boundaries, positions);
  if (weights == InterfaceWeights::kBondEnds) {
    std::vector<FaceEnds> ends;
    ends.reserve(boundaries.pairs.size());
    for (const auto& pair : boundaries.pairs)
      ends.push_back(
          {pair.cell0->face(pair.face0)->vertex(0), pair.cell0->face(pair.face0)->vertex(1)});
    lump_weights_at_bond_ends(ends, positions, tolerance, boundaries);
  }
  return boundaries;
}

BoundaryExtremes boundary_extremes(const std::vector<OuterFace>& outer) {
  BoundaryExtremes e;
  e.top = -std::numeric_limits<double>::max();
  e.bottom = std::numeric_limits<double>::max();
  double xmin = std::numeric_limits<double>::max();
  double xmax = -std::numeric_limits<double>::max();
  for (const auto& face : outer)
    for (unsigned int v = 0; v < 2; ++v) {
      const unsigned int cv = GeometryInfo<2>::face_to_cell_vertices(face.face, v);
      const Point<2> p = face.cell->vertex(cv);
      e.top = std::max(e.top, p[1]);
      e.bottom = std::min(e.bottom, p[1]);
      if (p[0] < xmin) {
        xmin = p[0];
        e.left_dof = face.cell->vertex_dof_index(cv, 0);
      }
      if (p[0] > xmax) {
        xmax = p[0];
        e.right_dof = face.cell->vertex_dof_index(cv, 0);
      }
    }
  return e;
}

}  // namespace cellbreak::fem
