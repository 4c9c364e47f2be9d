// Which boundary vertices of a sample touch the platens: the contact set the limit load
// depends on (docs/limit.md). Either the vertices within a gap of the lowest and highest points
// of the sample as made (the initial contacts), or the set a method recorded at its Fc state
// (result.json's platen_contacts). A contact is a (cell, vertex) pair: a boundary vertex shared
// by two cells gives each cell its own contact, as in the DEM's detection. Bad sets (a vertex
// that is not on the boundary of its cell, an empty platen) are InputError.
#pragma once

#include <string>
#include <vector>

#include "cellbreak/meshes/result.hpp"
#include "cellbreak/meshes/sample.hpp"

namespace cellbreak::limit {

struct PlatenVertex {
  meshes::Platen platen = meshes::Platen::kBottom;
  int cell = 0;
  int vertex = 0;  // sample vertex index, on a boundary edge of `cell`
};

// The default gap of the initial contacts, over the diameter: the DEM's viability gap
// (1e-3 of its alert distance 1e-3 d, docs/dem.md), so that the initial set is the one the DEM
// starts with.
inline constexpr double kDefaultContactGapOverDiameter = 1e-6;

// Per cell, the vertices on its boundary edges (edges no bond covers), ascending.
std::vector<std::vector<int>> boundary_vertices_by_cell(const meshes::Sample& sample);

// Every (cell, boundary vertex) within `gap` (m) of the lowest (bottom platen) or highest (top
// platen) vertex of the sample; bottom first, then by cell and vertex.
std::vector<PlatenVertex> initial_contacts(const meshes::Sample& sample, double gap);

// The contacts a method recorded, checked against the sample (`source` names the file in
// errors); duplicates are dropped, the order is that of initial_contacts.
std::vector<PlatenVertex> contacts_from_result(const meshes::Sample& sample,
                                               const std::vector<meshes::PlatenContact>& recorded,
                                               const std::string& source);

// Throws InputError (naming `source`) unless every contact is a boundary vertex of its cell and
// both platens have at least one.
void validate_contacts(const meshes::Sample& sample, const std::vector<PlatenVertex>& contacts,
                       const std::string& source);

}  // namespace cellbreak::limit
