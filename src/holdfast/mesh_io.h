// Triangle-mesh files. Internal to model_io; exposed for tests.
//
// Text formats (OFF, OBJ, ASCII PLY, ASCII STL) and binary PLY, OFF and STL are parsed here, in
// double precision and with the line of every problem: OpenMesh 9.0's readers round coordinates
// to float and silently drop faces they dislike, which would shift element ids. OpenMesh's own
// .om and any other format OpenMesh knows go through OpenMesh, in a child process.
#pragma once

#include "holdfast/mesh_topology.h"
#include "holdfast/model.h"

#include <Eigen/Core>

#include <array>
#include <iosfwd>
#include <string>
#include <vector>

namespace holdfast {

// A mesh as read: vertices, triangles after fan splitting, the file line of each triangle's
// face (0 where the format has no lines) and the file's face groups (OBJ, PLY).
struct RawMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> triangles;
  std::vector<long> triangle_lines;
  FaceGroups groups;
};

RawMesh read_mesh_file(const std::string& path);

// surface_defects(mesh), where a mesh as read fails to be closed: in mesh_topology.h.

// Reads through OpenMesh's IOManager, keeping faces in file order (no topology is built).
// Coordinates come back rounded to float, as OpenMesh 9.0 reads them. Like every OpenMesh read,
// it runs in a child process (fork) with a time and a memory limit, because OpenMesh's readers
// can abort or loop on malformed files; a child that fails is an InputError. (A fork while
// another thread holds a library lock could stall the child until its time limit: the read is
// then refused, never hung.)
RawMesh read_mesh_with_openmesh(const std::string& path);

// Text output with round-trip precision; `format` is off, obj, ply or stl.
void write_mesh(const Model& model, std::ostream& out, const std::string& format);

}  // namespace holdfast
