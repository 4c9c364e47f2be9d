#include "cellbreak/meshes/result_io.hpp"

#include "cellbreak/meshes/atomic_file.hpp"
#include "cellbreak/meshes/error.hpp"
#include "json_format.hpp"
#include "material_json.hpp"
#include "platen_contact_json.hpp"

namespace cellbreak::meshes {

namespace {

using json_format::Object;
using json_format::Ordered;

Ordered vec_json(Vec2 v) {
  return Ordered::array({v.x, v.y});
}

Ordered energies_json(const Energies& e) {
  Ordered j;
  j["platen_work"] = e.platen_work;
  j["kinetic"] = e.kinetic;
  j["elastic"] = e.elastic;
  j["bond_dissipation"] = e.bond_dissipation;
  j["friction_dissipation"] = e.friction_dissipation;
  j["impact_loss"] = e.impact_loss;
  j["viscous"] = e.viscous;
  return j;
}

Energies read_energies(const Object& o) {
  Energies e;
  e.platen_work = o.number("platen_work");
  e.kinetic = o.number("kinetic");
  e.elastic = o.number("elastic");
  e.bond_dissipation = o.number("bond_dissipation");
  e.friction_dissipation = o.number("friction_dissipation");
  e.impact_loss = o.number("impact_loss");
  e.viscous = o.number("viscous");
  return e;
}

// nlohmann::json (sorted keys) -> ordered copy, so free-form blocks are written sorted.
Ordered ordered_copy(const nlohmann::json& j) {
  return Ordered::parse(j.dump());
}

}  // namespace

std::string result_to_json_text(const Result& r) {
  Ordered doc;
  doc["format"] = kResultFormat;
  doc["version"] = kResultVersion;
  doc["method"] = r.method;
  doc["law"] = r.law;
  doc["stop_reason"] = to_string(r.stop_reason);
  doc["solver_settings"] = ordered_copy(r.solver_settings);
  doc["solver_statistics"] = ordered_copy(r.solver_statistics);
  doc["timings"] = ordered_copy(r.timings);

  Ordered s;
  s["path"] = r.sample.path;
  s["diameter"] = r.sample.diameter;
  s["eta_target"] = r.sample.eta_target;
  s["eta_measured"] = r.sample.eta_measured;
  s["theta_deg"] = r.sample.theta_deg;
  s["configuration"] = r.sample.configuration;
  s["n_cells"] = r.sample.n_cells;
  s["n_bonds"] = r.sample.n_bonds;
  s["total_bond_length"] = r.sample.total_bond_length;
  s["area"] = r.sample.area;
  s["fingerprint"] = r.sample.fingerprint;
  s["material"] = material_json(r.sample.material);
  Ordered centroids = Ordered::array();
  for (const Vec2& c : r.sample.cell_centroids) centroids.push_back(vec_json(c));
  s["cell_centroids"] = std::move(centroids);
  doc["sample"] = std::move(s);

  Ordered p;
  p["found"] = r.peak.found;
  p["criterion"] = to_string(r.peak.criterion);
  p["failure_step"] = r.peak.failure_step;
  p["post_failure_max_force"] = r.peak.post_failure_max_force;
  p["fragment_count"] = r.peak.fragment_count;
  p["fragment_area_fractions"] = r.peak.fragment_area_fractions;
  p["split_fraction"] = r.peak.split_fraction;
  p["force"] = r.peak.force;
  p["time"] = r.peak.time;
  p["platen_displacement"] = r.peak.platen_displacement;
  p["step"] = r.peak.step;
  p["sigma_yy"] = r.peak.sigma_yy;
  p["sigma_c"] = r.peak.sigma_c;
  p["sigma_yy_over_cn"] = r.peak.sigma_yy_over_cn;
  p["sigma_c_over_cn"] = r.peak.sigma_c_over_cn;
  doc["peak"] = std::move(p);
  doc["energies"] = energies_json(r.energies);
  doc["energies_at_peak"] = energies_json(r.energies_at_peak);

  Ordered bonds = Ordered::array();
  for (const BondResult& b : r.bonds) {
    Ordered jb;
    jb["cells"] = Ordered::array({b.cell_i, b.cell_j});
    jb["state"] = to_string(b.state);
    jb["force"] = vec_json(b.force);
    jb["branch"] = vec_json(b.branch);
    jb["length"] = b.length;
    jb["w"] = b.w;
    jb["f_n"] = b.f_n;
    jb["f_t"] = b.f_t;
    jb["broke_at_load"] = b.broke_at_load;
    jb["break_mode"] = b.break_mode;
    bonds.push_back(std::move(jb));
  }
  doc["bonds"] = std::move(bonds);
  doc["platen_contacts"] = platen_contacts_json(r.platen_contacts);
  if (r.integration.measured) {
    Ordered i;
    i["measure"] = r.integration.measure;
    i["error"] = r.integration.error;
    i["bound"] = r.integration.bound;
    i["converged"] = r.integration.converged;
    doc["integration"] = std::move(i);
  }
  doc["curve_csv"] = r.curve_csv;
  doc["pvd"] = r.pvd;
  return json_format::dump(doc);
}

namespace {

// result.json's sample block: what the run was of.
void read_sample_block(const Object& root, const std::string& source, Result& r) {
  const Object s = root.object("sample");
  r.sample.path = s.string("path");
  r.sample.diameter = s.positive("diameter");
  r.sample.eta_target = s.number("eta_target");
  r.sample.eta_measured = s.number("eta_measured");
  r.sample.theta_deg = s.number("theta_deg");
  r.sample.configuration = static_cast<int>(s.integer("configuration"));
  r.sample.n_cells = static_cast<int>(s.integer("n_cells"));
  r.sample.n_bonds = static_cast<int>(s.integer("n_bonds"));
  r.sample.total_bond_length = s.number("total_bond_length");
  r.sample.area = s.positive("area");
  r.sample.fingerprint = s.string("fingerprint");
  r.sample.material = read_material(s.object("material"));
  const auto& centroids = s.array("cell_centroids");
  for (std::size_t i = 0; i < centroids.size(); ++i) {
    const std::string field = s.field("cell_centroids") + "[" + std::to_string(i) + "]";
    if (!centroids[i].is_array() || centroids[i].size() != 2) {
      throw InputError(source + ": " + field + ": expected [x, y]");
    }
    r.sample.cell_centroids.push_back({json_format::number_at(centroids[i], 0, source, field),
                                       json_format::number_at(centroids[i], 1, source, field)});
  }
  if (static_cast<int>(r.sample.cell_centroids.size()) != r.sample.n_cells) {
    s.fail("cell_centroids", "expected n_cells entries");
  }
}

// The peak block (the Fc state and the failure criterion).
void read_peak_block(const Object& root, const std::string& source, Result& r) {
  const Object p = root.object("peak");
  r.peak.found = p.boolean("found");
  r.peak.criterion =
      failure_criterion_from_string(p.string("criterion"), source + ": " + p.field("criterion"));
  if (r.peak.found != (r.peak.criterion != FailureCriterion::kNone)) {
    p.fail("found", "must be true exactly when criterion is not 'none'");
  }
  r.peak.failure_step = static_cast<int>(p.integer("failure_step"));
  r.peak.post_failure_max_force = p.number("post_failure_max_force");
  r.peak.fragment_count = static_cast<int>(p.integer("fragment_count"));
  const auto& fractions = p.array("fragment_area_fractions");
  for (std::size_t i = 0; i < fractions.size(); ++i) {
    r.peak.fragment_area_fractions.push_back(
        json_format::number_at(fractions, i, source, p.field("fragment_area_fractions")));
  }
  r.peak.split_fraction = p.number("split_fraction");
  r.peak.force = p.number("force");
  r.peak.time = p.number("time");
  r.peak.platen_displacement = p.number("platen_displacement");
  r.peak.step = static_cast<int>(p.integer("step"));
  r.peak.sigma_yy = p.number("sigma_yy");
  r.peak.sigma_c = p.number("sigma_c");
  r.peak.sigma_yy_over_cn = p.number("sigma_yy_over_cn");
  r.peak.sigma_c_over_cn = p.number("sigma_c_over_cn");
}

// The bonds at the end of the run, against the sample's cells.
void read_bonds_block(const Object& root, const std::string& source, Result& r) {
  const auto& bonds = root.array("bonds");
  r.bonds.reserve(bonds.size());
  for (std::size_t k = 0; k < bonds.size(); ++k) {
    const Object jb(bonds[k], source, "bonds[" + std::to_string(k) + "]");
    BondResult b;
    const auto& cells = jb.array("cells");
    if (cells.size() != 2) jb.fail("cells", "expected [i, j]");
    b.cell_i = static_cast<int>(json_format::integer_at(cells, 0, source, jb.field("cells")));
    b.cell_j = static_cast<int>(json_format::integer_at(cells, 1, source, jb.field("cells")));
    if (b.cell_i < 0 || b.cell_j >= r.sample.n_cells || b.cell_i >= b.cell_j) {
      jb.fail("cells", "not a pair of existing cells i < j");
    }
    b.state = bond_state_from_string(jb.string("state"), source + ": " + jb.field("state"));
    b.force = json_format::vec2_at(jb, "force");
    b.branch = json_format::vec2_at(jb, "branch");
    b.length = jb.positive("length");
    b.w = jb.number("w");
    b.f_n = jb.number("f_n");
    b.f_t = jb.number("f_t");
    b.broke_at_load = jb.number("broke_at_load");
    b.break_mode = jb.string("break_mode");
    r.bonds.push_back(std::move(b));
  }
}

}  // namespace

Result result_from_json_text(const std::string& text, const std::string& source) {
  const nlohmann::json doc = json_format::parse(text, source);
  const Object root(doc, source, "");
  const std::int64_t version =
      json_format::require_format(root, kResultFormat, kResultOldestVersion, kResultVersion);
  Result r;
  r.method = root.string("method");
  if (r.method != "dem" && r.method != "fem") root.fail("method", "expected 'dem' or 'fem'");
  r.law = root.string("law");
  r.stop_reason = stop_reason_from_string(root.string("stop_reason"), source + ": stop_reason");
  r.solver_settings = root.object("solver_settings").value();
  r.solver_statistics = root.object("solver_statistics").value();
  r.timings = root.object("timings").value();

  read_sample_block(root, source, r);
  read_peak_block(root, source, r);
  r.energies = read_energies(root.object("energies"));
  r.energies_at_peak = read_energies(root.object("energies_at_peak"));

  read_bonds_block(root, source, r);
  if (version >= 3)
    r.platen_contacts = read_platen_contacts(root, "platen_contacts", r.sample.n_cells);
  // Optional (an addition within version 3: older files and DEM files have none).
  if (doc.contains("integration")) {
    const Object i = root.object("integration");
    r.integration.measured = true;
    r.integration.measure = i.string("measure");
    r.integration.error = i.number("error");
    r.integration.bound = i.number("bound");
    r.integration.converged = i.boolean("converged");
  }
  r.curve_csv = root.string("curve_csv");
  r.pvd = root.string("pvd");
  return r;
}

void write_result(const Result& result, const std::filesystem::path& path) {
  write_file_atomically(path, result_to_json_text(result));
}

Result read_result(const std::filesystem::path& path) {
  return result_from_json_text(json_format::read_text_file(path), path.string());
}

}  // namespace cellbreak::meshes
