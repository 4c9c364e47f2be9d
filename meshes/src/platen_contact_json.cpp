#include "platen_contact_json.hpp"

namespace cellbreak::meshes {

using json_format::Object;
using json_format::Ordered;

Ordered platen_contacts_json(const std::vector<PlatenContact>& contacts) {
  Ordered list = Ordered::array();
  for (const PlatenContact& c : contacts) {
    Ordered jc;
    jc["platen"] = to_string(c.platen);
    jc["vertex"] = c.vertex;
    jc["cell"] = c.cell;
    jc["position"] = Ordered::array({c.position.x, c.position.y});
    jc["force"] = Ordered::array({c.force.x, c.force.y});
    list.push_back(std::move(jc));
  }
  return list;
}

std::vector<PlatenContact> read_platen_contacts(const Object& parent, const std::string& key,
                                                int n_cells) {
  const auto& list = parent.array(key);
  std::vector<PlatenContact> out;
  for (std::size_t k = 0; k < list.size(); ++k) {
    const Object jc(list[k], parent.source(), parent.field(key) + "[" + std::to_string(k) + "]");
    PlatenContact c;
    c.platen = platen_from_string(jc.string("platen"), jc.source() + ": " + jc.field("platen"));
    c.vertex = static_cast<int>(jc.integer("vertex"));
    c.cell = static_cast<int>(jc.integer("cell"));
    if (c.cell < 0 || c.cell >= n_cells) jc.fail("cell", "not a cell of the sample");
    if (c.vertex < 0) jc.fail("vertex", "expected a vertex index >= 0");
    c.position = json_format::vec2_at(jc, "position");
    c.force = json_format::vec2_at(jc, "force");
    out.push_back(c);
  }
  return out;
}

}  // namespace cellbreak::meshes
