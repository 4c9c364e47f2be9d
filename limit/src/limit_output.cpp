#include "cellbreak/limit/limit_output.hpp"

#include <cmath>
#include <numbers>

#include "cellbreak/meshes/sample_fingerprint.hpp"
#include "cellbreak/meshes/vtk_output.hpp"

namespace cellbreak::limit {

meshes::LimitResult make_limit_result(const meshes::Sample& sample, const std::string& sample_path,
                                      const LimitProblem& problem, const LimitSolution& solution,
                                      const ContactOrigin& origin) {
  meshes::LimitResult r;
  r.law = sample.material.law;
  r.status = to_string(solution.status);
  r.sample_path = sample_path;
  r.fingerprint = meshes::sample_fingerprint(sample);
  r.diameter = sample.diameter;
  r.cn = sample.material.cn;
  r.n_cells = static_cast<int>(sample.cells.size());
  r.n_bonds = static_cast<int>(sample.bonds.size());
  r.contact_source = origin.source;
  r.contact_gap = origin.gap;
  r.contact_result = origin.result;
  const bool optimal = solution.status == LimitStatus::kOptimal;
  for (std::size_t k = 0; k < problem.contacts.size(); ++k) {
    const PlatenVertex& c = problem.contacts[k];
    meshes::PlatenContact p;
    p.platen = c.platen;
    p.cell = c.cell;
    p.vertex = c.vertex;
    p.position = sample.vertices[static_cast<std::size_t>(c.vertex)];
    if (optimal) p.force = solution.platen[k];
    r.contacts.push_back(p);
  }
  if (optimal) {
    r.force = solution.load;
    r.sigma_yy_over_cn = solution.load / (sample.diameter * sample.material.cn);
    r.sigma_c_over_cn = 2.0 * r.sigma_yy_over_cn / std::numbers::pi;
    double dissipation = 0.0;
    for (std::size_t k = 0; k < solution.motion.size(); ++k) {
      const PointMotion& m = solution.motion[k];
      dissipation -= solution.points[k].f_n * m.opening + solution.points[k].f_t * m.sliding;
      if (!m.moves) continue;
      (std::abs(m.opening) >= std::abs(m.sliding) ? r.opening_points : r.sliding_points) += 1;
    }
    r.dissipation = dissipation;
  }
  r.solver = lp_solver_name();
  r.rows = solution.rows;
  r.columns = solution.columns;
  r.nonzeros = solution.nonzeros;
  r.iterations = solution.iterations;
  r.platen_friction = problem.platen_friction;
  r.broken_friction = problem.broken_friction;
  r.timings["lp_seconds"] = solution.seconds;
  r.pvd = "vtk/limit.pvd";
  return r;
}

void write_limit_files(const meshes::Sample& sample, const LimitSolution& solution,
                       meshes::LimitResult result, const std::filesystem::path& dir) {
  std::vector<meshes::InterfaceSegment> segments;
  if (solution.status == LimitStatus::kOptimal) {
    for (std::size_t b = 0; b < sample.bonds.size(); ++b) {
      const meshes::Bond& bond = sample.bonds[b];
      const meshes::Vec2 p0 = sample.vertices[static_cast<std::size_t>(bond.v0)];
      const meshes::Vec2 p1 = sample.vertices[static_cast<std::size_t>(bond.v1)];
      const meshes::Vec2 mid{0.5 * (p0.x + p1.x), 0.5 * (p0.y + p1.y)};
      const double half = 0.5 * bond.length;
      for (int e = 0; e < 2; ++e) {
        const std::size_t k = 2 * b + static_cast<std::size_t>(e);
        meshes::InterfaceSegment s;
        s.p0 = e == 0 ? p0 : mid;
        s.p1 = e == 0 ? mid : p1;
        s.bond = static_cast<int>(b);
        s.state = solution.motion[k].moves ? meshes::BondStateKind::kYielding
                                           : meshes::BondStateKind::kIntact;
        s.f_n = solution.points[k].f_n / half;
        s.f_t = solution.points[k].f_t / half;
        segments.push_back(s);
      }
    }
  }
  std::filesystem::create_directories(dir / "vtk");
  meshes::write_interfaces_vtp(segments, dir / "vtk" / "interfaces_0000.vtp");
  meshes::write_pvd({{0.0, "interfaces_0000.vtp", 0}}, dir / "vtk" / "limit.pvd");
  meshes::write_limit_result(result, dir / "result.json");
}

}  // namespace cellbreak::limit
