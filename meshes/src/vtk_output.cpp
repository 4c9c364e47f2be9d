#include "cellbreak/meshes/vtk_output.hpp"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataWriter.h>

#include <cmath>
#include <iomanip>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "cellbreak/meshes/atomic_file.hpp"
#include "cellbreak/meshes/geometry.hpp"

namespace cellbreak::meshes {

namespace {

vtkNew<vtkDoubleArray> double_array(const char* name, vtkIdType n) {
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->SetNumberOfValues(n);
  return a;
}

vtkNew<vtkIntArray> int_array(const char* name, vtkIdType n) {
  vtkNew<vtkIntArray> a;
  a->SetName(name);
  a->SetNumberOfValues(n);
  return a;
}

}  // namespace

void write_polydata_vtp(vtkPolyData* data, const std::filesystem::path& path) {
  // VTK renders into memory and the atomic writer puts it on disk: VTK's own file writing
  // reports a full disk badly (it can abort), and never touches the file system here.
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->WriteToOutputStringOn();
  writer->SetInputData(data);
  writer->SetDataModeToBinary();
  if (writer->Write() != 1) throw WriteError(path, "VTK could not render the file");
  write_file_atomically(path, writer->GetOutputString());
}

void write_sample_vtp(const Sample& sample, const std::filesystem::path& path) {
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(sample.vertices.size()));
  for (std::size_t i = 0; i < sample.vertices.size(); ++i) {
    points->SetPoint(static_cast<vtkIdType>(i), sample.vertices[i].x, sample.vertices[i].y, 0.0);
  }
  vtkNew<vtkCellArray> lines;
  for (const Bond& b : sample.bonds) {
    const vtkIdType ids[2] = {b.v0, b.v1};
    lines->InsertNextCell(2, ids);
  }
  vtkNew<vtkCellArray> polys;
  for (const auto& cell : sample.cells) {
    std::vector<vtkIdType> ids(cell.begin(), cell.end());
    polys->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
  }

  // vtkPolyData numbers its cells lines first, then polygons: cell data follows that order.
  // Arrays that do not apply to a kind of cell hold NaN (ParaView's "NaN colour").
  const auto nb = static_cast<vtkIdType>(sample.bonds.size());
  const auto n = nb + static_cast<vtkIdType>(sample.cells.size());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto kind = int_array("kind", n);  // 0 cell, 1 bond
  auto id = int_array("id", n);
  auto area = double_array("area", n);
  auto aspect = double_array("aspect_ratio", n);
  auto orientation = double_array("long_axis_angle", n);
  auto length = double_array("length", n);
  auto normal_angle = double_array("normal_angle", n);
  for (vtkIdType k = 0; k < nb; ++k) {
    const Bond& b = sample.bonds[static_cast<std::size_t>(k)];
    kind->SetValue(k, 1);
    id->SetValue(k, static_cast<int>(k));
    area->SetValue(k, nan);
    aspect->SetValue(k, nan);
    orientation->SetValue(k, nan);
    length->SetValue(k, b.length);
    normal_angle->SetValue(k, std::atan2(b.normal.y, b.normal.x) * 180.0 / std::numbers::pi);
  }
  for (std::size_t c = 0; c < sample.cells.size(); ++c) {
    const vtkIdType k = nb + static_cast<vtkIdType>(c);
    const CellShape shape = cell_shape(cell_polygon(sample, static_cast<int>(c)));
    kind->SetValue(k, 0);
    id->SetValue(k, static_cast<int>(c));
    area->SetValue(k, shape.area);
    aspect->SetValue(k, shape.long_size / shape.short_size);
    orientation->SetValue(k, shape.long_axis_angle * 180.0 / std::numbers::pi);
    length->SetValue(k, nan);
    normal_angle->SetValue(k, nan);
  }

  vtkNew<vtkPolyData> data;
  data->SetPoints(points);
  data->SetLines(lines);
  data->SetPolys(polys);
  for (vtkAbstractArray* a : std::initializer_list<vtkAbstractArray*>{
           kind, id, area, aspect, orientation, length, normal_angle}) {
    data->GetCellData()->AddArray(a);
  }
  write_polydata_vtp(data, path);
}

void write_interfaces_vtp(const std::vector<InterfaceSegment>& segments,
                          const std::filesystem::path& path) {
  const auto n = static_cast<vtkIdType>(segments.size());
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(2 * n);
  vtkNew<vtkCellArray> lines;
  auto bond = int_array("bond", n);
  auto state = int_array("state", n);
  auto w = double_array("w/Gc", n);
  auto fn = double_array("f_n", n);
  auto ft = double_array("f_t", n);
  for (vtkIdType k = 0; k < n; ++k) {
    const InterfaceSegment& s = segments[static_cast<std::size_t>(k)];
    points->SetPoint(2 * k, s.p0.x, s.p0.y, 0.0);
    points->SetPoint(2 * k + 1, s.p1.x, s.p1.y, 0.0);
    const vtkIdType ids[2] = {2 * k, 2 * k + 1};
    lines->InsertNextCell(2, ids);
    bond->SetValue(k, s.bond);
    state->SetValue(k, static_cast<int>(s.state));  // the BondStateKind order
    w->SetValue(k, s.w_over_gc);
    fn->SetValue(k, s.f_n);
    ft->SetValue(k, s.f_t);
  }
  vtkNew<vtkPolyData> data;
  data->SetPoints(points);
  data->SetLines(lines);
  for (vtkAbstractArray* a : std::initializer_list<vtkAbstractArray*>{bond, state, w, fn, ft}) {
    data->GetCellData()->AddArray(a);
  }
  write_polydata_vtp(data, path);
}

void write_pvd(const std::vector<PvdEntry>& entries, const std::filesystem::path& path) {
  std::ostringstream out;
  out << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      << "  <Collection>\n";
  out << std::setprecision(17);
  for (const PvdEntry& e : entries) {
    out << "    <DataSet timestep=\"" << e.time << "\" group=\"\" part=\"" << e.part << "\" file=\""
        << e.file << "\"/>\n";
  }
  out << "  </Collection>\n</VTKFile>\n";
  write_file_atomically(path, out.str());
}

}  // namespace cellbreak::meshes
