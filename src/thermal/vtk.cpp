// vbeltcore — VTK .vtu and CSV writers (see vtk.hpp).
#include "vbelt/thermal/vtk.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <system_error>

#include "vbelt/core/error.hpp"

namespace vbelt::thermal {

void write_file_atomically(const std::string& path, const std::string& content) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  std::error_code ec;
  if (target.has_parent_path()) fs::create_directories(target.parent_path(), ec);
  const fs::path tmp = target.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw IoError("cannot open '" + tmp.string() + "' for writing");
    out << content;
    out.flush();
    if (!out) throw IoError("error while writing '" + tmp.string() + "'");
  }
  fs::rename(tmp, target, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw IoError("cannot rename '" + tmp.string() + "' to '" + path + "'");
  }
}

namespace {
void check_size(const Mesh& mesh, const std::vector<double>& T, const std::string& path) {
  if (T.size() != mesh.num_nodes())
    throw InvalidInput("writing '" + path + "': field has " + std::to_string(T.size()) + " values, mesh has " +
                       std::to_string(mesh.num_nodes()) + " nodes");
}
}  // namespace

void write_vtu(const std::string& path, const Mesh& mesh, const std::vector<double>& T) {
  check_size(mesh, T, path);
  const int npt = mesh.nodes_per_triangle();
  std::ostringstream s;
  s << std::setprecision(10);
  s << "<?xml version=\"1.0\"?>\n"
    << "<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
    << "<UnstructuredGrid>\n"
    << "<Piece NumberOfPoints=\"" << mesh.num_nodes() << "\" NumberOfCells=\"" << mesh.num_triangles() << "\">\n"
    << "<PointData Scalars=\"temperature_K\">\n"
    << "<DataArray type=\"Float64\" Name=\"temperature_K\" format=\"ascii\">\n";
  for (double v : T) s << v << "\n";
  s << "</DataArray>\n<DataArray type=\"Float64\" Name=\"temperature_C\" format=\"ascii\">\n";
  for (double v : T) s << v - 273.15 << "\n";
  s << "</DataArray>\n</PointData>\n<CellData Scalars=\"material\">\n"
    << "<DataArray type=\"Int32\" Name=\"material\" format=\"ascii\">\n";
  for (int m : mesh.triangle_material) s << m << "\n";
  s << "</DataArray>\n</CellData>\n<Points>\n"
    << "<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (const auto& p : mesh.nodes) s << p.x << " " << p.y << " 0\n";
  s << "</DataArray>\n</Points>\n<Cells>\n<DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">\n";
  for (const auto& t : mesh.triangles) {
    for (int i = 0; i < npt; ++i) s << t[i] << (i + 1 < npt ? " " : "\n");
  }
  s << "</DataArray>\n<DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">\n";
  for (std::size_t k = 0; k < mesh.num_triangles(); ++k) s << (k + 1) * npt << "\n";
  s << "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  const int type = npt == 3 ? 5 : 22;  // VTK_TRIANGLE, VTK_QUADRATIC_TRIANGLE
  for (std::size_t k = 0; k < mesh.num_triangles(); ++k) s << type << "\n";
  s << "</DataArray>\n</Cells>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
  write_file_atomically(path, s.str());
}

void write_field_csv(const std::string& path, const Mesh& mesh, const std::vector<double>& T) {
  check_size(mesh, T, path);
  std::ostringstream s;
  s << std::setprecision(10) << "x_m,y_m,temperature_K,temperature_C\n";
  for (std::size_t i = 0; i < mesh.num_nodes(); ++i)
    s << mesh.nodes[i].x << "," << mesh.nodes[i].y << "," << T[i] << "," << T[i] - 273.15 << "\n";
  write_file_atomically(path, s.str());
}

void write_history_csv(const std::string& path, const TransientResult& r) {
  std::ostringstream s;
  s << std::setprecision(10);
  const std::string sn = r.sensor_name.empty() ? "sensor" : r.sensor_name;
  s << "time_s,max_K,mean_K," << sn << "_K,max_C,mean_C," << sn << "_C\n";
  for (std::size_t k = 0; k < r.times.size(); ++k)
    s << r.times[k] << "," << r.max_temperature[k] << "," << r.mean_temperature[k] << ","
      << r.sensor_temperature[k] << "," << r.max_temperature[k] - 273.15 << ","
      << r.mean_temperature[k] - 273.15 << "," << r.sensor_temperature[k] - 273.15 << "\n";
  write_file_atomically(path, s.str());
}

}  // namespace vbelt::thermal
