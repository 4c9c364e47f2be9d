// The limit-load LP against limit loads proved by hand (docs/verification-ladder.md, both
// theorems of limit analysis), the unbounded and bad-input cases, and the mechanism's
// consistency (its dissipation equals the load's work rate: LP duality).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "cellbreak/limit/contact_set.hpp"
#include "cellbreak/limit/limit_load.hpp"
#include "cellbreak/meshes/error.hpp"
#include "cellbreak/meshes/sample_generator.hpp"
#include "hand_made_samples.hpp"
#include "ladder_samples.hpp"

namespace cellbreak::limit {
namespace {

// The reference path's answer (dual simplex) is a vertex of the polytope, computed by an LU solve
// of the basis: it is the hand value to CLP's feasibility tolerance (1e-9 of Cn d), so the tests
// ask 1e-9 relative. The fast path (interior point, no crossover) is exact to its
// complementarity gap: each hand problem holds it to the reference within 1e-8.
constexpr double kExact = 1e-9;
constexpr double kInteriorPoint = 1e-8;

// The reference path's solution, after checking the fast path's against it (status, load, and
// the mechanism's dissipation against the load).
LimitSolution solve_both(const meshes::Sample& s, LimitProblem p, const std::string& what) {
  p.algorithm = LpAlgorithm::kBarrier;
  const LimitSolution fast = solve_limit_load(s, p, what);
  p.algorithm = LpAlgorithm::kDualSimplex;
  const LimitSolution reference = solve_limit_load(s, p, what);
  EXPECT_EQ(fast.status, reference.status) << what;
  if (reference.status == LimitStatus::kOptimal && fast.status == LimitStatus::kOptimal) {
    EXPECT_NEAR(fast.load / reference.load, 1.0, kInteriorPoint) << what;
    double d = 0.0;
    for (std::size_t k = 0; k < fast.points.size(); ++k) {
      d -=
          fast.points[k].f_n * fast.motion[k].opening + fast.points[k].f_t * fast.motion[k].sliding;
    }
    EXPECT_NEAR(d / fast.load, 1.0, kInteriorPoint) << what;
  }
  return reference;
}

meshes::Material plateau_material(double ct_over_cn = 1.0) {
  meshes::Material m;
  m.ct = ct_over_cn * m.cn;
  return m;
}

// The mechanism's dissipation -sum(f . rate) over the bond points: equals the load factor for
// the mechanism normalised to a unit work rate of the reference load.
double dissipation(const LimitSolution& s) {
  double d = 0.0;
  for (std::size_t k = 0; k < s.points.size(); ++k) {
    d -= s.points[k].f_n * s.motion[k].opening + s.points[k].f_t * s.motion[k].sliding;
  }
  return d;
}

// Two squares of side L side by side (bond along x = 0, normal +x), loaded at the points given.
LimitSolution two_cells(double side, meshes::Vec2 load_point, meshes::Vec2 direction,
                        const meshes::Material& material) {
  meshes::Sample s = testing::strip_sample({side, side}, side);
  s.material = material;
  LimitProblem p;
  p.platen_load = false;
  p.cell_loads = {{1, load_point, direction.x, direction.y, 0.0},
                  {0, load_point, -direction.x, -direction.y, 0.0}};
  return solve_both(s, p, "two cells");
}

TEST(LimitLoad, OneBondPulledCarriesCnTimesItsLength) {
  const double side = 5e-3;
  const meshes::Material m = plateau_material();
  // Loads at the bond's middle, along its normal: a pure pull.
  const LimitSolution s = two_cells(side, {0.0, 0.0}, {1.0, 0.0}, m);
  ASSERT_EQ(s.status, LimitStatus::kOptimal);
  EXPECT_NEAR(s.load / (m.cn * side), 1.0, kExact);
  // The mechanism is an opening. It is not unique (both points at the tensile cap: the uniform
  // opening and the hinge about either end dissipate alike), so what is asserted holds for
  // every optimal one: a point moves only by opening, none slides or closes, and the
  // dissipation is the load.
  ASSERT_EQ(s.motion.size(), 2u);
  int moving = 0;
  for (const PointMotion& pm : s.motion) {
    if (!pm.moves) continue;
    ++moving;
    EXPECT_GT(pm.opening, 0.0);
    EXPECT_NEAR(pm.sliding, 0.0, 1e-9 * pm.opening);
  }
  EXPECT_GE(moving, 1);
  EXPECT_NEAR(dissipation(s) / s.load, 1.0, kExact);
}

TEST(LimitLoad, OneBondShearedWithoutMomentCarriesCtTimesItsLength) {
  const double side = 5e-3;
  const meshes::Material m = plateau_material(0.5);
  // Loads along the bond at its middle: shear without a moment on the bond.
  const LimitSolution s = two_cells(side, {0.0, 0.0}, {0.0, 1.0}, m);
  ASSERT_EQ(s.status, LimitStatus::kOptimal);
  EXPECT_NEAR(s.load / (m.ct * side), 1.0, kExact);
  for (const PointMotion& pm : s.motion) {
    EXPECT_TRUE(pm.moves);
    EXPECT_NEAR(pm.opening, 0.0, 1e-9 * std::abs(pm.sliding));
  }
  EXPECT_NEAR(dissipation(s) / s.load, 1.0, kExact);
}

// The bond pressed and sheared at once: on cell 1 the load (-k, 1) per unit factor at the bond's
// middle (compression k, shear 1). Intact plateau caps: the shear cap alone, Ct l, whatever k.
// With the broken state's friction joined in, each point carries |f_t| <= Ct l/2 + mu (f_n + Cn
// l/2), so lambda = Ct l + mu (k lambda + Cn l): lambda = (Ct + mu Cn) l / (1 - mu k), unbounded
// from mu k = 1 (friction locks).
LimitSolution pressed_and_sheared(double k, const meshes::Material& m, bool broken_friction) {
  const double side = 5e-3;
  meshes::Sample s = testing::strip_sample({side, side}, side);
  s.material = m;
  LimitProblem p;
  p.platen_load = false;
  p.broken_friction = broken_friction;
  p.cell_loads = {{1, {0.0, 0.0}, -k, 1.0, 0.0}, {0, {0.0, 0.0}, k, -1.0, 0.0}};
  return solve_both(s, p, "pressed and sheared");
}

TEST(LimitLoad, BrokenFrictionJoinsTheCoulombConeToTheIntactCaps) {
  const double side = 5e-3;
  meshes::Material m = plateau_material(0.5);
  m.mu = 0.4;
  for (const double k : {0.0, 1.0, 2.0}) {
    const LimitSolution intact = pressed_and_sheared(k, m, false);
    ASSERT_EQ(intact.status, LimitStatus::kOptimal);
    EXPECT_NEAR(intact.load / (m.ct * side), 1.0, kExact) << k;
    const LimitSolution any = pressed_and_sheared(k, m, true);
    ASSERT_EQ(any.status, LimitStatus::kOptimal);
    EXPECT_NEAR(any.load / ((m.ct + m.mu * m.cn) * side / (1.0 - m.mu * k)), 1.0, kExact) << k;
    EXPECT_NEAR(dissipation(any) / any.load, 1.0, kExact) << k;
  }
  EXPECT_EQ(pressed_and_sheared(1.0 / m.mu + 0.5, m, true).status, LimitStatus::kUnbounded);
  // mohr-brittle (cone of slope s = Ct/Cn from the tensile cap): with mu > s the broken cone
  // widens it to slope mu from the same apex, lambda = mu Cn l / (1 - mu k); with mu <= s it
  // lies inside and changes nothing.
  m.law = "mohr-brittle";
  m.ct = 0.2 * m.cn;
  const double k = 1.0;
  const LimitSolution intact = pressed_and_sheared(k, m, false);
  ASSERT_EQ(intact.status, LimitStatus::kOptimal);
  EXPECT_NEAR(intact.load / (0.2 * m.cn * side / (1.0 - 0.2 * k)), 1.0, kExact);
  const LimitSolution any = pressed_and_sheared(k, m, true);
  ASSERT_EQ(any.status, LimitStatus::kOptimal);
  EXPECT_NEAR(any.load / (m.mu * m.cn * side / (1.0 - m.mu * k)), 1.0, kExact);
  m.mu = 0.1;
  EXPECT_NEAR(pressed_and_sheared(k, m, true).load / intact.load, 1.0, kExact);
}

// Rungs 1 and 2: the column of three squares, end cells loaded at their centroids.
LimitSolution column(double side, const meshes::Material& m, bool shear) {
  const meshes::Sample s = testing::dem_column_sample(side, m);
  LimitProblem p;
  p.platen_load = false;
  const meshes::Vec2 c0{0.5 * side, 0.5 * side}, c2{0.5 * side, 2.5 * side};
  if (shear) {
    p.cell_loads = {{2, c2, 1.0, 0.0, side}, {0, c0, -1.0, 0.0, side}};
  } else {
    p.cell_loads = {{2, c2, 0.0, 1.0, 0.0}, {0, c0, 0.0, -1.0, 0.0}};
  }
  return solve_both(s, p, "column");
}

TEST(LimitLoad, LadderColumnInTensionCarriesCnL) {
  const double side = 5e-3;
  const meshes::Material m = plateau_material();
  const LimitSolution s = column(side, m, false);
  ASSERT_EQ(s.status, LimitStatus::kOptimal);
  EXPECT_NEAR(s.load / (m.cn * side), 1.0, kExact);
  EXPECT_NEAR(dissipation(s) / s.load, 1.0, kExact);
}

TEST(LimitLoad, LadderColumnInShearWithEndMomentsCarriesCtL) {
  const double side = 5e-3;
  const meshes::Material m = plateau_material(0.5);
  const LimitSolution s = column(side, m, true);
  ASSERT_EQ(s.status, LimitStatus::kOptimal);
  EXPECT_NEAR(s.load / (m.ct * side), 1.0, kExact);
  EXPECT_NEAR(dissipation(s) / s.load, 1.0, kExact);
}

TEST(LimitLoad, LadderChordBetweenThePlatensCarriesFiveThirdsCtD) {
  const meshes::Sample s = testing::diamond_chord_sample();
  LimitProblem p;
  p.contacts = initial_contacts(s, 1e-6 * s.diameter);
  ASSERT_EQ(p.contacts.size(), 2u);  // one tip on each platen
  EXPECT_EQ(p.contacts[0].platen, meshes::Platen::kBottom);
  EXPECT_EQ(p.contacts[0].vertex, 0);
  EXPECT_EQ(p.contacts[1].vertex, 2);
  p.platen_friction = 0.0;
  const LimitSolution sol = solve_both(s, p, "chord");
  ASSERT_EQ(sol.status, LimitStatus::kOptimal);
  EXPECT_NEAR(sol.load / testing::diamond_chord_strength(s), 1.0, kExact);
  EXPECT_NEAR(sol.load / (s.material.ct * s.diameter), 5.0 / 3.0, kExact);
  // The mechanism: the chord slides; the top platen approaches at unit speed.
  for (const PointMotion& pm : sol.motion) {
    EXPECT_TRUE(pm.moves);
    EXPECT_NEAR(pm.opening, 0.0, 1e-9 * std::abs(pm.sliding));
  }
  EXPECT_NEAR(dissipation(sol) / sol.load, 1.0, kExact);
}

TEST(LimitLoad, MohrBrittleChordSlidesOnItsShiftedCone) {
  // |f_t| <= (Ct/Cn)(f_n + Cn l) per chord: with Ct = Cn / 4 and tan(alpha) = 1/2,
  // F (sin a - cos a / 4) = Ct l, l = 2 R sqrt(5) / 3, so F = (10/3) Ct d.
  meshes::Sample s = testing::diamond_chord_sample();
  s.material.law = "mohr-brittle";
  s.material.ct = 0.25 * s.material.cn;
  LimitProblem p;
  p.contacts = initial_contacts(s, 1e-6 * s.diameter);
  const LimitSolution sol = solve_both(s, p, "chord");
  ASSERT_EQ(sol.status, LimitStatus::kOptimal);
  EXPECT_NEAR(sol.load / (s.material.ct * s.diameter), 10.0 / 3.0, kExact);
  // With Ct = Cn the cone's slope exceeds tan(alpha): the compression across the chord grows
  // faster than the shear it must carry, and no load breaks it.
  s.material.ct = s.material.cn;
  EXPECT_EQ(solve_both(s, p, "chord").status, LimitStatus::kUnbounded);
}

TEST(LimitLoad, ColumnsOfCellsBetweenThePlatensCarryAnyCompression) {
  // Three squares side by side, each touching both platens with its two bottom and two top
  // corners: each is a column in compression, which the law never caps.
  const meshes::Sample s = testing::strip_sample({1e-2, 1e-2, 1e-2}, 1e-2);
  LimitProblem p;
  p.contacts = initial_contacts(s, 1e-6 * s.diameter);
  EXPECT_EQ(p.contacts.size(), 12u);  // 4 bottom and 4 top corners, inner ones on two cells
  p.platen_friction = 0.4;
  EXPECT_EQ(solve_both(s, p, "strip").status, LimitStatus::kUnbounded);
}

TEST(LimitLoad, PlatenFrictionNeverLowersTheLimit) {
  // Friction adds admissible platen forces: the limit with mu > 0 is at least the frictionless
  // one (on the chord, friction lets each tip take a horizontal force).
  const meshes::Sample s = testing::diamond_chord_sample();
  LimitProblem p;
  p.contacts = initial_contacts(s, 1e-6 * s.diameter);
  const double frictionless = solve_both(s, p, "chord").load;
  p.platen_friction = 0.4;
  const LimitSolution with = solve_both(s, p, "chord");
  if (with.status == LimitStatus::kOptimal) {
    EXPECT_GE(with.load, frictionless * (1 - kExact));
  } else {
    EXPECT_EQ(with.status, LimitStatus::kUnbounded);
  }
}

TEST(LimitLoad, BadProblemsAreInputErrors) {
  meshes::Sample s = testing::diamond_chord_sample();
  LimitProblem p;
  // An empty contact set.
  EXPECT_THROW(solve_limit_load(s, p, "chord"), InputError);
  // A contact at a vertex that is not on its cell's boundary (vertex 4 is a chord end, on the
  // boundary; vertex 2 is not a vertex of cell 0).
  p.contacts = {{meshes::Platen::kBottom, 0, 0}, {meshes::Platen::kTop, 0, 2}};
  EXPECT_THROW(solve_limit_load(s, p, "chord"), InputError);
  // Only one platen.
  p.contacts = {{meshes::Platen::kBottom, 0, 0}};
  EXPECT_THROW(solve_limit_load(s, p, "chord"), InputError);
  // A sample without bonds.
  p.contacts = initial_contacts(s, 1e-6 * s.diameter);
  s.bonds.clear();
  EXPECT_THROW(solve_limit_load(s, p, "chord"), InputError);
}

// The fast path (interior point) against the plain one (dual simplex) on a
// generated disk, both laws: the same status and limit load.
TEST(LimitLoad, BarrierWithCrossoverGivesTheDualSimplexAnswer) {
  meshes::GeneratorParameters g;
  g.n_reference = 100;
  for (const char* law : {"plateau", "mohr-brittle"}) {
    g.material.law = law;
    const meshes::Sample s = meshes::generate_sample(g);
    LimitProblem p;
    p.contacts = initial_contacts(s, kDefaultContactGapOverDiameter * s.diameter);
    p.platen_friction = s.loading.platen_friction;
    p.algorithm = LpAlgorithm::kDualSimplex;
    const LimitSolution simplex = solve_limit_load(s, p, "disk");
    p.algorithm = LpAlgorithm::kBarrier;
    const LimitSolution barrier = solve_limit_load(s, p, "disk");
    ASSERT_EQ(simplex.status, barrier.status) << law;
    if (simplex.status != LimitStatus::kOptimal) continue;
    // CLP's feasibility tolerance is 1e-9 of Cn d: both vertices are optimal within it.
    EXPECT_NEAR(barrier.load / simplex.load, 1.0, 1e-8) << law;
    EXPECT_NEAR(dissipation(barrier) / barrier.load, 1.0, 1e-8) << law;
    std::printf("[ figures  ] %s: limit sigma_yy/Cn %.9f (simplex) %.9f (barrier)\n", law,
                simplex.load / (s.material.cn * s.diameter),
                barrier.load / (s.material.cn * s.diameter));
  }
}

TEST(ContactSet, InteriorVerticesAreNotBoundaryVertices) {
  const meshes::Sample s = testing::two_by_two_sample();
  const auto boundary = boundary_vertices_by_cell(s);
  // The centre vertex (4) is shared by the four cells and lies on no boundary edge.
  for (const auto& list : boundary) {
    EXPECT_EQ(std::count(list.begin(), list.end(), 4), 0);
    EXPECT_EQ(list.size(), 3u);  // a corner and the two edge midpoints of the square
  }
}

}  // namespace
}  // namespace cellbreak::limit
