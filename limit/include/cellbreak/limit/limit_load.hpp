// The rigid-plastic limit load of a sample by linear programming (docs/limit.md): with rigid
// cells and the bond law's caps (plateau: tension <= Cn, |shear| <= Ct per unit length,
// compression unlimited; mohr-brittle: the shifted Coulomb cone), the largest load factor for
// which a statically admissible set of bond-point and platen forces exists (the lower-bound
// theorem), and the collapse mechanism from the dual (cell velocities; the points that open or
// slide). The forces act at the DEM's bond points (two per bond, at the ends of the shared edge,
// each with half the edge's caps). The load is the top platen's force (the Brazilian test) and
// any reference loads on cells, all times the factor. Units: SI, forces in N per metre of
// thickness; the bond-force convention of meshes/bond_force.hpp (f on cell_j by cell_i,
// f_n > 0 compression).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "cellbreak/limit/contact_set.hpp"
#include "cellbreak/meshes/sample.hpp"

namespace cellbreak::limit {

// A reference load on one cell: the force (fx, fy) at `point` and a couple m, all multiplied by
// the load factor.
struct CellLoad {
  int cell = 0;
  meshes::Vec2 point;
  double fx = 0.0;
  double fy = 0.0;
  double m = 0.0;
};

// How the LP is solved: CLP's interior point on the LP with bounded compression (fast on the disks;
// the dual simplex without the bound when a column reaches it), or
// its dual simplex (the plain reference path, which the tests hold the other to).
enum class LpAlgorithm { kBarrier, kDualSimplex };

struct LimitProblem {
  std::vector<PlatenVertex> contacts;  // may be empty when only cell loads act
  bool platen_load = true;             // the top platen carries the load factor (downwards, in N)
  std::vector<CellLoad> cell_loads;
  double platen_friction = 0.0;  // Coulomb at the platen contacts, >= 0
  // Each bond point may also be in the broken state, a Coulomb contact with the material's mu:
  // its admissible forces are the intact law's joined with the friction cone (their convex
  // hull, the Minkowski sum of the two sets), so the load is an upper bound on what any
  // rupture history can carry, where the intact caps alone are exact only for a run that
  // breaks no bond before its limit (docs/limit.md, "Broken bonds").
  bool broken_friction = false;
  LpAlgorithm algorithm = LpAlgorithm::kBarrier;
};

enum class LimitStatus { kOptimal, kUnbounded, kInfeasible };
const char* to_string(LimitStatus status);

struct PointForce {
  double f_n = 0.0;  // on cell_j by cell_i along n, compression > 0, N
  double f_t = 0.0;
};

// A bond point in the collapse mechanism: its opening and sliding rates (relative velocity of
// cell_j to cell_i along n and t; the mechanism is normalised so that the load factor's work
// rate is 1 N m/s, i.e. the top platen approaches at 1 m/s), and whether it moves (then it is
// at a cap: complementary slackness).
struct PointMotion {
  double opening = 0.0;
  double sliding = 0.0;
  bool moves = false;
};

struct CellVelocity {
  double vx = 0.0;  // of the centroid, m/s
  double vy = 0.0;
  double omega = 0.0;  // rad/s, counter-clockwise
};

struct LimitSolution {
  LimitStatus status = LimitStatus::kInfeasible;
  double load = 0.0;                 // the limit load factor (N when the platen carries it)
  std::vector<PointForce> points;    // 2 per bond: bond b's ends v0 (2b) and v1 (2b + 1)
  std::vector<meshes::Vec2> platen;  // force on the cell of each contact, N
  std::vector<CellVelocity> mechanism;
  std::vector<PointMotion> motion;  // per bond point
  int rows = 0;
  int columns = 0;
  int nonzeros = 0;
  int iterations = 0;
  double seconds = 0.0;  // wall time of the LP solve
};

// Throws InputError (naming `source`) for a problem that cannot be posed: a sample without
// bonds, no load at all, a contact that is not a boundary vertex, a negative friction.
void check_limit_problem(const meshes::Sample& sample, const LimitProblem& problem,
                         const std::string& source);

// Builds and solves the static LP (after check_limit_problem). A solver failure is
// std::runtime_error.
LimitSolution solve_limit_load(const meshes::Sample& sample, const LimitProblem& problem,
                               const std::string& source);

// The static LP of `problem` as an MPS file (maximisation written as the minimisation of the
// negated load factor), to time other LP solvers on the identical problem (bench_limit --mps).
void write_limit_lp_mps(const meshes::Sample& sample, const LimitProblem& problem,
                        const std::filesystem::path& path);

// The solver behind solve_limit_load, for the record ("coin-or clp 1.17.6").
std::string lp_solver_name();

}  // namespace cellbreak::limit
