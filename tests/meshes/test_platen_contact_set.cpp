// Contact points on a cell's boundary as contacts at the sample's vertices (the FEM's platen
// nodes for the limit load, docs/file-formats.md): a point at a vertex is that vertex's, a point
// inside a boundary edge is split between the edge's ends by the lever rule (force and moment
// kept), and interior edges are not boundary edges.
#include <gtest/gtest.h>

#include <stdexcept>

#include "../support/ladder_samples.hpp"
#include "cellbreak/meshes/platen_contact_set.hpp"

namespace cellbreak::meshes {
namespace {

TEST(PlatenContactSet, BoundaryEdgesAreTheEdgesWithoutABond) {
  const Sample s = testing::diamond_chord_sample();
  const auto edges = boundary_edges_by_cell(s);
  ASSERT_EQ(edges.size(), 2u);
  // Cell 0 = {4, 0, 1, 5}: the chord 5 -> 4 is bonded, the other three edges are boundary.
  ASSERT_EQ(edges[0].size(), 3u);
  EXPECT_EQ(edges[0][0].v0, 4);
  EXPECT_EQ(edges[0][0].v1, 0);
  EXPECT_EQ(edges[0][2].v0, 1);
  EXPECT_EQ(edges[0][2].v1, 5);
}

TEST(PlatenContactSet, PointsAtVerticesAndInsideEdgesGoToTheVertices) {
  const Sample s = testing::diamond_chord_sample();
  const double r = 0.5 * s.diameter;
  // Vertex 0 = (0, -r) and vertex 1 = (r, 0) are the ends of cell 0's edge 0 -> 1.
  const Vec2 quarter{0.25 * r, -0.75 * r};  // a quarter of the way from 0 to 1
  const std::vector<PlatenPointForce> points{
      {Platen::kBottom, 0, {0.0, -r}, {0.0, 4.0}},
      {Platen::kBottom, 0, quarter, {0.0, 8.0}},
  };
  const std::vector<PlatenContact> c = contacts_at_vertices(s, points, 1e-12);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0].vertex, 0);
  EXPECT_EQ(c[0].cell, 0);
  EXPECT_DOUBLE_EQ(c[0].force.y, 4.0 + 0.75 * 8.0);
  EXPECT_EQ(c[1].vertex, 1);
  EXPECT_DOUBLE_EQ(c[1].force.y, 0.25 * 8.0);
  EXPECT_EQ(c[1].position.x, s.vertices[1].x);
  // The lever rule keeps the moment about the origin: sum x f_y.
  EXPECT_NEAR(c[0].position.x * c[0].force.y + c[1].position.x * c[1].force.y, quarter.x * 8.0,
              1e-15);
}

TEST(PlatenContactSet, BottomComesFirstThenCellThenVertex) {
  const Sample s = testing::diamond_chord_sample();
  const double r = 0.5 * s.diameter;
  const std::vector<PlatenContact> c = contacts_at_vertices(
      s, {{Platen::kTop, 1, {0.0, r}, {0.0, -1.0}}, {Platen::kBottom, 0, {0.0, -r}, {0.0, 1.0}}},
      1e-12);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0].platen, Platen::kBottom);
  EXPECT_EQ(c[1].platen, Platen::kTop);
  EXPECT_EQ(c[1].vertex, 2);
}

TEST(PlatenContactSet, APointOffTheBoundaryIsAnInconsistency) {
  const Sample s = testing::diamond_chord_sample();
  // The disk's centre lies on the chord, an interior edge: no boundary edge of cell 0 is there.
  EXPECT_THROW(contacts_at_vertices(s, {{Platen::kBottom, 0, {0.0, 0.0}, {0.0, 1.0}}}, 1e-9),
               std::runtime_error);
}

}  // namespace
}  // namespace cellbreak::meshes
