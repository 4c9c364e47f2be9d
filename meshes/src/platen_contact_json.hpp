// The platen contact list as both result formats write it (result.json's platen_contacts,
// the limit file's contacts.points; docs/file-formats.md): private to meshes/.
#pragma once

#include <string>
#include <vector>

#include "cellbreak/meshes/result.hpp"
#include "json_format.hpp"

namespace cellbreak::meshes {

json_format::Ordered platen_contacts_json(const std::vector<PlatenContact>& contacts);

// The list at `parent`.`key`, each contact's cell checked against `n_cells`.
std::vector<PlatenContact> read_platen_contacts(const json_format::Object& parent,
                                                const std::string& key, int n_cells);

}  // namespace cellbreak::meshes
