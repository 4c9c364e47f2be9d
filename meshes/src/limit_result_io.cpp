#include "cellbreak/meshes/limit_result.hpp"

#include "cellbreak/meshes/atomic_file.hpp"
#include "cellbreak/meshes/error.hpp"
#include "json_format.hpp"
#include "platen_contact_json.hpp"

namespace cellbreak::meshes {

using json_format::Object;
using json_format::Ordered;

std::string limit_result_to_json_text(const LimitResult& r) {
  Ordered doc;
  doc["format"] = kLimitFormat;
  doc["version"] = kLimitVersion;
  doc["method"] = "limit";
  doc["law"] = r.law;
  doc["status"] = r.status;
  Ordered s;
  s["path"] = r.sample_path;
  s["fingerprint"] = r.fingerprint;
  s["diameter"] = r.diameter;
  s["cn"] = r.cn;
  s["n_cells"] = r.n_cells;
  s["n_bonds"] = r.n_bonds;
  doc["sample"] = std::move(s);
  Ordered c;
  c["source"] = r.contact_source;
  c["gap"] = r.contact_gap;
  c["result"] = r.contact_result;
  c["points"] = platen_contacts_json(r.contacts);
  doc["contacts"] = std::move(c);
  Ordered peak;
  peak["force"] = r.force;
  peak["sigma_yy_over_cn"] = r.sigma_yy_over_cn;
  peak["sigma_c_over_cn"] = r.sigma_c_over_cn;
  doc["peak"] = std::move(peak);
  Ordered lp;
  lp["solver"] = r.solver;
  lp["rows"] = r.rows;
  lp["columns"] = r.columns;
  lp["nonzeros"] = r.nonzeros;
  lp["iterations"] = r.iterations;
  lp["platen_friction"] = r.platen_friction;
  lp["broken_friction"] = r.broken_friction;
  doc["lp"] = std::move(lp);
  Ordered m;
  m["opening_points"] = r.opening_points;
  m["sliding_points"] = r.sliding_points;
  m["dissipation"] = r.dissipation;
  doc["mechanism"] = std::move(m);
  doc["timings"] = Ordered::parse(r.timings.dump());
  doc["pvd"] = r.pvd;
  return json_format::dump(doc);
}

LimitResult limit_result_from_json_text(const std::string& text, const std::string& source) {
  const nlohmann::json doc = json_format::parse(text, source);
  const Object root(doc, source, "");
  json_format::require_format(root, kLimitFormat, kLimitVersion);
  LimitResult r;
  if (root.string("method") != "limit") root.fail("method", "expected 'limit'");
  r.law = root.string("law");
  r.status = root.string("status");
  if (r.status != "optimal" && r.status != "unbounded" && r.status != "infeasible") {
    root.fail("status", "expected 'optimal', 'unbounded' or 'infeasible'");
  }
  const Object s = root.object("sample");
  r.sample_path = s.string("path");
  r.fingerprint = s.string("fingerprint");
  r.diameter = s.positive("diameter");
  r.cn = s.positive("cn");
  r.n_cells = static_cast<int>(s.integer("n_cells"));
  r.n_bonds = static_cast<int>(s.integer("n_bonds"));
  if (r.n_cells < 1) s.fail("n_cells", "expected at least one cell");
  const Object c = root.object("contacts");
  r.contact_source = c.string("source");
  if (r.contact_source != "initial" && r.contact_source != "result") {
    c.fail("source", "expected 'initial' or 'result'");
  }
  r.contact_gap = c.non_negative("gap");
  r.contact_result = c.string("result");
  r.contacts = read_platen_contacts(c, "points", r.n_cells);
  const Object peak = root.object("peak");
  r.force = peak.non_negative("force");
  r.sigma_yy_over_cn = peak.non_negative("sigma_yy_over_cn");
  r.sigma_c_over_cn = peak.non_negative("sigma_c_over_cn");
  if (r.status == "optimal" && !(r.force > 0.0)) peak.fail("force", "expected > 0 when optimal");
  const Object lp = root.object("lp");
  r.solver = lp.string("solver");
  r.rows = static_cast<int>(lp.integer("rows"));
  r.columns = static_cast<int>(lp.integer("columns"));
  r.nonzeros = static_cast<int>(lp.integer("nonzeros"));
  r.iterations = static_cast<int>(lp.integer("iterations"));
  r.platen_friction = lp.non_negative("platen_friction");
  r.broken_friction = lp.has("broken_friction") && lp.boolean("broken_friction");
  const Object m = root.object("mechanism");
  r.opening_points = static_cast<int>(m.integer("opening_points"));
  r.sliding_points = static_cast<int>(m.integer("sliding_points"));
  r.dissipation = m.number("dissipation");
  r.timings = root.object("timings").value();
  r.pvd = root.string("pvd");
  return r;
}

void write_limit_result(const LimitResult& result, const std::filesystem::path& path) {
  write_file_atomically(path, limit_result_to_json_text(result));
}

LimitResult read_limit_result(const std::filesystem::path& path) {
  return limit_result_from_json_text(json_format::read_text_file(path), path.string());
}

}  // namespace cellbreak::meshes
