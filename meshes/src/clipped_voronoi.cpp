#include "clipped_voronoi.hpp"

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <cmath>
#include <compare>
#include <map>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>

#include "cellbreak/meshes/geometry.hpp"

namespace cellbreak::meshes::detail {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using VertexBase = CGAL::Triangulation_vertex_base_with_info_2<int, Kernel>;
using FaceBase = CGAL::Triangulation_face_base_with_info_2<int, Kernel>;
using Tds = CGAL::Triangulation_data_structure_2<VertexBase, FaceBase>;
using Delaunay = CGAL::Delaunay_triangulation_2<Kernel, Tds>;

// Ghost seeds on a circle of radius 4 s R: every domain point is within 2 s R of its own
// seed and at least 3 s R from a ghost, so ghosts own no part of the domain, and their
// hull (radius >= 4 s R cos 15 deg) contains every real seed, whose cells are then bounded.
constexpr int kGhosts = 12;

// Symbolic name of a tessellation vertex.
enum PointKind : int {
  kFace = 0,      // circumcentre of Delaunay face a
  kCorner = 1,    // polygon corner a
  kCrossing = 2,  // Voronoi edge of seeds a < b crossing side c
  kSideSide = 3,  // sides a < b (not adjacent): transient, always clipped away
};
struct PointKey {
  int kind = 0;
  int a = 0;
  int b = 0;
  int c = 0;
  auto operator<=>(const PointKey&) const = default;
};

// Support of a cell edge: the bisector of seeds a < b, or side a of the polygon.
struct EdgeLabel {
  bool is_side = false;
  int a = 0;
  int b = 0;
};

struct ClipVertex {
  Vec2 p;     // stretched frame
  Vec2 unit;  // unstretched frame
  PointKey key;
  EdgeLabel edge;  // edge from this vertex to the next
};

using ClipPolygon = std::vector<ClipVertex>;

// Side k runs from corner k to corner k + 1; inside is on its left.
double side_value(const StretchedPolygon& polygon, int k, Vec2 p) {
  const Vec2 q0 = polygon.corners[static_cast<std::size_t>(k)];
  const Vec2 q1 = polygon.corners[static_cast<std::size_t>((k + 1) % polygon.segments)];
  return cross(q1 - q0, p - q0);
}

class ClippedCells {
 public:
  ClippedCells(const std::vector<Vec2>& seeds, const StretchedPolygon& polygon)
      : polygon_(polygon), sites_(seeds) {
    const double ring = 4.0 * std::max(polygon.stretch, 1.0) * polygon.radius;
    for (int g = 0; g < kGhosts; ++g) {
      const double a = 2.0 * std::numbers::pi * (g + 0.5) / kGhosts;
      sites_.push_back({ring * std::cos(a), ring * std::sin(a)});
    }
    std::vector<std::pair<Kernel::Point_2, int>> points;
    points.reserve(sites_.size());
    for (std::size_t i = 0; i < sites_.size(); ++i) {
      points.emplace_back(Kernel::Point_2(sites_[i].x, sites_[i].y), static_cast<int>(i));
    }
    // Range insertion sorts spatially with a locally seeded shuffle: deterministic.
    triangulation_.insert(points.begin(), points.end());
    handles_.assign(sites_.size(), Delaunay::Vertex_handle());
    for (const auto v : triangulation_.finite_vertex_handles()) {
      handles_[static_cast<std::size_t>(v->info())] = v;
    }
    for (std::size_t i = 0; i < seeds.size(); ++i) {
      if (handles_[i] == Delaunay::Vertex_handle()) {
        throw std::logic_error("clipped Voronoi: seed " + std::to_string(i) +
                               " coincides with another seed");
      }
    }
    int id = 0;
    for (const auto f : triangulation_.finite_face_handles()) {
      f->info() = id++;
      const Kernel::Point_2 c =
          CGAL::circumcenter(f->vertex(0)->point(), f->vertex(1)->point(), f->vertex(2)->point());
      circumcentres_.push_back({c.x(), c.y()});
    }
    inscribed_squared_ =
        std::pow(polygon.radius * std::cos(std::numbers::pi / polygon.segments), 2);
  }

  // Voronoi cell of seed i clipped to the domain, counter-clockwise.
  ClipPolygon cell(int i) const {
    const auto h = handles_[static_cast<std::size_t>(i)];
    std::vector<Delaunay::Face_handle> faces;
    auto circulator = triangulation_.incident_faces(h);
    const auto done = circulator;
    do {
      if (triangulation_.is_infinite(circulator)) {
        throw std::logic_error("clipped Voronoi: unbounded cell of seed " + std::to_string(i));
      }
      faces.push_back(circulator);
    } while (++circulator != done);

    ClipPolygon cell;
    cell.reserve(faces.size() + 4);
    for (std::size_t k = 0; k < faces.size(); ++k) {
      const auto f = faces[k];
      const auto g = faces[(k + 1) % faces.size()];
      // The edge between the circumcentres of f and g is dual to the Delaunay edge (i, w),
      // w the vertex f and g share besides i.
      int w = -1;
      for (int corner = 0; corner < 3; ++corner) {
        const auto v = f->vertex(corner);
        if (v != h && g->has_vertex(v)) w = v->info();
      }
      const Vec2 c = circumcentres_[static_cast<std::size_t>(f->info())];
      cell.push_back(
          {c, unstretch(c), {kFace, f->info(), 0, 0}, {false, std::min(i, w), std::max(i, w)}});
    }
    return clip_to_domain(std::move(cell));
  }

 private:
  Vec2 unstretch(Vec2 p) const { return {p.x / polygon_.stretch, p.y}; }

  ClipPolygon clip_to_domain(ClipPolygon cell) const {
    const bool well_inside = std::all_of(cell.begin(), cell.end(), [&](const ClipVertex& v) {
      return v.unit.x * v.unit.x + v.unit.y * v.unit.y < inscribed_squared_ * (1.0 - 1e-9);
    });
    if (well_inside) return cell;
    std::vector<double> sides(cell.size());
    for (int k = 0; k < polygon_.segments && !cell.empty(); ++k) {
      sides.resize(cell.size());
      bool all_inside = true;
      for (std::size_t v = 0; v < cell.size(); ++v) {
        sides[v] = side_value(polygon_, k, cell[v].p);
        all_inside = all_inside && sides[v] >= 0.0;
      }
      if (all_inside) continue;
      // Sutherland-Hodgman against side k; each crossing is named by (edge support, k).
      ClipPolygon clipped;
      clipped.reserve(cell.size() + 2);
      for (std::size_t v = 0; v < cell.size(); ++v) {
        const std::size_t next = (v + 1) % cell.size();
        const bool in_a = sides[v] >= 0.0;
        const bool in_b = sides[next] >= 0.0;
        if (in_a) clipped.push_back(cell[v]);
        if (in_a != in_b) {
          ClipVertex x = crossing(cell[v].edge, k);
          x.edge = in_a ? EdgeLabel{true, k, 0} : cell[v].edge;
          clipped.push_back(x);
        }
      }
      cell = std::move(clipped);
    }
    return cell;
  }

  // The point where the support of `edge` crosses side k, computed from the names only
  // (seeds, corners), never from the current clipped endpoints: both cells along an edge
  // get the same bits.
  ClipVertex crossing(EdgeLabel edge, int k) const {
    const int m = polygon_.segments;
    const auto corner = [&](int j) { return static_cast<std::size_t>((j % m + m) % m); };
    if (edge.is_side) {
      const int other = edge.a;
      int shared = -1;
      if (other == (k + m - 1) % m) shared = k;
      if (other == (k + 1) % m) shared = other;
      if (shared >= 0) {
        return {polygon_.corners[corner(shared)],
                polygon_.unit_corners[corner(shared)],
                {kCorner, shared, 0, 0},
                {}};
      }
      const Vec2 p =
          line_intersection(polygon_.corners[corner(other)], polygon_.corners[corner(other + 1)],
                            polygon_.corners[corner(k)], polygon_.corners[corner(k + 1)]);
      return {p, unstretch(p), {kSideSide, std::min(other, k), std::max(other, k), 0}, {}};
    }
    const Vec2 pa = sites_[static_cast<std::size_t>(edge.a)];
    const Vec2 pb = sites_[static_cast<std::size_t>(edge.b)];
    const Vec2 d = pb - pa;
    const Vec2 mid = 0.5 * (pa + pb);
    const Vec2 q0 = polygon_.corners[corner(k)];
    const Vec2 e = polygon_.corners[corner(k + 1)] - q0;
    const double denominator = dot(e, d);
    const double t = denominator != 0.0 ? dot(mid - q0, d) / denominator : 0.5;
    const Vec2 u0 = polygon_.unit_corners[corner(k)];
    const Vec2 u1 = polygon_.unit_corners[corner(k + 1)];
    return {q0 + t * e, u0 + t * (u1 - u0), {kCrossing, edge.a, edge.b, k}, {}};
  }

  static Vec2 line_intersection(Vec2 a0, Vec2 a1, Vec2 b0, Vec2 b1) {
    const Vec2 da = a1 - a0;
    const Vec2 db = b1 - b0;
    const double denominator = cross(da, db);
    if (denominator == 0.0) return 0.5 * (a0 + b0);
    return a0 + (cross(b0 - a0, db) / denominator) * da;
  }

  const StretchedPolygon& polygon_;
  std::vector<Vec2> sites_;  // seeds, then ghosts
  Delaunay triangulation_;
  std::vector<Delaunay::Vertex_handle> handles_;
  std::vector<Vec2> circumcentres_;  // by face id
  double inscribed_squared_ = 0.0;
};

}  // namespace

StretchedPolygon make_stretched_polygon(double radius, double stretch, int segments) {
  StretchedPolygon polygon;
  polygon.radius = radius;
  polygon.stretch = stretch;
  polygon.segments = segments;
  for (int k = 0; k < segments; ++k) {
    const double a = 2.0 * std::numbers::pi * k / segments;
    const Vec2 u{radius * std::cos(a), radius * std::sin(a)};
    polygon.unit_corners.push_back(u);
    polygon.corners.push_back({stretch * u.x, u.y});
  }
  return polygon;
}

bool strictly_inside_unit_polygon(const StretchedPolygon& polygon, Vec2 p) {
  const int m = polygon.segments;
  for (int k = 0; k < m; ++k) {
    const Vec2 q0 = polygon.unit_corners[static_cast<std::size_t>(k)];
    const Vec2 q1 = polygon.unit_corners[static_cast<std::size_t>((k + 1) % m)];
    if (!(cross(q1 - q0, p - q0) > 0.0)) return false;
  }
  return true;
}

std::vector<Vec2> lloyd_relaxation(std::vector<Vec2> seeds, const StretchedPolygon& polygon,
                                   int iterations) {
  std::vector<Vec2> points;
  for (int iteration = 0; iteration < iterations; ++iteration) {
    const ClippedCells cells(seeds, polygon);
    for (std::size_t i = 0; i < seeds.size(); ++i) {
      const ClipPolygon cell = cells.cell(static_cast<int>(i));
      points.clear();
      for (const ClipVertex& v : cell) points.push_back(v.p);
      // A seed inside the convex domain always keeps a cell of positive area.
      if (points.size() >= 3 && signed_area(points) > 0.0) seeds[i] = centroid(points);
    }
  }
  return seeds;
}

Tessellation clipped_voronoi_tessellation(const std::vector<Vec2>& seeds,
                                          const StretchedPolygon& polygon) {
  const ClippedCells cells(seeds, polygon);
  Tessellation tessellation;
  tessellation.segments = polygon.segments;
  std::map<PointKey, int> index;
  for (std::size_t i = 0; i < seeds.size(); ++i) {
    const ClipPolygon cell = cells.cell(static_cast<int>(i));
    std::vector<int> ids;
    ids.reserve(cell.size());
    for (const ClipVertex& v : cell) {
      const auto [it, inserted] =
          index.emplace(v.key, static_cast<int>(tessellation.vertices.size()));
      if (inserted) {
        tessellation.vertices.push_back(v.unit);
        switch (v.key.kind) {
          case kFace:
            tessellation.kinds.push_back(VertexKind::interior);
            tessellation.segment.push_back(-1);
            break;
          case kCorner:
            tessellation.kinds.push_back(VertexKind::corner);
            tessellation.segment.push_back(v.key.a);
            break;
          case kCrossing:
            tessellation.kinds.push_back(VertexKind::boundary);
            tessellation.segment.push_back(v.key.c);
            break;
          default:
            throw std::logic_error("clipped Voronoi: a side-side crossing survived clipping");
        }
      }
      if (ids.empty() || ids.back() != it->second) ids.push_back(it->second);
    }
    while (ids.size() > 1 && ids.front() == ids.back()) ids.pop_back();
    tessellation.cells.push_back(std::move(ids));
  }
  return tessellation;
}

}  // namespace cellbreak::meshes::detail
