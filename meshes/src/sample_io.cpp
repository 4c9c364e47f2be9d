#include "cellbreak/meshes/sample_io.hpp"

#include <limits>

#include "cellbreak/meshes/atomic_file.hpp"
#include "cellbreak/meshes/error.hpp"
#include "cellbreak/meshes/quantity_range.hpp"
#include "cellbreak/meshes/sample_validation.hpp"
#include "json_format.hpp"
#include "material_json.hpp"

namespace cellbreak::meshes {

namespace {

using json_format::Object;
using json_format::Ordered;

Ordered vec_json(Vec2 v) {
  return Ordered::array({v.x, v.y});
}

Ordered loading_json(const Loading& l) {
  Ordered j;
  j["load_increment"] = l.load_increment;
  j["time_step"] = l.time_step;
  j["platen_friction"] = l.platen_friction;
  return j;
}

Ordered generation_json(const Generation& g) {
  Ordered j;
  j["eta_target"] = g.eta_target;
  j["eta_measured"] = g.eta_measured;
  j["stretch"] = g.stretch;
  j["seed"] = g.seed;
  j["configuration"] = g.configuration;
  j["theta_deg"] = g.theta_deg;
  j["n_reference"] = g.n_reference;
  j["n_cells"] = g.n_cells;
  j["lloyd_iterations"] = g.lloyd_iterations;
  j["boundary_segments"] = g.boundary_segments;
  j["total_bond_length"] = g.total_bond_length;
  j["reference_bond_length"] = g.reference_bond_length;
  return j;
}

Vec2 read_vec(const nlohmann::json& v, const std::string& source, const std::string& field) {
  if (!v.is_array() || v.size() != 2) throw InputError(source + ": " + field + ": expected [x, y]");
  return {json_format::number_at(v, 0, source, field), json_format::number_at(v, 1, source, field)};
}

int read_index(const nlohmann::json& array, std::size_t i, const std::string& source,
               const std::string& field) {
  const std::int64_t k = json_format::integer_at(array, i, source, field);
  if (k < 0 || k > std::numeric_limits<int>::max()) {
    throw InputError(source + ": " + field + "[" + std::to_string(i) + "]: index out of range");
  }
  return static_cast<int>(k);
}

// An integer field checked against its range before it is narrowed to int.
int read_int(const Object& o, const std::string& key, const QuantityRange& range) {
  return static_cast<int>(require_integer_in_range(o.number(key), range, o.source(), o.field(key)));
}

}  // namespace

std::string sample_to_json_text(const Sample& sample) {
  Ordered doc;
  doc["format"] = kSampleFormat;
  doc["version"] = kSampleVersion;
  Ordered geometry;
  geometry["diameter"] = sample.diameter;
  Ordered vertices = Ordered::array();
  for (const Vec2& v : sample.vertices) vertices.push_back(vec_json(v));
  geometry["vertices"] = std::move(vertices);
  Ordered cells = Ordered::array();
  for (const auto& cell : sample.cells) cells.push_back(cell);
  geometry["cells"] = std::move(cells);
  Ordered bonds = Ordered::array();
  for (const Bond& b : sample.bonds) {
    Ordered jb;
    jb["cells"] = Ordered::array({b.cell_i, b.cell_j});
    jb["vertices"] = Ordered::array({b.v0, b.v1});
    jb["length"] = b.length;
    jb["normal"] = vec_json(b.normal);
    bonds.push_back(std::move(jb));
  }
  geometry["bonds"] = std::move(bonds);
  doc["geometry"] = std::move(geometry);
  doc["generation"] = generation_json(sample.generation);
  doc["material"] = material_json(sample.material);
  doc["loading"] = loading_json(sample.loading);
  return json_format::dump(doc);
}

Sample sample_from_json_text(const std::string& text, const std::string& source) {
  const nlohmann::json doc = json_format::parse(text, source);
  const Object root(doc, source, "");
  json_format::require_format(root, kSampleFormat, kSampleVersion);

  Sample sample;
  const Object geometry = root.object("geometry");
  sample.diameter = geometry.number("diameter");

  const auto& vertices = geometry.array("vertices");
  sample.vertices.reserve(vertices.size());
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    sample.vertices.push_back(
        read_vec(vertices[i], source, geometry.field("vertices") + "[" + std::to_string(i) + "]"));
  }
  const auto& cells = geometry.array("cells");
  sample.cells.reserve(cells.size());
  for (std::size_t c = 0; c < cells.size(); ++c) {
    const std::string field = geometry.field("cells") + "[" + std::to_string(c) + "]";
    if (!cells[c].is_array()) throw InputError(source + ": " + field + ": expected an array");
    std::vector<int> cell;
    cell.reserve(cells[c].size());
    for (std::size_t k = 0; k < cells[c].size(); ++k) {
      cell.push_back(read_index(cells[c], k, source, field));
    }
    sample.cells.push_back(std::move(cell));
  }
  const auto& bonds = geometry.array("bonds");
  sample.bonds.reserve(bonds.size());
  for (std::size_t k = 0; k < bonds.size(); ++k) {
    const Object jb(bonds[k], source, geometry.field("bonds") + "[" + std::to_string(k) + "]");
    Bond b;
    const auto& bc = jb.array("cells");
    const auto& bv = jb.array("vertices");
    if (bc.size() != 2) jb.fail("cells", "expected [i, j]");
    if (bv.size() != 2) jb.fail("vertices", "expected [v0, v1]");
    b.cell_i = read_index(bc, 0, source, jb.field("cells"));
    b.cell_j = read_index(bc, 1, source, jb.field("cells"));
    b.v0 = read_index(bv, 0, source, jb.field("vertices"));
    b.v1 = read_index(bv, 1, source, jb.field("vertices"));
    b.length = jb.number("length");
    b.normal = read_vec(jb.at("normal"), source, jb.field("normal"));
    sample.bonds.push_back(b);
  }

  const Object g = root.object("generation");
  Generation& gen = sample.generation;
  gen.eta_target = g.number("eta_target");
  gen.eta_measured = g.number("eta_measured");
  gen.stretch = g.number("stretch");
  gen.seed = g.unsigned_integer("seed");
  gen.configuration = read_int(g, "configuration", ranges::configuration);
  gen.theta_deg = g.number("theta_deg");
  gen.n_reference = read_int(g, "n_reference", ranges::n_reference);
  gen.n_cells = read_int(g, "n_cells", ranges::n_cells);
  gen.lloyd_iterations = read_int(g, "lloyd_iterations", ranges::lloyd_iterations);
  gen.boundary_segments = read_int(g, "boundary_segments", ranges::polygon_sides);
  gen.total_bond_length = g.number("total_bond_length");
  gen.reference_bond_length = g.number("reference_bond_length");

  sample.material = read_material(root.object("material"));

  const Object l = root.object("loading");
  sample.loading.load_increment = l.number("load_increment");
  sample.loading.time_step = l.number("time_step");
  sample.loading.platen_friction = l.number("platen_friction");

  validate_sample(sample, source);
  return sample;
}

void write_sample(const Sample& sample, const std::filesystem::path& path) {
  write_file_atomically(path, sample_to_json_text(sample));
}

Sample read_sample(const std::filesystem::path& path) {
  return sample_from_json_text(json_format::read_text_file(path), path.string());
}

}  // namespace cellbreak::meshes
