// read_mesh_file: the reader of each format (mesh_formats.h) chosen by the file's extension.
#include "holdfast/mesh_io.h"

#include "holdfast/errors.h"
#include "holdfast/mesh_formats.h"
#include "holdfast/model_io.h"

#include <algorithm>
#include <fstream>
#include <limits>

namespace holdfast {
namespace mesh_formats {

void add_polygon(RawMesh& mesh, const std::vector<long long>& ids, const std::string& file, long line) {
  if (ids.size() < 3) {
    throw InputError(file, line, "a face needs at least 3 vertices, found " + std::to_string(ids.size()));
  }
  for (long long id : ids) {
    if (id < 0 || id > std::numeric_limits<int>::max()) {
      throw InputError(file, line, "vertex index " + std::to_string(id) + " is out of range");
    }
  }
  for (std::size_t k = 1; k + 1 < ids.size(); ++k) {
    mesh.triangles.push_back({static_cast<int>(ids[0]), static_cast<int>(ids[k]), static_cast<int>(ids[k + 1])});
    mesh.triangle_lines.push_back(line);
  }
}

void GroupLabels::label(const std::vector<std::string>& names) {
  int set = -1;
  if (!names.empty()) {
    std::vector<int> ids;
    for (const auto& name : names) {
      const auto [it, added] = name_ids_.emplace(name, static_cast<int>(mesh_.groups.names.size()));
      if (added) mesh_.groups.names.push_back(name);
      ids.push_back(it->second);
    }
    std::sort(ids.begin(), ids.end());
    ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
    const auto [it, added] = set_ids_.emplace(ids, static_cast<int>(mesh_.groups.sets.size()));
    if (added) mesh_.groups.sets.push_back(ids);
    set = it->second;
  }
  mesh_.groups.of_element.resize(mesh_.triangles.size(), set);
}

void GroupLabels::finish() {
  if (mesh_.groups.names.empty()) mesh_.groups = FaceGroups{};
}

}  // namespace mesh_formats

RawMesh read_mesh_file(const std::string& path) {
  const std::string extension = file_extension(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError::cannot_open(path, "cannot open the file");

  if (extension == "obj") return mesh_formats::read_obj(in, path);
  if (extension == "ply") return mesh_formats::read_ply(in, path);
  if (extension == "off") return mesh_formats::read_off(in, path);
  if (extension == "stl") return mesh_formats::read_stl(in, path);
  if (extension == "om") return mesh_formats::read_om(path);
  if (!mesh_formats::openmesh_reads_extension(extension)) {
    throw InputError(path, 0,
                     (extension.empty() ? std::string("no file extension to tell the model format")
                                        : "unknown model format '." + extension + "'") +
                         " (expected .xy, .csv, .off, .obj, .ply, .stl or .om)");
  }
  return read_mesh_with_openmesh(path);
}

}  // namespace holdfast
