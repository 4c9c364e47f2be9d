#include "cellbreak/meshes/vtk_input.hpp"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "cellbreak/meshes/error.hpp"

namespace cellbreak::meshes {

namespace fs = std::filesystem;

namespace {

// The value of attribute `name` in one XML tag, "" when absent.
std::string attribute(const std::string& tag, const std::string& name) {
  const std::string key = " " + name + "=\"";
  const auto at = tag.find(key);
  if (at == std::string::npos) return {};
  const auto start = at + key.size();
  const auto end = tag.find('"', start);
  return end == std::string::npos ? std::string() : tag.substr(start, end - start);
}

}  // namespace

std::vector<PvdEntry> read_pvd(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path.string() + ": cannot read the .pvd collection");
  std::stringstream text;
  text << in.rdbuf();
  const std::string s = text.str();
  if (s.find("type=\"Collection\"") == std::string::npos) {
    throw InputError(path.string() + ": not a VTK Collection (.pvd)");
  }
  std::vector<PvdEntry> entries;
  for (auto at = s.find("<DataSet"); at != std::string::npos; at = s.find("<DataSet", at + 1)) {
    const auto end = s.find('>', at);
    if (end == std::string::npos) throw InputError(path.string() + ": unterminated DataSet");
    const std::string tag = s.substr(at, end - at);
    PvdEntry e;
    const std::string time = attribute(tag, "timestep"), file = attribute(tag, "file");
    char* stop = nullptr;
    e.time = std::strtod(time.c_str(), &stop);
    if (time.empty() || *stop != '\0' || !std::isfinite(e.time)) {
      throw InputError(path.string() + ": DataSet timestep '" + time + "' is not a finite number");
    }
    if (file.empty()) throw InputError(path.string() + ": DataSet without a file");
    e.file = file;
    e.part = std::atoi(attribute(tag, "part").c_str());
    entries.push_back(e);
  }
  return entries;
}

std::vector<BondStateKind> read_interface_states(const fs::path& path, int n_bonds) {
  vtkNew<vtkXMLPolyDataReader> reader;
  if (!fs::exists(path) || reader->CanReadFile(path.c_str()) == 0) {
    throw InputError(path.string() + ": not a readable VTK polydata (.vtp) file");
  }
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkPolyData* data = reader->GetOutput();
  vtkDataArray* bond = data->GetCellData()->GetArray("bond");
  vtkDataArray* state = data->GetCellData()->GetArray("state");
  if (bond == nullptr || state == nullptr) {
    throw InputError(path.string() + ": cell array 'bond' or 'state' missing");
  }
  // Per bond: pieces seen, pieces broken, any piece not intact.
  std::vector<int> pieces(static_cast<std::size_t>(n_bonds), 0), broken(pieces), damaged(pieces);
  for (vtkIdType k = 0; k < bond->GetNumberOfTuples(); ++k) {
    const double b = bond->GetComponent(k, 0), st = state->GetComponent(k, 0);
    if (!(b >= 0 && b < n_bonds) || !(st == 0 || st == 1 || st == 2)) {
      throw InputError(path.string() + ": segment " + std::to_string(k) +
                       ": bond or state out of range");
    }
    const auto i = static_cast<std::size_t>(b);
    ++pieces[i];
    broken[i] += st == 2 ? 1 : 0;
    damaged[i] += st != 0 ? 1 : 0;
  }
  std::vector<BondStateKind> states(static_cast<std::size_t>(n_bonds), BondStateKind::kIntact);
  for (std::size_t i = 0; i < states.size(); ++i) {
    if (pieces[i] > 0 && broken[i] == pieces[i]) {
      states[i] = BondStateKind::kBroken;
    } else if (damaged[i] > 0) {
      states[i] = BondStateKind::kYielding;
    }
  }
  return states;
}

}  // namespace cellbreak::meshes
