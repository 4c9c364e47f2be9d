#include "cellbreak/dem/local_problem_dump.hpp"

#include <fmt/format.h>

#include <cmath>
#include <optional>
#include <sstream>
#include <string_view>

#include "cellbreak/dem/simulation.hpp"
#include "cellbreak/meshes/error.hpp"
#include "sweep_layout.hpp"

namespace cellbreak::dem {

namespace {

const char* law_name(PointLaw law) {
  switch (law) {
    case PointLaw::kPlateauBond:
      return "plateau_bond";
    case PointLaw::kMohrBond:
      return "mohr_bond";
    case PointLaw::kContact:
      break;
  }
  return "coulomb_contact";
}

const char* regime_name(LocalRegime regime) {
  switch (regime) {
    case LocalRegime::kStick:
      return "stick";
    case LocalRegime::kOpening:
      return "opening";
    case LocalRegime::kSliding:
      return "sliding";
    case LocalRegime::kOpeningSliding:
      return "opening_sliding";
  }
  return "stick";
}

}  // namespace

void write_local_problem(std::ostream& out, int step, const Simulation& sim,
                         std::span<const Interaction> records) {
  const Bodies& b = sim.bodies();
  out << "# cellbreak-dem-local-problem 4\n";
  out << fmt::format(
      "step {} time {:.17g} time_step {:.17g} theta {:.17g} law {} tolerance {:.17g} "
      "max_iterations {} acceleration {} anderson_depth {} anderson_start {}\n",
      step, sim.time(), sim.settings().time_step, sim.settings().theta,
      to_string(sim.settings().law), sim.settings().nlgs.tolerance,
      sim.settings().nlgs.max_iterations, to_string(sim.settings().nlgs.acceleration),
      sim.settings().nlgs.anderson_depth, sim.settings().nlgs.anderson_start);
  out << "# u = u_free + W r with W = H M^-1 H^T; row n of H for point k: +(n_x, n_y, kb_n) on\n"
         "# body b, -(n_x, n_y, ka_n) on body a; row t likewise with t = (-n_y, n_x).\n"
         "# Impulses r (N s per m of thickness) act on b (minus on a); r_n > 0 compression.\n";
  out << fmt::format("bodies {}\n", b.size());
  out << "# index inv_mass_x inv_mass_y inv_inertia vfree_x vfree_y omega_free\n";
  for (int i = 0; i < b.size(); ++i) {
    out << fmt::format("{} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g}\n", i, b.inv_mass_x[i],
                       b.inv_mass_y[i], b.inv_inertia[i], b.vx[i], b.vy[i], b.omega[i]);
  }
  out << fmt::format("points {}\n", records.size());
  out << "# index a b law active n_x n_y ka_n ka_t kb_n kb_t W_nn W_nt W_tt ufree_n ufree_t mu "
         "cap_n cap_t gap warm_r_n warm_r_t\n";
  for (std::size_t k = 0; k < records.size(); ++k) {
    const Interaction& r = records[k];
    double u_n, u_t;
    relative_velocity(r, b, u_n, u_t);
    out << fmt::format(
        "{} {} {} {} {} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} "
        "{:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g}\n",
        k, r.a, r.b, law_name(r.law), r.active ? 1 : 0, r.nx, r.ny, r.ka_n, r.ka_t, r.kb_n, r.kb_t,
        r.w.w00, r.w.w01, r.w.w11, u_n, u_t, r.mu, r.cap_n, r.cap_t, r.gap, r.r_n, r.r_t);
  }
  out << "# parts P, then the end of each independent part of the sweep; the points after\n"
         "# the last end are swept after the parts (the serial tail)\n";
  const std::vector<int>& ends = sim.sweep_part_ends();
  out << "parts " << ends.size();
  for (const int e : ends) out << ' ' << e;
  out << '\n';
}

void write_local_solution(std::ostream& out, std::span<const Interaction> records,
                          const NlgsStats& stats) {
  out << fmt::format("solution {} iterations {} residual {:.17g} converged {}\n", records.size(),
                     stats.iterations, stats.residual, stats.converged ? 1 : 0);
  out << "# index r_n r_t regime\n";
  for (std::size_t k = 0; k < records.size(); ++k) {
    out << fmt::format("{} {:.17g} {:.17g} {}\n", k, records[k].r_n, records[k].r_t,
                       regime_name(records[k].regime));
  }
}

namespace {

// Reads the dump line by line (comments and blank lines skipped) and token by token,
// naming the line in every error.
class DumpReader {
 public:
  DumpReader(std::istream& in, const std::string& source) : in_(in), source_(source) {}

  // The next non-comment line, as a token stream; false at the end of the file.
  bool next_line() {
    std::string line;
    while (std::getline(in_, line)) {
      ++line_no_;
      const std::size_t first = line.find_first_not_of(" \t\r");
      if (first == std::string::npos || line[first] == '#') continue;
      tokens_.clear();
      tokens_.str(line);
      return true;
    }
    return false;
  }
  void expect_line(const char* what) {
    if (!next_line()) fail(fmt::format("file ends before {}", what));
  }
  std::string word() {
    std::string w;
    if (!(tokens_ >> w)) fail("a field is missing");
    return w;
  }
  void keyword(std::string_view k) {
    const std::string w = word();
    if (w != k) fail(fmt::format("expected '{}', found '{}'", k, w));
  }
  double number() {
    const std::string w = word();
    char* end = nullptr;
    const double v = std::strtod(w.c_str(), &end);
    if (end != w.c_str() + w.size() || !std::isfinite(v)) {
      fail(fmt::format("'{}' is not a finite number", w));
    }
    return v;
  }
  long integer(long lo, long hi) {
    const std::string w = word();
    char* end = nullptr;
    const long v = std::strtol(w.c_str(), &end, 10);
    if (w.empty() || end != w.c_str() + w.size() || v < lo || v > hi) {
      fail(fmt::format("'{}' is not an integer in [{}, {}]", w, lo, hi));
    }
    return v;
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(fmt::format("{}: line {}: {}", source_, line_no_, what));
  }

 private:
  std::istream& in_;
  const std::string& source_;
  std::istringstream tokens_;
  int line_no_ = 0;
};

PointLaw law_from_name(DumpReader& r, const std::string& name) {
  if (name == "plateau_bond") return PointLaw::kPlateauBond;
  if (name == "mohr_bond") return PointLaw::kMohrBond;
  if (name == "coulomb_contact") return PointLaw::kContact;
  r.fail(fmt::format("unknown law '{}' (plateau_bond, mohr_bond, coulomb_contact)", name));
}

LocalRegime regime_from_name(DumpReader& r, const std::string& name) {
  for (const LocalRegime g : {LocalRegime::kStick, LocalRegime::kOpening, LocalRegime::kSliding,
                              LocalRegime::kOpeningSliding}) {
    if (name == regime_name(g)) return g;
  }
  r.fail(fmt::format("unknown regime '{}'", name));
}

}  // namespace

namespace {

// The parts must be independent (no body in two of them), or a threaded solve would race.
// The bodies are then laid out as in a run (sweep_layout.hpp), each group by index.
void place_bodies_by_part(DumpReader& r, LocalProblem& p) {
  const int nb = static_cast<int>(p.bodies.size());
  p.n_bodies = nb;
  const int parts = static_cast<int>(p.part_end.size());
  std::vector<int> part_of(nb, parts);
  for (int q = 0, begin = 0; q < parts; begin = p.part_end[q], ++q) {
    for (int k = begin; k < p.part_end[q]; ++k) {
      for (const int body : {p.records[k].a, p.records[k].b}) {
        if (part_of[body] != parts && part_of[body] != q) {
          r.fail(fmt::format("parts {} and {} share body {}: parts must be independent",
                             part_of[body], q, body));
        }
        part_of[body] = q;
      }
    }
  }
  std::vector<int> by_index(nb);
  for (int i = 0; i < nb; ++i) by_index[i] = i;
  const SweepLayout layout = lay_out_sweep_bodies(by_index, part_of, parts);
  const std::vector<int>& slot = layout.slot;
  std::vector<SweepBody> placed(static_cast<std::size_t>(layout.slots));
  for (int i = 0; i < nb; ++i) placed[slot[i]] = p.bodies[i];
  p.bodies = std::move(placed);
  for (Interaction& k : p.records) {
    k.sa = slot[k.a];
    k.sb = slot[k.b];
  }
}

}  // namespace

namespace {

// The step line: the step and the NLGS settings (a version 3 dump has no acceleration).
void read_step_line(DumpReader& r, bool version_3, LocalProblem& p) {
  r.expect_line("the step line");
  r.keyword("step");
  p.step = static_cast<int>(r.integer(0, 2147483647));
  for (const char* k : {"time", "time_step", "theta"}) {
    r.keyword(k);
    r.number();
  }
  r.keyword("law");
  r.word();
  r.keyword("tolerance");
  p.nlgs.tolerance = r.number();
  if (!(p.nlgs.tolerance > 0.0)) r.fail("tolerance must be positive");
  r.keyword("max_iterations");
  p.nlgs.max_iterations = static_cast<int>(r.integer(1, 100000000));
  p.nlgs.acceleration = NlgsAcceleration::kAnderson;
  if (!version_3) {
    r.keyword("acceleration");
    const std::string name = r.word();
    const std::optional<NlgsAcceleration> a = nlgs_acceleration_named(name);
    if (!a) r.fail("acceleration: '" + name + "' is not none, anderson or conjugate");
    p.nlgs.acceleration = *a;
  }
  r.keyword("anderson_depth");
  p.nlgs.anderson_depth = static_cast<int>(r.integer(0, 16));
  r.keyword("anderson_start");
  p.nlgs.anderson_start = static_cast<int>(r.integer(1, 100000000));
}

// The bodies, in the dump's index order (placed by part later).
void read_bodies(DumpReader& r, LocalProblem& p) {
  r.expect_line("the bodies line");
  r.keyword("bodies");
  const long nb = r.integer(0, 100000000);
  p.bodies.resize(nb);
  for (long i = 0; i < nb; ++i) {
    r.expect_line("all the bodies");
    if (r.integer(0, nb - 1) != i) r.fail(fmt::format("body {} expected", i));
    SweepBody& b = p.bodies[i];
    b.inv_mass_x = r.number();
    b.inv_mass_y = r.number();
    b.inv_inertia = r.number();
    b.vx = r.number();
    b.vy = r.number();
    b.omega = r.number();
    if (b.inv_mass_x < 0.0 || b.inv_mass_y < 0.0 || b.inv_inertia < 0.0) {
      r.fail("inverse masses must be >= 0");
    }
  }
}

// The points, in sweep order, with their warm start.
void read_points(DumpReader& r, LocalProblem& p) {
  const long nb = static_cast<long>(p.bodies.size());
  r.expect_line("the points line");
  r.keyword("points");
  const long np = r.integer(0, 100000000);
  p.records.resize(np);
  for (long k = 0; k < np; ++k) {
    r.expect_line("all the points");
    if (r.integer(0, np - 1) != k) r.fail(fmt::format("point {} expected", k));
    Interaction& q = p.records[k];
    q.a = q.sa = static_cast<int>(r.integer(0, nb - 1));
    q.b = q.sb = static_cast<int>(r.integer(0, nb - 1));
    q.law = law_from_name(r, r.word());
    q.active = r.integer(0, 1) == 1;
    q.nx = r.number();
    q.ny = r.number();
    q.ka_n = r.number();
    q.ka_t = r.number();
    q.kb_n = r.number();
    q.kb_t = r.number();
    const double w00 = r.number();
    const double w01 = r.number();
    const double w11 = r.number();
    if (!(w00 > 0.0 && w11 > 0.0 && w00 * w11 - w01 * w01 > 0.0)) {
      r.fail("W_nn, W_nt, W_tt must form a positive definite block");
    }
    q.w = make_local_block(w00, w01, w11);
    r.number();  // ufree_n, ufree_t: derived from the bodies, for other solvers
    r.number();
    q.mu = r.number();
    q.cap_n = r.number();
    q.cap_t = r.number();
    q.gap = r.number();
    q.r_n = r.number();
    q.r_t = r.number();
    if (q.mu < 0.0 || q.cap_n < 0.0 || q.cap_t < 0.0) r.fail("mu and caps must be >= 0");
  }
}

// The ends of the independent parts.
void read_parts(DumpReader& r, LocalProblem& p) {
  const long np = static_cast<long>(p.records.size());
  r.expect_line("the parts line");
  r.keyword("parts");
  const long parts = r.integer(0, 64);
  for (long i = 0; i < parts; ++i) {
    const long e = r.integer(p.part_end.empty() ? 0 : p.part_end.back(), np);
    p.part_end.push_back(static_cast<int>(e));
  }
}

// The solution block, when there is one.
void read_solution(DumpReader& r, LocalProblem& p) {
  const long np = static_cast<long>(p.records.size());
  if (r.next_line()) {
    r.keyword("solution");
    if (r.integer(0, np) != np) r.fail("the solution must have one line per point");
    r.keyword("iterations");
    p.solution_stats.iterations = static_cast<int>(r.integer(0, 100000000));
    r.keyword("residual");
    p.solution_stats.residual = r.number();
    r.keyword("converged");
    p.solution_stats.converged = r.integer(0, 1) == 1;
    p.solution.resize(np);
    for (long k = 0; k < np; ++k) {
      r.expect_line("all the solution lines");
      if (r.integer(0, np - 1) != k) r.fail(fmt::format("solution of point {} expected", k));
      p.solution[k].r_n = r.number();
      p.solution[k].r_t = r.number();
      p.solution[k].regime = regime_from_name(r, r.word());
    }
  }
}

}  // namespace

LocalProblem read_local_problem(std::istream& in, const std::string& source) {
  // Version 4 added the acceleration; a version 3 dump was solved with the
  // Anderson mixing (plain sweeps at depth 0), and is read so.
  std::string first;
  std::getline(in, first);
  const bool version_3 = first == "# cellbreak-dem-local-problem 3";
  if (!version_3 && first != "# cellbreak-dem-local-problem 4") {
    throw InputError(source +
                     ": line 1: not a cellbreak-dem-local-problem version 3 or 4 file (a dump "
                     "written by cellbreak dem --dump-local-problem)");
  }
  DumpReader r(in, source);
  LocalProblem p;
  read_step_line(r, version_3, p);
  read_bodies(r, p);
  read_points(r, p);
  read_parts(r, p);
  place_bodies_by_part(r, p);
  read_solution(r, p);
  return p;
}

NlgsStats solve_local_problem(LocalProblem& problem, SweepPool* pool) {
  // The same order as Simulation::solve_records: warm impulses in record order, then NLGS.
  for (const Interaction& k : problem.records) {
    if (k.active && (k.r_n != 0.0 || k.r_t != 0.0)) apply_impulse(k, k.r_n, k.r_t, problem.bodies);
  }
  return solve_nlgs(problem.records, problem.bodies, problem.part_end, problem.nlgs, pool);
}

}  // namespace cellbreak::dem
