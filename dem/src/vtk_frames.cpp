#include "vtk_frames.hpp"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <cmath>
#include <vector>

#include "cellbreak/meshes/vtk_output.hpp"

namespace cellbreak::dem {

void write_cells_vtp(const Frame& frame, const Bodies& bodies, const std::filesystem::path& path) {
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> polys;
  const auto n = static_cast<vtkIdType>(frame.x.size());
  vtkNew<vtkIntArray> id;
  id->SetName("id");
  id->SetNumberOfValues(n);
  vtkNew<vtkIntArray> fragment;
  fragment->SetName("fragment_id");
  fragment->SetNumberOfValues(n);
  vtkNew<vtkDoubleArray> velocity;
  velocity->SetName("velocity");
  velocity->SetNumberOfComponents(3);
  velocity->SetNumberOfTuples(n);
  std::vector<vtkIdType> ids;
  for (vtkIdType c = 0; c < n; ++c) {
    const double co = std::cos(frame.angle[c]), si = std::sin(frame.angle[c]);
    ids.clear();
    for (int v = bodies.vertex_begin[c]; v < bodies.vertex_begin[c + 1]; ++v) {
      const meshes::Vec2 p = to_world(frame.x[c], frame.y[c], co, si, bodies.local[v]);
      ids.push_back(points->InsertNextPoint(p.x, p.y, 0.0));
    }
    polys->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
    id->SetValue(c, static_cast<int>(c));
    fragment->SetValue(c, frame.fragment[c]);
    velocity->SetTuple3(c, frame.vx[c], frame.vy[c], 0.0);
  }
  vtkNew<vtkPolyData> data;
  data->SetPoints(points);
  data->SetPolys(polys);
  data->GetCellData()->AddArray(id);
  data->GetCellData()->AddArray(fragment);
  data->GetCellData()->AddArray(velocity);
  meshes::write_polydata_vtp(data, path);
}

void write_bonds_vtp(const Frame& frame, const meshes::Sample& sample,
                     const std::filesystem::path& path) {
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (std::size_t c = 0; c < frame.x.size(); ++c)
    points->InsertNextPoint(frame.x[c], frame.y[c], 0);
  vtkNew<vtkCellArray> lines;
  const auto nb = static_cast<vtkIdType>(sample.bonds.size());
  vtkNew<vtkDoubleArray> f_n;
  f_n->SetName("f_n");
  f_n->SetNumberOfValues(nb);
  vtkNew<vtkDoubleArray> f_t;
  f_t->SetName("f_t");
  f_t->SetNumberOfValues(nb);
  vtkNew<vtkIntArray> state;
  state->SetName("state");
  state->SetNumberOfValues(nb);
  for (vtkIdType k = 0; k < nb; ++k) {
    const vtkIdType ends[2] = {sample.bonds[k].cell_i, sample.bonds[k].cell_j};
    lines->InsertNextCell(2, ends);
    f_n->SetValue(k, frame.bonds[k].f_n);
    f_t->SetValue(k, frame.bonds[k].f_t);
    state->SetValue(k, static_cast<int>(frame.bonds[k].state));
  }
  vtkNew<vtkPolyData> data;
  data->SetPoints(points);
  data->SetLines(lines);
  data->GetCellData()->AddArray(f_n);
  data->GetCellData()->AddArray(f_t);
  data->GetCellData()->AddArray(state);
  meshes::write_polydata_vtp(data, path);
}

void write_interfaces(const Frame& frame, const meshes::Sample& sample,
                      const std::filesystem::path& path) {
  std::vector<meshes::InterfaceSegment> segments;
  segments.reserve(sample.bonds.size());
  const double gc = 2.0 * sample.material.gamma;
  for (std::size_t k = 0; k < sample.bonds.size(); ++k) {
    const BondFrame& b = frame.bonds[k];
    meshes::InterfaceSegment s;
    s.p0 = b.p0;
    s.p1 = b.p1;
    s.bond = static_cast<int>(k);
    s.state = b.state;
    s.w_over_gc = b.w / gc;
    s.f_n = b.f_n / sample.bonds[k].length;
    s.f_t = b.f_t / sample.bonds[k].length;
    segments.push_back(s);
  }
  meshes::write_interfaces_vtp(segments, path);
}

}  // namespace cellbreak::dem
