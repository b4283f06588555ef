#include "io/vtk_mesh_io.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkSmartPointer.h>
#include <vtkPolyData.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLPolyDataWriter.h>
#include <vtkXMLUnstructuredGridReader.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <fstream>
#include <iterator>
#include <regex>

#include <Eigen/Geometry>
#include <fmt/format.h>

#include "core/atomic_output.h"
#include "core/error.h"

namespace pneuma::io {
namespace fs = std::filesystem;

namespace {

vtkNew<vtkPoints> make_points(const meshing::TetMesh& m) {
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  pts->SetNumberOfPoints(static_cast<vtkIdType>(m.points.size()));
  for (std::size_t i = 0; i < m.points.size(); ++i)
    pts->SetPoint(static_cast<vtkIdType>(i), m.points[i].x(), m.points[i].y(), m.points[i].z());
  return pts;
}

template <typename Writer, typename Data>
void write_xml(Data* data, const fs::path& file) {
  AtomicOutput out(file);
  vtkNew<Writer> w;
  w->SetFileName(out.temp_path().c_str());
  w->SetInputData(data);
  w->SetDataModeToAppended();
  w->EncodeAppendedDataOff();
  w->SetCompressorTypeToZLib();
  if (w->Write() != 1) throw Error(file.string() + ": cannot write the VTK file");
  out.commit();
}

// One-component integer and double arrays and three-component arrays of `data` into `out`
// (CellFields or PointFields), each checked to have one value per cell or point.
template <typename Fields>
void read_arrays(vtkFieldData* data, vtkIdType count, const char* what, const std::string& skip, const fs::path& file, Fields& out) {
  for (int a = 0; a < data->GetNumberOfArrays(); ++a) {
    vtkDataArray* arr = data->GetArray(a);
    if (!arr || !arr->GetName() || arr->GetName() == skip) continue;
    const std::string name = arr->GetName();
    const vtkIdType n = arr->GetNumberOfTuples();
    if (n != count) throw InputError(fmt::format("{}: {} array '{}' has {} values for {} {}s", file.string(), what, name, n, count, what));
    if (auto* ia = vtkIntArray::SafeDownCast(arr); ia && ia->GetNumberOfComponents() == 1) {
      std::vector<int> v(static_cast<std::size_t>(n));
      for (vtkIdType i = 0; i < n; ++i) v[static_cast<std::size_t>(i)] = ia->GetValue(i);
      out.ints.emplace_back(name, std::move(v));
    } else if (auto* da = vtkDoubleArray::SafeDownCast(arr); da && da->GetNumberOfComponents() == 1) {
      std::vector<double> v(static_cast<std::size_t>(n));
      for (vtkIdType i = 0; i < n; ++i) v[static_cast<std::size_t>(i)] = da->GetValue(i);
      out.scalars.emplace_back(name, std::move(v));
    } else if (arr->GetNumberOfComponents() == 3) {
      std::vector<Eigen::Vector3d> v(static_cast<std::size_t>(n));
      for (vtkIdType i = 0; i < n; ++i) arr->GetTuple(i, v[static_cast<std::size_t>(i)].data());
      out.vectors.emplace_back(name, std::move(v));
    }
  }
}

}  // namespace

void write_mesh_vtu(const meshing::TetMesh& m, const fs::path& file, const CellFields& extra, const PointFields& point_fields) {
  vtkNew<vtkUnstructuredGrid> grid;
  grid->SetPoints(make_points(m));
  grid->Allocate(static_cast<vtkIdType>(m.tets.size()));
  vtkNew<vtkIntArray> label;
  label->SetName("label");
  label->SetNumberOfValues(static_cast<vtkIdType>(m.tets.size()));
  for (std::size_t t = 0; t < m.tets.size(); ++t) {
    const vtkIdType ids[4] = {m.tets[t][0], m.tets[t][1], m.tets[t][2], m.tets[t][3]};
    grid->InsertNextCell(VTK_TETRA, 4, ids);
    label->SetValue(static_cast<vtkIdType>(t), m.tet_label[t]);
  }
  grid->GetCellData()->AddArray(label);
  const auto n = static_cast<vtkIdType>(m.tets.size());
  auto add_scalars = [&](auto array, const std::string& name, const auto& values) {
    if (values.size() != m.tets.size()) throw Error("cell array " + name + ": one value per element expected");
    array->SetName(name.c_str());
    array->SetNumberOfValues(n);
    for (vtkIdType i = 0; i < n; ++i) array->SetValue(i, values[static_cast<std::size_t>(i)]);
    grid->GetCellData()->AddArray(array);
  };
  for (const auto& [name, values] : extra.ints) add_scalars(vtkSmartPointer<vtkIntArray>::New(), name, values);
  for (const auto& [name, values] : extra.scalars) add_scalars(vtkSmartPointer<vtkDoubleArray>::New(), name, values);
  for (const auto& [name, values] : extra.vectors) {
    if (values.size() != m.tets.size()) throw Error("cell array " + name + ": one vector per element expected");
    vtkNew<vtkDoubleArray> a;
    a->SetName(name.c_str());
    a->SetNumberOfComponents(3);
    a->SetNumberOfTuples(n);
    for (vtkIdType i = 0; i < n; ++i) a->SetTuple(i, values[static_cast<std::size_t>(i)].data());
    grid->GetCellData()->AddArray(a);
  }
  for (const auto& [name, values] : extra.tensors) {
    if (values.size() != m.tets.size()) throw Error("cell array " + name + ": one tensor per element expected");
    vtkNew<vtkDoubleArray> a;
    a->SetName(name.c_str());
    a->SetNumberOfComponents(9);
    a->SetNumberOfTuples(n);
    for (vtkIdType i = 0; i < n; ++i)
      for (int c = 0; c < 9; ++c) a->SetTypedComponent(i, c, values[static_cast<std::size_t>(i)](c / 3, c % 3));
    grid->GetCellData()->AddArray(a);
  }
  const auto np = static_cast<vtkIdType>(m.points.size());
  auto add_point_scalars = [&](auto array, const std::string& name, const auto& values) {
    if (values.size() != m.points.size()) throw Error("point array " + name + ": one value per node expected");
    array->SetName(name.c_str());
    array->SetNumberOfValues(np);
    for (vtkIdType i = 0; i < np; ++i) array->SetValue(i, values[static_cast<std::size_t>(i)]);
    grid->GetPointData()->AddArray(array);
  };
  for (const auto& [name, values] : point_fields.ints) add_point_scalars(vtkSmartPointer<vtkIntArray>::New(), name, values);
  for (const auto& [name, values] : point_fields.scalars) add_point_scalars(vtkSmartPointer<vtkDoubleArray>::New(), name, values);
  for (const auto& [name, values] : point_fields.vectors) {
    if (values.size() != m.points.size()) throw Error("point array " + name + ": one vector per node expected");
    vtkNew<vtkDoubleArray> a;
    a->SetName(name.c_str());
    a->SetNumberOfComponents(3);
    a->SetNumberOfTuples(np);
    for (vtkIdType i = 0; i < np; ++i) a->SetTuple(i, values[static_cast<std::size_t>(i)].data());
    grid->GetPointData()->AddArray(a);
  }
  write_xml<vtkXMLUnstructuredGridWriter>(grid.GetPointer(), file);
}

void write_surfaces_vtp(const meshing::TetMesh& m, const fs::path& file) {
  vtkNew<vtkPolyData> poly;
  poly->SetPoints(make_points(m));
  vtkNew<vtkCellArray> tris;
  vtkNew<vtkIntArray> labels;
  labels->SetName("labels");
  labels->SetNumberOfComponents(2);
  labels->SetNumberOfTuples(static_cast<vtkIdType>(m.triangles.size()));
  for (std::size_t f = 0; f < m.triangles.size(); ++f) {
    const vtkIdType ids[3] = {m.triangles[f][0], m.triangles[f][1], m.triangles[f][2]};
    tris->InsertNextCell(3, ids);
    labels->SetTypedComponent(static_cast<vtkIdType>(f), 0, m.triangle_labels[f][0]);
    labels->SetTypedComponent(static_cast<vtkIdType>(f), 1, m.triangle_labels[f][1]);
  }
  poly->SetPolys(tris);
  poly->GetCellData()->AddArray(labels);
  write_xml<vtkXMLPolyDataWriter>(poly.GetPointer(), file);
}

meshing::TetMesh read_mesh_vtu(const fs::path& file, CellFields* extra) { return read_mesh_vtu(file, extra, nullptr); }

meshing::TetMesh read_mesh_vtu(const fs::path& file, CellFields* extra, PointFields* point_fields) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) throw InputError(file.string() + ": no such file");
  vtkNew<vtkXMLUnstructuredGridReader> r;
  if (!r->CanReadFile(file.c_str())) throw InputError(file.string() + ": not a VTK unstructured-grid file");
  r->SetFileName(file.c_str());
  r->Update();
  vtkUnstructuredGrid* g = r->GetOutput();
  auto* label = vtkIntArray::SafeDownCast(g->GetCellData()->GetArray("label"));
  if (!label) throw InputError(file.string() + ": no integer cell data 'label'");
  meshing::TetMesh m;
  for (vtkIdType i = 0; i < g->GetNumberOfPoints(); ++i) {
    double p[3];
    g->GetPoint(i, p);
    m.points.emplace_back(p[0], p[1], p[2]);
  }
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < g->GetNumberOfCells(); ++c) {
    if (g->GetCellType(c) != VTK_TETRA) throw InputError(fmt::format("{}: cell {} is not a tetrahedron", file.string(), c));
    g->GetCellPoints(c, ids);
    m.tets.push_back({static_cast<int>(ids->GetId(0)), static_cast<int>(ids->GetId(1)), static_cast<int>(ids->GetId(2)),
                      static_cast<int>(ids->GetId(3))});
    m.tet_label.push_back(label->GetValue(c));
    // An inside-out or flat element would enter every integral with the wrong sign.
    const auto& t = m.tets.back();
    const auto& x0 = m.points[static_cast<std::size_t>(t[0])];
    const double volume = (m.points[static_cast<std::size_t>(t[1])] - x0)
                              .dot((m.points[static_cast<std::size_t>(t[2])] - x0).cross(m.points[static_cast<std::size_t>(t[3])] - x0)) / 6;
    if (!(volume > 0))
      throw InputError(fmt::format("{}: cell {} is inverted or flat (volume {:.3g} mm^3): the mesh must be positively oriented", file.string(), c, volume));
  }
  if (extra) read_arrays(g->GetCellData(), g->GetNumberOfCells(), "cell", "label", file, *extra);
  if (point_fields) read_arrays(g->GetPointData(), g->GetNumberOfPoints(), "point", "", file, *point_fields);
  return m;
}

void write_pvd(const fs::path& file, const std::vector<std::pair<double, std::string>>& files) {
  std::string xml = "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n  <Collection>\n";
  for (const auto& [t, name] : files) xml += fmt::format("    <DataSet timestep=\"{:.9g}\" part=\"0\" file=\"{}\"/>\n", t, name);
  xml += "  </Collection>\n</VTKFile>\n";
  write_file_atomic(file, xml);
}

std::vector<std::pair<double, fs::path>> read_pvd(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string() + ": cannot open the ParaView collection");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (text.find("type=\"Collection\"") == std::string::npos) throw InputError(file.string() + ": not a ParaView collection (.pvd)");
  std::vector<std::pair<double, fs::path>> out;
  const std::regex dataset("<DataSet\\b([^>]*)>");
  const std::regex time_attr("timestep=\"([^\"]*)\""), file_attr("file=\"([^\"]*)\"");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), dataset); it != std::sregex_iterator(); ++it) {
    const std::string attrs = (*it)[1];
    std::smatch t, f;
    if (!std::regex_search(attrs, t, time_attr) || !std::regex_search(attrs, f, file_attr))
      throw InputError(file.string() + ": a DataSet without timestep or file");
    double time = 0;
    try {
      time = std::stod(t[1].str());
    } catch (const std::exception&) {
      throw InputError(file.string() + ": timestep '" + t[1].str() + "' is not a number");
    }
    out.emplace_back(time, file.parent_path() / f[1].str());
  }
  if (out.empty()) throw InputError(file.string() + ": the collection lists no data sets");
  return out;
}

}  // namespace pneuma::io
