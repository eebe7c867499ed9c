// The readers behind read_mesh_file, one file per format, and what they share. Internal to
// mesh_io: callers read meshes through mesh_io.h.
//   mesh_off.cpp            OFF, text and binary
//   mesh_obj.cpp            OBJ
//   mesh_ply.cpp            PLY, ASCII and binary
//   mesh_stl.cpp            STL, ASCII and binary
//   mesh_om.cpp             OpenMesh's .om and every other format OpenMesh reads
//   mesh_child_process.cpp  the child process every OpenMesh read runs in
#pragma once

#include "holdfast/mesh_io.h"

#include <cstddef>
#include <functional>
#include <iosfwd>
#include <map>
#include <string>
#include <vector>

namespace holdfast::mesh_formats {

// Counts from a file header are not trusted for allocation.
constexpr std::size_t kMaxReserve = 1u << 20;

// Appends a face of `ids` (at least 3, each a valid int) as a fan of triangles from its first
// vertex, each with the face's file line.
void add_polygon(RawMesh& mesh, const std::vector<long long>& ids, const std::string& file, long line);

// Gives a reader's faces their group names, one id per distinct set of names (files carry few).
class GroupLabels {
 public:
  explicit GroupLabels(RawMesh& mesh) : mesh_(mesh) {}
  // The triangles added since the last call carry `names` (none: no group).
  void label(const std::vector<std::string>& names);
  // At the end of the file: a file without group names keeps none.
  void finish();

 private:
  RawMesh& mesh_;
  std::map<std::string, int> name_ids_;
  std::map<std::vector<int>, int> set_ids_;
};

// Each reads the whole of `in` (opened in binary mode, at its start) as its format; `file` names
// it in errors.
RawMesh read_off(std::istream& in, const std::string& file);  // text or binary, by its first line
RawMesh read_obj(std::istream& in, const std::string& file);
RawMesh read_ply(std::istream& in, const std::string& file);
RawMesh read_stl(std::istream& in, const std::string& file);  // ASCII or binary, by its size

// OpenMesh's native format, read by OpenMesh in a child process.
RawMesh read_om(const std::string& path);

// Whether OpenMesh has a reader registered for files ending in `.extension`.
bool openmesh_reads_extension(const std::string& extension);

// Runs `read` in a child process with a time and a memory limit and returns the mesh it sends
// back (see mesh_child_process.cpp); an InputError the child throws comes back as one.
RawMesh read_in_child_process(const std::string& path, const std::function<RawMesh()>& read);

}  // namespace holdfast::mesh_formats
