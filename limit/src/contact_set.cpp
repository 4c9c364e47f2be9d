#include "cellbreak/limit/contact_set.hpp"

#include <algorithm>
#include <tuple>
#include <utility>

#include "cellbreak/meshes/error.hpp"
#include "cellbreak/meshes/platen_contact_set.hpp"

namespace cellbreak::limit {

namespace {

bool contact_less(const PlatenVertex& a, const PlatenVertex& b) {
  return std::make_tuple(a.platen != meshes::Platen::kBottom, a.cell, a.vertex) <
         std::make_tuple(b.platen != meshes::Platen::kBottom, b.cell, b.vertex);
}

bool contact_equal(const PlatenVertex& a, const PlatenVertex& b) {
  return a.platen == b.platen && a.cell == b.cell && a.vertex == b.vertex;
}

}  // namespace

std::vector<std::vector<int>> boundary_vertices_by_cell(const meshes::Sample& sample) {
  const auto edges = meshes::boundary_edges_by_cell(sample);
  std::vector<std::vector<int>> out(edges.size());
  for (std::size_t c = 0; c < edges.size(); ++c) {
    for (const meshes::Edge& e : edges[c]) {
      out[c].push_back(e.v0);
      out[c].push_back(e.v1);
    }
    std::sort(out[c].begin(), out[c].end());
    out[c].erase(std::unique(out[c].begin(), out[c].end()), out[c].end());
  }
  return out;
}

std::vector<PlatenVertex> initial_contacts(const meshes::Sample& sample, double gap) {
  if (!(gap >= 0.0)) throw InputError("contact gap: expected a finite number >= 0");
  double y_min = 0.0, y_max = 0.0;
  bool first = true;
  for (const std::vector<int>& cell : sample.cells) {
    for (const int v : cell) {
      const double y = sample.vertices[static_cast<std::size_t>(v)].y;
      y_min = first ? y : std::min(y_min, y);
      y_max = first ? y : std::max(y_max, y);
      first = false;
    }
  }
  const auto boundary = boundary_vertices_by_cell(sample);
  std::vector<PlatenVertex> out;
  for (const meshes::Platen platen : {meshes::Platen::kBottom, meshes::Platen::kTop}) {
    for (std::size_t c = 0; c < boundary.size(); ++c) {
      for (const int v : boundary[c]) {
        const double y = sample.vertices[static_cast<std::size_t>(v)].y;
        const double g = platen == meshes::Platen::kBottom ? y - y_min : y_max - y;
        if (g <= gap) out.push_back({platen, static_cast<int>(c), v});
      }
    }
  }
  return out;
}

void validate_contacts(const meshes::Sample& sample, const std::vector<PlatenVertex>& contacts,
                       const std::string& source) {
  const auto boundary = boundary_vertices_by_cell(sample);
  bool bottom = false, top = false;
  for (std::size_t k = 0; k < contacts.size(); ++k) {
    const PlatenVertex& c = contacts[k];
    const std::string where = source + ": platen contact " + std::to_string(k) + " (cell " +
                              std::to_string(c.cell) + ", vertex " + std::to_string(c.vertex) + ")";
    if (c.cell < 0 || c.cell >= static_cast<int>(sample.cells.size())) {
      throw InputError(where + ": not a cell of the sample");
    }
    const auto& list = boundary[static_cast<std::size_t>(c.cell)];
    if (!std::binary_search(list.begin(), list.end(), c.vertex)) {
      throw InputError(where + ": not a boundary vertex of that cell");
    }
    (c.platen == meshes::Platen::kBottom ? bottom : top) = true;
  }
  if (contacts.empty()) throw InputError(source + ": empty platen contact set");
  if (!bottom || !top) {
    throw InputError(source + ": no contact on the " + std::string(bottom ? "top" : "bottom") +
                     " platen");
  }
}

std::vector<PlatenVertex> contacts_from_result(const meshes::Sample& sample,
                                               const std::vector<meshes::PlatenContact>& recorded,
                                               const std::string& source) {
  std::vector<PlatenVertex> out;
  out.reserve(recorded.size());
  for (const meshes::PlatenContact& c : recorded) out.push_back({c.platen, c.cell, c.vertex});
  std::sort(out.begin(), out.end(), contact_less);
  out.erase(std::unique(out.begin(), out.end(), contact_equal), out.end());
  validate_contacts(sample, out, source);
  return out;
}

}  // namespace cellbreak::limit
