#include "holdfast/model_io.h"

#include "holdfast/errors.h"
#include "holdfast/mesh_io.h"
#include "holdfast/polygon_io.h"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace holdfast {

std::string file_extension(const std::string& path) {
  const auto dot = path.find_last_of('.');
  const auto slash = path.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return {};
  std::string extension = path.substr(dot + 1);
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

Model load_model(const std::string& path) {
  // A folder opens as a stream on Linux and reads as empty: say what it is.
  std::error_code ignored;
  if (std::filesystem::is_directory(path, ignored)) throw InputError::cannot_open(path, "is a folder, not a model file");
  const std::string extension = file_extension(path);
  if (extension == "xy" || extension == "csv") {
    std::ifstream in(path);
    if (!in) throw InputError::cannot_open(path, "cannot open the file");
    return read_polygon(in, path);
  }
  RawMesh mesh = read_mesh_file(path);
  return Model::mesh(std::move(mesh.vertices), std::move(mesh.triangles), path, std::move(mesh.triangle_lines),
                     std::move(mesh.groups));
}

void save_model(const Model& model, const std::string& path) {
  std::error_code ignored;
  if (std::filesystem::is_directory(path, ignored)) throw InputError(path, 0, "is a folder; name the output file");
  const std::string extension = file_extension(path);
  const bool polygon_format = extension == "xy" || extension == "csv";
  if (polygon_format != (model.dimension() == 2)) {
    throw InputError(path, 0,
                     model.dimension() == 2 ? "a 2D model is written as .xy or .csv"
                                            : "a 3D model is written as .off, .obj, .ply or .stl");
  }
  if (!polygon_format && extension != "off" && extension != "obj" && extension != "ply" && extension != "stl") {
    throw InputError(path, 0,
                     (extension.empty() ? std::string("no file extension to tell the format")
                                        : "cannot write meshes as '." + extension + "'") +
                         " (use .off, .obj, .ply or .stl)");
  }
  write_file_atomically(path, [&](std::ostream& out) {
    if (polygon_format) {
      write_polygon(model, out, extension == "csv" ? ',' : ' ');
    } else {
      write_mesh(model, out, extension);
    }
  });
}

void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& write) {
  const std::string temporary = path + ".tmp-" + std::to_string(::getpid());
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) {
      // Say why: the folder missing, not a folder, not writable, or the path itself a folder.
      std::error_code ignored;
      const std::filesystem::path folder = std::filesystem::path(path).parent_path();
      if (std::filesystem::is_directory(path, ignored)) throw InputError(path, 0, "is a folder; name the output file");
      if (!folder.empty() && !std::filesystem::exists(folder, ignored)) {
        throw InputError(path, 0, "cannot create the output file: the folder " + folder.string() + " does not exist");
      }
      if (!folder.empty() && !std::filesystem::is_directory(folder, ignored)) {
        throw InputError(path, 0, "cannot create the output file: " + folder.string() + " is not a folder");
      }
      throw InputError(path, 0, std::string("cannot create the output file: ") + std::strerror(errno));
    }
    try {
      write(out);
      out.flush();
      if (!out) throw InputError(path, 0, "write failed (disk full?)");
    } catch (...) {
      out.close();
      std::remove(temporary.c_str());
      throw;
    }
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    std::remove(temporary.c_str());
    throw InputError(path, 0, "cannot move the finished output into place");
  }
}

}  // namespace holdfast
