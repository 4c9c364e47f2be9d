#include "cellbreak/limit/limit_load.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>

#include "cellbreak/meshes/error.hpp"
#include "cellbreak/meshes/geometry.hpp"
#include "linear_program.hpp"

namespace cellbreak::limit {

namespace {

using meshes::Vec2;

// One force acting at a point: on `cell` (and minus it on `other`, a bond point's cell_i), the
// sum of its columns' values times their directions plus a constant (a mohr-brittle point's
// shift), in units of Cn d.
struct PointForceColumns {
  int cell = 0;
  int other = -1;  // -1: a platen contact
  Vec2 point;
  int first = 0;  // its columns are first .. first + count - 1
  int count = 0;
  std::array<Vec2, 4> direction{};
  Vec2 constant;
};

// Where each unknown of the static LP lives, for reading the solution back.
struct StaticLp {
  LinearProgram lp;
  int factor = -1;                       // the load factor's column (in units of Cn d)
  int platen_row = -1;                   // the top platen's equilibrium (when it carries the load)
  std::vector<PointForceColumns> bonds;  // 2 per bond
  std::vector<PointForceColumns> contacts;
  std::vector<Vec2> centroid;
};

// The static LP. Every force is a non-negative or boxed combination of fixed directions, so that
// the LP has no free column and no row but equilibrium (an interior-point method converges on
// it in a few dozen iterations): a plateau bond point is f_n n + f_t t with f_n >= -cap_n and
// |f_t| <= cap_t; a mohr-brittle point is a (n + s t) + b (n - s t) - cap_n n with a, b >= 0, the
// cone's two edges from its apex at the tensile cap; a platen contact is p (mu, 1) + q (-mu, 1)
// with p, q >= 0 (bottom; the top platen pushes down), the friction cone's two edges.
class StaticLpBuilder {
 public:
  // `bound`: the largest compression (Cn d) a column may carry, kInfinity for the law's own.
  StaticLpBuilder(const meshes::Sample& sample, double force_scale, double bound)
      : sample_(sample), force_scale_(force_scale), length_scale_(sample.diameter), bound_(bound) {
    for (std::size_t c = 0; c < sample.cells.size(); ++c) {
      out_.centroid.push_back(meshes::centroid(meshes::cell_polygon(sample, static_cast<int>(c))));
      // Force x, force y, moment about the centroid over d: three equalities per cell.
      for (int k = 0; k < 3; ++k) out_.lp.add_row(0.0, 0.0);
    }
  }

  // `broken_friction`: two more columns per point, the edges n +- mu t of the broken state's
  // Coulomb cone (apex at zero force), added to the intact law's columns: the sum of the two
  // sets is their convex hull, since both hold zero and the cone's rays are recession
  // directions of the sum. Plateau: |f_t| <= cap_t + mu (f_n + cap_n), f_n >= -cap_n.
  void add_bond_points(bool broken_friction) {
    const meshes::Material& m = sample_.material;
    const bool mohr = m.law == "mohr-brittle";
    const double slope = m.ct / m.cn;
    const double mu = m.mu;
    for (const meshes::Bond& b : sample_.bonds) {
      const Vec2 n = b.normal;
      const Vec2 t{-n.y, n.x};
      for (const int v : {b.v0, b.v1}) {
        PointForceColumns f;
        f.cell = b.cell_j;
        f.other = b.cell_i;
        f.point = sample_.vertices[static_cast<std::size_t>(v)];
        const double cap_n = m.cn * 0.5 * b.length / force_scale_;
        const double cap_t = m.ct * 0.5 * b.length / force_scale_;
        const Column friction_up{n + mu * t, 0.0, bound_};
        const Column friction_down{n - mu * t, 0.0, bound_};
        if (mohr) {
          f.constant = -cap_n * n;
          const Column up{n + slope * t, 0.0, bound_}, down{n - slope * t, 0.0, bound_};
          broken_friction ? add_columns(f, {up, down, friction_up, friction_down})
                          : add_columns(f, {up, down});
        } else {
          const Column normal{n, -cap_n, bound_}, shear{t, -cap_t, cap_t};
          broken_friction ? add_columns(f, {normal, shear, friction_up, friction_down})
                          : add_columns(f, {normal, shear});
        }
        out_.bonds.push_back(f);
      }
    }
  }

  void add_contacts(const LimitProblem& problem) {
    if (problem.platen_load) out_.platen_row = out_.lp.add_row(0.0, 0.0);
    const double mu = problem.platen_friction;
    for (const PlatenVertex& c : problem.contacts) {
      PointForceColumns f;
      f.cell = c.cell;
      f.point = sample_.vertices[static_cast<std::size_t>(c.vertex)];
      const bool top = c.platen == meshes::Platen::kTop;
      const double up = top ? -1.0 : 1.0;
      if (mu > 0.0) {
        add_columns(f, {{Vec2{mu, up}, 0.0, bound_}, {Vec2{-mu, up}, 0.0, bound_}});
      } else {
        add_columns(f, {{Vec2{0.0, up}, 0.0, bound_}});
      }
      // The top platen's equilibrium: the normal forces of its contacts carry the load.
      if (top && out_.platen_row >= 0) {
        for (int k = 0; k < f.count; ++k) out_.lp.add_entry(out_.platen_row, f.first + k, 1.0);
      }
      out_.contacts.push_back(f);
    }
  }

  void add_load_factor(const LimitProblem& problem) {
    out_.factor = out_.lp.add_column(0.0, kInfinity, 1.0);
    if (out_.platen_row >= 0) out_.lp.add_entry(out_.platen_row, out_.factor, -1.0);
    for (const CellLoad& l : problem.cell_loads) {
      // The column is the factor over Cn d and the rows are forces over Cn d: a reference
      // load of l.fx newton per unit factor enters with the coefficient l.fx.
      add_force_entry(out_.factor, l.cell, {l.fx, l.fy}, l.point, 1.0);
      out_.lp.add_entry(3 * l.cell + 2, out_.factor, l.m / length_scale_);
    }
  }

  StaticLp take() { return std::move(out_); }

 private:
  void add_force_entry(int col, int cell, Vec2 direction, Vec2 point, double sign) {
    const Vec2 arm =
        (1.0 / length_scale_) * (point - out_.centroid[static_cast<std::size_t>(cell)]);
    const int row = 3 * cell;
    out_.lp.add_entry(row, col, sign * direction.x);
    out_.lp.add_entry(row + 1, col, sign * direction.y);
    out_.lp.add_entry(row + 2, col, sign * meshes::cross(arm, direction));
  }

  // A constant force on a cell goes to the right-hand side of its equilibrium rows.
  void add_constant(int cell, Vec2 force, Vec2 point) {
    const Vec2 arm =
        (1.0 / length_scale_) * (point - out_.centroid[static_cast<std::size_t>(cell)]);
    const int row = 3 * cell;
    out_.lp.shift_row_bounds(row, -force.x);
    out_.lp.shift_row_bounds(row + 1, -force.y);
    out_.lp.shift_row_bounds(row + 2, -meshes::cross(arm, force));
  }

  struct Column {
    Vec2 direction;
    double lower, upper;
  };

  // At most four columns per point (their directions are kept for reading the force back).
  void add_columns(PointForceColumns& f, std::initializer_list<Column> columns) {
    f.first = out_.lp.columns();
    f.count = 0;
    for (const Column& c : columns) {
      f.direction.at(static_cast<std::size_t>(f.count++)) = c.direction;
      const int col = out_.lp.add_column(c.lower, c.upper, 0.0);
      add_force_entry(col, f.cell, c.direction, f.point, 1.0);
      if (f.other >= 0) add_force_entry(col, f.other, c.direction, f.point, -1.0);
    }
    if (f.constant.x != 0.0 || f.constant.y != 0.0) {
      add_constant(f.cell, f.constant, f.point);
      if (f.other >= 0) add_constant(f.other, -1.0 * f.constant, f.point);
    }
  }

  const meshes::Sample& sample_;
  double force_scale_;
  double length_scale_;
  double bound_;
  StaticLp out_;
};

// Forces in units of Cn d and lengths in d keep the LP's coefficients near 1.
//
// The interior point is given a compression bound on every column: a network of rigid cells has
// self-stresses (force states in equilibrium without load) that compression, unlimited, may carry
// at any level, so the optimal forces form an unbounded set, on which an interior point stalls
// (N0 = 6 400: over 1 000 iterations). Some optimal solution carries no self-stress, with forces of
// the order of the load (Cn d); 100 Cn d per column is far above it. If a column ends at the
// bound, the bound was not harmless (or the load is unbounded) and the dual simplex solves the
// problem without it.
constexpr double kBarrierCompressionBound = 100.0;

bool at_compression_bound(const StaticLp& s, const std::vector<double>& x) {
  const auto& upper = s.lp.column_upper();
  for (std::size_t j = 0; j < x.size(); ++j) {
    if (upper[j] == kBarrierCompressionBound && x[j] > 0.5 * kBarrierCompressionBound) return true;
  }
  return false;
}
StaticLp build_static_lp(const meshes::Sample& sample, const LimitProblem& problem,
                         double compression_bound = kInfinity) {
  StaticLpBuilder builder(sample, sample.material.cn * sample.diameter, compression_bound);
  builder.add_bond_points(problem.broken_friction);
  builder.add_contacts(problem);
  builder.add_load_factor(problem);
  return builder.take();
}

}  // namespace

void check_limit_problem(const meshes::Sample& sample, const LimitProblem& problem,
                         const std::string& source) {
  if (sample.bonds.empty()) throw InputError(source + ": the sample has no bonds");
  if (!(problem.platen_friction >= 0.0) || !std::isfinite(problem.platen_friction)) {
    throw InputError(source + ": platen friction: expected a finite number >= 0");
  }
  if (problem.platen_load) validate_contacts(sample, problem.contacts, source);
  if (!problem.platen_load && problem.cell_loads.empty()) {
    throw InputError(source + ": no load (neither the platen nor a cell load)");
  }
  for (const CellLoad& l : problem.cell_loads) {
    if (l.cell < 0 || l.cell >= static_cast<int>(sample.cells.size())) {
      throw InputError(source + ": cell load on cell " + std::to_string(l.cell) +
                       ": not a cell of the sample");
    }
    if (!std::isfinite(l.fx) || !std::isfinite(l.fy) || !std::isfinite(l.m)) {
      throw InputError(source + ": cell load on cell " + std::to_string(l.cell) + ": not finite");
    }
  }
}

namespace {

// The force of a point from the solution, N (on its cell; on `other` it is the opposite).
Vec2 force_of(const PointForceColumns& f, const std::vector<double>& x, double force_scale) {
  Vec2 sum = f.constant;
  for (int k = 0; k < f.count; ++k) {
    sum = sum + x[static_cast<std::size_t>(f.first + k)] * f.direction[static_cast<std::size_t>(k)];
  }
  return force_scale * sum;
}

// Cell velocities of the mechanism from the equilibrium rows' duals, normalised so that the
// load factor's work rate is 1 (its reduced cost is zero at the optimum); then each bond
// point's relative velocity (cell_j's material point against cell_i's).
void read_mechanism(const meshes::Sample& sample, const StaticLp& s, const LpSolution& lp,
                    LimitSolution& out) {
  const double length_scale = sample.diameter;
  const LinearProgram& p = s.lp;
  double power = 0.0;
  const auto f = static_cast<std::size_t>(s.factor);
  for (int k = p.column_start()[f]; k < p.column_start()[f + 1]; ++k) {
    power += p.values()[static_cast<std::size_t>(k)] *
             lp.row_duals[static_cast<std::size_t>(p.row_index()[static_cast<std::size_t>(k)])];
  }
  const double scale = power != 0.0 ? 1.0 / power : 0.0;
  for (std::size_t c = 0; c < out.mechanism.size(); ++c) {
    out.mechanism[c] = {scale * lp.row_duals[3 * c], scale * lp.row_duals[3 * c + 1],
                        scale * lp.row_duals[3 * c + 2] / length_scale};
  }
  const auto velocity_at = [&](int cell, Vec2 point) {
    const CellVelocity& v = out.mechanism[static_cast<std::size_t>(cell)];
    const Vec2 r = point - s.centroid[static_cast<std::size_t>(cell)];
    return Vec2{v.vx - v.omega * r.y, v.vy + v.omega * r.x};
  };
  double largest = 0.0;
  for (std::size_t k = 0; k < s.bonds.size(); ++k) {
    const PointForceColumns& b = s.bonds[k];
    const Vec2 u = velocity_at(b.cell, b.point) - velocity_at(b.other, b.point);
    const Vec2 n = sample.bonds[k / 2].normal;
    out.motion[k].opening = meshes::dot(u, n);
    out.motion[k].sliding = meshes::dot(u, Vec2{-n.y, n.x});
    largest = std::max({largest, std::abs(out.motion[k].opening), std::abs(out.motion[k].sliding)});
  }
  // Complementary slackness: a point moves only at a cap; below this the rate is round-off.
  const double still = 1e-6 * largest;
  for (PointMotion& m : out.motion) {
    m.moves = std::abs(m.opening) > still || std::abs(m.sliding) > still;
  }
}

}  // namespace

const char* to_string(LimitStatus status) {
  switch (status) {
    case LimitStatus::kOptimal:
      return "optimal";
    case LimitStatus::kUnbounded:
      return "unbounded";
    case LimitStatus::kInfeasible:
      return "infeasible";
  }
  return "infeasible";
}

LimitSolution solve_limit_load(const meshes::Sample& sample, const LimitProblem& problem,
                               const std::string& source) {
  check_limit_problem(sample, problem, source);
  const double force_scale = sample.material.cn * sample.diameter;
  const bool barrier = problem.algorithm == LpAlgorithm::kBarrier;
  StaticLp s = build_static_lp(sample, problem, barrier ? kBarrierCompressionBound : kInfinity);

  LimitSolution out;
  out.rows = s.lp.rows();
  out.columns = s.lp.columns();
  out.nonzeros = s.lp.nonzeros();
  const auto start = std::chrono::steady_clock::now();
  LpSolution lp = solve_linear_program(s.lp, problem.algorithm);
  if (barrier && (lp.status != LpStatus::kOptimal || at_compression_bound(s, lp.primal))) {
    s = build_static_lp(sample, problem);
    const int before = lp.iterations;
    lp = solve_linear_program(s.lp, LpAlgorithm::kDualSimplex);
    lp.iterations += before;
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  out.iterations = lp.iterations;
  switch (lp.status) {
    case LpStatus::kUnbounded:
      out.status = LimitStatus::kUnbounded;
      return out;
    case LpStatus::kInfeasible:
      out.status = LimitStatus::kInfeasible;
      return out;
    case LpStatus::kFailed:
      throw std::runtime_error(source + ": the LP solver failed: " + lp.message);
    case LpStatus::kOptimal:
      break;
  }
  out.status = LimitStatus::kOptimal;
  out.load = lp.primal[static_cast<std::size_t>(s.factor)] * force_scale;
  for (std::size_t k = 0; k < s.bonds.size(); ++k) {
    const Vec2 f = force_of(s.bonds[k], lp.primal, force_scale);
    const Vec2 n = sample.bonds[k / 2].normal;
    out.points.push_back({meshes::dot(f, n), meshes::dot(f, Vec2{-n.y, n.x})});
  }
  for (const PointForceColumns& c : s.contacts)
    out.platen.push_back(force_of(c, lp.primal, force_scale));
  out.mechanism.resize(sample.cells.size());
  out.motion.resize(s.bonds.size());
  read_mechanism(sample, s, lp, out);
  return out;
}

void write_limit_lp_mps(const meshes::Sample& sample, const LimitProblem& problem,
                        const std::filesystem::path& path) {
  check_limit_problem(sample, problem, path.string());
  // The LP the chosen path solves first (with the barrier's compression bound).
  write_mps(build_static_lp(
                sample, problem,
                problem.algorithm == LpAlgorithm::kBarrier ? kBarrierCompressionBound : kInfinity)
                .lp,
            path.string());
}

std::string lp_solver_name() {
  return linear_program_solver_name();
}

}  // namespace cellbreak::limit
