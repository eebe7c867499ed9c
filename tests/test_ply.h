// A PLY picture read back by OpenMesh, a reader independent of the writer: the pictures' tests
// check its faces and their colours.
#pragma once

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

#include <gtest/gtest.h>

#include <string>

namespace holdfast::test {

using Mesh = OpenMesh::TriMesh_ArrayKernelT<>;

// The mesh of `path` with its face colours (a test failure when it has none).
inline Mesh read_coloured_ply(const std::string& path) {
  Mesh mesh;
  mesh.request_face_colors();
  OpenMesh::IO::Options options = OpenMesh::IO::Options::FaceColor;
  EXPECT_TRUE(OpenMesh::IO::read_mesh(mesh, path, options)) << path;
  EXPECT_TRUE(options.face_has_color()) << path << ": OpenMesh found no face colours";
  return mesh;
}

}  // namespace holdfast::test
