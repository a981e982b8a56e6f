// vbeltcore — output of section temperature fields and histories:
// VTK UnstructuredGrid (.vtu, ASCII XML, opens in ParaView; P2 meshes as
// VTK_QUADRATIC_TRIANGLE) and plain CSV. Every file is written atomically: to
// "<path>.tmp" first, then renamed over `path`, so a reader never sees a
// half-written file. Failures throw IoError naming the file.
#pragma once

#include <string>
#include <vector>

#include "vbelt/thermal/heat_solver.hpp"
#include "vbelt/thermal/mesh.hpp"

namespace vbelt::thermal {

/// Nodal temperature [K] written as point data "temperature_K" and
/// "temperature_C"; cell data "material" (region index).
void write_vtu(const std::string& path, const Mesh& mesh, const std::vector<double>& temperature);

/// CSV "x_m,y_m,temperature_K,temperature_C", one row per node.
void write_field_csv(const std::string& path, const Mesh& mesh, const std::vector<double>& temperature);

/// CSV "time_s,max_K,mean_K,<sensor>_K,max_C,mean_C,<sensor>_C", one row per recorded time.
void write_history_csv(const std::string& path, const TransientResult& result);

/// Write `content` to `path` atomically (temporary file, then rename).
void write_file_atomically(const std::string& path, const std::string& content);

}  // namespace vbelt::thermal
