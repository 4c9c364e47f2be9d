// The accelerations of the NLGS (nlgs.hpp): the Anderson mixer alone (anderson_mixing.hpp) on
// a linear fixed point, where mixing with a full history is GMRES and so exact in dimension + 1
// steps; then the NLGS on a bonded chain pulled at one end, the problem on which Gauss-Seidel
// is slowest (the pull crosses one cell per sweep and comes back reflected), and on a bonded
// grid whose top row is pulled: plain, mixed and conjugate sweeps must reach the closed-form
// solution (every cell at rest, every cut through the chain or grid carrying the pulled cells'
// momentum), the accelerated ones in fewer sweeps, and the same bits on one or two threads.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <stdexcept>
#include <utility>
#include <vector>

#include "cellbreak/dem/anderson_mixing.hpp"
#include "cellbreak/dem/nlgs.hpp"
#include "cellbreak/dem/simulation.hpp"
#include "cellbreak/dem/sweep_pool.hpp"

namespace cellbreak::dem {
namespace {

// x <- A x + b with A of spectral radius 0.99: the plain iteration gains 1 % per step.
std::array<double, 3> linear_map(const std::array<double, 3>& x) {
  const double a[3][3] = {{0.99, 0.0, 0.0}, {0.0, 0.6, 0.2}, {0.0, -0.2, 0.5}};
  const double b[3] = {1.0, 2.0, -1.0};
  std::array<double, 3> y{};
  for (int i = 0; i < 3; ++i) {
    y[i] = b[i];
    for (int j = 0; j < 3; ++j) y[i] += a[i][j] * x[j];
  }
  return y;
}

TEST(AndersonMixing, SolvesALinearFixedPointInDimensionPlusOneSteps) {
  // The fixed point x* = (I - A)^-1 b.
  std::array<double, 3> exact{};
  for (int k = 0; k < 100000; ++k) exact = linear_map(exact);
  AndersonMixer mixer(5, 3);
  std::array<double, 3> x{}, plain{};
  for (int k = 0; k < 6; ++k) {
    std::array<double, 3> g = linear_map(x);
    mixer.mix(x, g);
    x = g;
    plain = linear_map(plain);
  }
  double error = 0.0, plain_error = 0.0;
  for (int i = 0; i < 3; ++i) {
    error = std::max(error, std::abs(x[i] - exact[i]));
    plain_error = std::max(plain_error, std::abs(plain[i] - exact[i]));
  }
  EXPECT_LT(error, 1e-9 * std::abs(exact[0]));
  EXPECT_GT(plain_error, 0.5 * std::abs(exact[0]));  // 6 plain steps: still 94 % off
}

TEST(AndersonMixing, ChunkedPhasesGiveTheWholeVectorsMixToRoundOff) {
  // The same linear fixed point mixed as one vector and as three uneven chunks (1, 0 and 2
  // components: an empty chunk is the NLGS's empty tail): the chunks only change the order in
  // which the dot products are added.
  AndersonMixer whole(5, 3), chunked(5, 3, 3);
  std::array<double, 3> x{}, y{};
  const std::size_t cut[4] = {0, 1, 1, 3};
  for (int k = 0; k < 6; ++k) {
    std::array<double, 3> g = linear_map(x), h = linear_map(y);
    const bool mixed = whole.mix(x, g);
    for (int c = 0; c < 3; ++c) chunked.accumulate(c, cut[c], cut[c + 1], y, h);
    ASSERT_EQ(chunked.solve(), mixed) << "step " << k;
    if (mixed) {
      for (int c = 2; c >= 0; --c) chunked.correct(cut[c], cut[c + 1], h);  // any order
    }
    x = g;
    y = h;
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(y[i], x[i], 1e-12 * std::abs(x[0])) << "step " << k;
  }
}

TEST(AndersonMixing, NoHistoryLeavesTheIterateAndResetForgets) {
  AndersonMixer mixer(3, 2);
  std::array<double, 2> x{1.0, 1.0}, g{2.0, 3.0};
  EXPECT_FALSE(mixer.mix(x, g));  // the first pair: nothing to mix with
  EXPECT_EQ(g[0], 2.0);
  EXPECT_EQ(g[1], 3.0);
  std::array<double, 2> x2 = g, g2{2.5, 3.5};
  EXPECT_TRUE(mixer.mix(x2, g2));
  mixer.reset();
  std::array<double, 2> g3{4.0, 5.0};
  EXPECT_FALSE(mixer.mix(g2, g3));
  EXPECT_EQ(g3[0], 4.0);
  EXPECT_THROW(AndersonMixer(0, 2), std::invalid_argument);
  EXPECT_THROW(AndersonMixer(17, 2), std::invalid_argument);
}

// A chain of n unit square cells (unit mass and inertia 1/6) along x, cell 0 fixed, each
// pair glued by a plateau bond at the two corners of their shared edge (caps far above the
// loads: every point sticks), the last cell with a free velocity of 1 m/s along x. The
// end-of-step state: every cell at rest, and each bond's two points together carry the
// pulled cell's momentum, 1 N s, as a tension along the chain.
struct Chain {
  std::vector<Interaction> records;
  std::vector<SweepBody> bodies;
  std::vector<int> part_end;
};

void hold(Bodies& b, std::size_t i) {
  b.inv_mass_x[i] = b.inv_mass_y[i] = b.inv_inertia[i] = 0.0;
}

// n unit cells (mass 1, inverse inertia 6: a unit square) at rest at the origin, then the two
// platens, held (infinite mass).
Bodies unit_cells(int n) {
  Bodies b;
  b.n_cells = n;
  const auto size = static_cast<std::size_t>(n + 2);
  b.x.assign(size, 0.0);
  b.y.assign(size, 0.0);
  b.vx.assign(size, 0.0);
  b.vy.assign(size, 0.0);
  b.omega.assign(size, 0.0);
  b.inv_mass_x.assign(size, 1.0);
  b.inv_mass_y.assign(size, 1.0);
  b.inv_inertia.assign(size, 6.0);
  for (const std::size_t i : {size - 2, size - 1}) hold(b, i);
  return b;
}

Chain pulled_chain(int n, bool two_parts) {
  Bodies b = unit_cells(n);
  for (int i = 0; i < n; ++i) b.x[i] = i;
  hold(b, 0);
  Chain c;
  for (int i = 0; i + 1 < n; ++i) {
    for (const double side : {-0.5, 0.5}) {
      Interaction k;
      k.a = k.sa = i;
      k.b = k.sb = i + 1;
      k.law = PointLaw::kPlateauBond;
      k.nx = 1.0;
      k.ny = 0.0;
      k.px = i + 0.5;
      k.py = side;
      k.cap_n = k.cap_t = 1e6;
      prepare_interaction(k, b, b.x, b.y);
      c.records.push_back(k);
    }
  }
  if (two_parts) {
    // Bonds 0 .. n/2-2 touch cells 0 .. n/2-1 only, bonds n/2 .. n-2 cells n/2 .. n-1: two
    // independent parts; the bond between cells n/2-1 and n/2 is the serial tail.
    std::vector<Interaction> ordered;
    const int middle = n / 2 - 1;
    for (const Interaction& k : c.records) {
      if (k.a < middle) ordered.push_back(k);
    }
    c.part_end.push_back(static_cast<int>(ordered.size()));
    for (const Interaction& k : c.records) {
      if (k.a > middle) ordered.push_back(k);
    }
    c.part_end.push_back(static_cast<int>(ordered.size()));
    for (const Interaction& k : c.records) {
      if (k.a == middle) ordered.push_back(k);
    }
    c.records = ordered;
  }
  c.bodies = sweep_bodies(b);
  c.bodies[n - 1].vx = 1.0;
  return c;
}

void expect_closed_form(const Chain& c, int n, const char* what) {
  SCOPED_TRACE(what);
  for (int i = 0; i < n; ++i) {
    EXPECT_NEAR(c.bodies[i].vx, 0.0, 1e-6) << "cell " << i;
    EXPECT_NEAR(c.bodies[i].vy, 0.0, 1e-6) << "cell " << i;
  }
  // Two points per bond make the chain hyperstatic: statics fixes each bond's resultant,
  // not how its two points share it.
  std::vector<double> r_n(n - 1, 0.0), r_t(n - 1, 0.0);
  for (const Interaction& k : c.records) {
    r_n[k.a] += k.r_n;
    r_t[k.a] += k.r_t;
    EXPECT_EQ(k.regime, LocalRegime::kStick);
  }
  for (int i = 0; i + 1 < n; ++i) {
    EXPECT_NEAR(r_n[i], -1.0, 1e-6) << "bond between " << i << " and " << i + 1;  // tension
    EXPECT_NEAR(r_t[i], 0.0, 1e-6) << "bond between " << i << " and " << i + 1;
  }
}

// The pulled chain solved with plain sweeps and with `acceleration` from the same start: both
// must reach the closed form. Returns the two solves' figures.
std::pair<NlgsStats, NlgsStats> solve_chain_plain_and(NlgsAcceleration acceleration, int n) {
  NlgsSettings plain{
      .tolerance = 1e-10, .max_iterations = 200000, .acceleration = NlgsAcceleration::kNone};
  NlgsSettings accelerated = plain;
  accelerated.acceleration = acceleration;
  Chain a = pulled_chain(n, false), b = pulled_chain(n, false);
  const NlgsStats sa = solve_nlgs(a.records, a.bodies, a.part_end, plain);
  const NlgsStats sb = solve_nlgs(b.records, b.bodies, b.part_end, accelerated);
  EXPECT_TRUE(sa.converged);
  EXPECT_TRUE(sb.converged);
  expect_closed_form(a, n, "plain");
  expect_closed_form(b, n, to_string(acceleration));
  return {sa, sb};
}

// The chain in two parts solved with `acceleration` on one thread and on two: the same
// iterations, residual, impulses and velocities, and the closed form. Returns the figures.
NlgsStats expect_the_same_bits_on_one_or_two_threads(NlgsAcceleration acceleration, int n) {
  const NlgsSettings settings{
      .tolerance = 1e-10, .max_iterations = 200000, .acceleration = acceleration};
  Chain one = pulled_chain(n, true), two = pulled_chain(n, true);
  SweepPool pool(2);
  const NlgsStats s1 = solve_nlgs(one.records, one.bodies, one.part_end, settings, nullptr);
  const NlgsStats s2 = solve_nlgs(two.records, two.bodies, two.part_end, settings, &pool);
  EXPECT_TRUE(s1.converged);
  EXPECT_EQ(s1.iterations, s2.iterations);
  EXPECT_EQ(s1.residual, s2.residual);
  for (std::size_t k = 0; k < one.records.size(); ++k) {
    EXPECT_EQ(one.records[k].r_n, two.records[k].r_n);
    EXPECT_EQ(one.records[k].r_t, two.records[k].r_t);
  }
  for (int i = 0; i < n; ++i) EXPECT_EQ(one.bodies[i].vx, two.bodies[i].vx);
  expect_closed_form(one, n, "two parts");
  return s1;
}

TEST(AndersonMixing, NlgsOnAPulledChainReachesTheClosedFormInFewerSweeps) {
  // Measured: 77 517 sweeps plain, 146 mixed. At a 1e-8 tolerance the plain sweeps stop
  // after 48 392 sweeps still more than 1e-6 off the closed form: on this chain a small
  // change per sweep is not a small error.
  const int n = 12;
  const auto [plain, mixed] = solve_chain_plain_and(NlgsAcceleration::kAnderson, n);
  std::printf("[ figures  ] pulled chain of %d cells: %d sweeps plain (%g), %d mixed (%d mixes)\n",
              n, plain.iterations, plain.residual, mixed.iterations, mixed.mixed_iterations);
  EXPECT_EQ(plain.mixed_iterations, 0);
  EXPECT_GT(mixed.mixed_iterations, 0);
  EXPECT_LT(mixed.iterations, plain.iterations / 10);
}

TEST(AndersonMixing, MixedNlgsGivesTheSameBitsOnOneOrTwoThreads) {
  EXPECT_GT(
      expect_the_same_bits_on_one_or_two_threads(NlgsAcceleration::kAnderson, 12).mixed_iterations,
      0);
}

TEST(ConjugateSweeps, AreThePlateauLawsDefaultAndTheMixingTheBrittleLaws) {
  SimulationSettings s;
  s.law = BondLaw::kPlateau;
  EXPECT_EQ(acceleration_for(s), NlgsAcceleration::kConjugate);
  s.law = BondLaw::kMohrBrittle;
  EXPECT_EQ(acceleration_for(s), NlgsAcceleration::kAnderson);
  s.acceleration = NlgsAcceleration::kConjugate;  // given: it wins over the law's
  EXPECT_EQ(acceleration_for(s), NlgsAcceleration::kConjugate);
}

TEST(ConjugateSweeps, NlgsOnAPulledChainReachesTheClosedFormInFewerSweeps) {
  const int n = 12;
  const auto [plain, conjugate] = solve_chain_plain_and(NlgsAcceleration::kConjugate, n);
  std::printf(
      "[ figures  ] pulled chain of %d cells: %d sweeps plain, %d conjugate (%d restarts)\n", n,
      plain.iterations, conjugate.iterations, conjugate.conjugate_restarts);
  EXPECT_EQ(plain.conjugate_restarts, 0);
  EXPECT_EQ(conjugate.mixed_iterations, 0);
  EXPECT_LT(conjugate.iterations, plain.iterations / 10);
}

TEST(ConjugateSweeps, GiveTheSameBitsOnOneOrTwoThreads) {
  EXPECT_EQ(
      expect_the_same_bits_on_one_or_two_threads(NlgsAcceleration::kConjugate, 12).mixed_iterations,
      0);
}

// A grid of `side` x `side` unit cells, each bonded
// to its right and upper neighbours by two points at the ends of the shared edge; the bottom
// row is held (infinite mass) and every cell of the top row moves up at 1 m/s. Four neighbours
// and two points per bond make the grid hyperstatic: statics fixes what crosses a cut, not how
// the bonds of the cut share it.
Chain pulled_grid(int side) {
  const int n = side * side;
  Bodies b = unit_cells(n);
  for (int i = 0; i < n; ++i) {
    b.x[i] = i % side;
    b.y[i] = i / side;
    if (i < side) hold(b, static_cast<std::size_t>(i));
  }
  Chain c;
  auto bond = [&](int i, int j, double nx, double ny) {
    for (const double side_of_edge : {-0.5, 0.5}) {
      Interaction k;
      k.a = k.sa = i;
      k.b = k.sb = j;
      k.law = PointLaw::kPlateauBond;
      k.nx = nx;
      k.ny = ny;
      k.px = b.x[i] + 0.5 * nx - side_of_edge * ny;
      k.py = b.y[i] + 0.5 * ny + side_of_edge * nx;
      k.cap_n = k.cap_t = 1e6;
      prepare_interaction(k, b, b.x, b.y);
      c.records.push_back(k);
    }
  };
  for (int i = 0; i < n; ++i) {
    const int column = i % side, row = i / side;
    if (column + 1 < side && row > 0) bond(i, i + 1, 1.0, 0.0);  // the held row has no bonds
    if (row + 1 < side) bond(i, i + side, 0.0, 1.0);
  }
  c.bodies = sweep_bodies(b);
  for (int i = n - side; i < n; ++i) c.bodies[i].vy = 1.0;
  return c;
}

void expect_grid_closed_form(const Chain& c, int side, const char* what) {
  SCOPED_TRACE(what);
  for (int i = 0; i < side * side; ++i) {
    EXPECT_NEAR(c.bodies[i].vx, 0.0, 1e-6) << "cell " << i;
    EXPECT_NEAR(c.bodies[i].vy, 0.0, 1e-6) << "cell " << i;
    EXPECT_NEAR(c.bodies[i].omega, 0.0, 1e-6) << "cell " << i;
  }
  // The cut between rows j and j + 1 carries the top row's momentum, side N s, as a tension.
  std::vector<double> r_n(side - 1, 0.0), r_t(side - 1, 0.0);
  for (const Interaction& k : c.records) {
    EXPECT_EQ(k.regime, LocalRegime::kStick);
    if (k.ny == 1.0) {
      r_n[k.a / side] += k.r_n;
      r_t[k.a / side] += k.r_t;
    }
  }
  for (int j = 0; j + 1 < side; ++j) {
    EXPECT_NEAR(r_n[j], -side, 1e-6) << "cut above row " << j;
    EXPECT_NEAR(r_t[j], 0.0, 1e-6) << "cut above row " << j;
  }
}

TEST(ConjugateSweeps, NlgsOnAPulledGridReachesTheClosedFormInFewerSweeps) {
  const int side = 8;
  NlgsSettings settings{.tolerance = 1e-10, .max_iterations = 200000};
  int sweeps[3] = {0, 0, 0};
  const NlgsAcceleration all[3] = {NlgsAcceleration::kNone, NlgsAcceleration::kAnderson,
                                   NlgsAcceleration::kConjugate};
  for (int m = 0; m < 3; ++m) {
    settings.acceleration = all[m];
    Chain g = pulled_grid(side);
    const NlgsStats s = solve_nlgs(g.records, g.bodies, g.part_end, settings);
    ASSERT_TRUE(s.converged) << to_string(all[m]);
    sweeps[m] = s.iterations;
    expect_grid_closed_form(g, side, to_string(all[m]));
  }
  std::printf("[ figures  ] pulled %d x %d grid: %d sweeps plain, %d mixed, %d conjugate\n", side,
              side, sweeps[0], sweeps[1], sweeps[2]);
  EXPECT_LT(sweeps[2], sweeps[0] / 5);
}

}  // namespace
}  // namespace cellbreak::dem
