// Reads through OpenMesh: its native .om format, and any other format it has a reader for that
// holdfast does not parse itself. Every read runs in a child process (mesh_child_process.cpp).
#include "holdfast/errors.h"
#include "holdfast/mesh_formats.h"
#include "holdfast/mesh_io.h"

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/IO/IOManager.hh>
#include <OpenMesh/Core/IO/importer/BaseImporter.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <OpenMesh/Core/System/omstream.hh>

#include <functional>
#include <string>
#include <vector>

namespace holdfast {
namespace mesh_formats {
namespace {

// The four colour types a reader may deliver for an element of `Handle`: holdfast uses none.
#define HOLDFAST_IGNORED_COLOURS(Handle)                       \
  void set_color(Handle, const OpenMesh::Vec3uc&) override {} \
  void set_color(Handle, const OpenMesh::Vec4uc&) override {} \
  void set_color(Handle, const OpenMesh::Vec3f&) override {}  \
  void set_color(Handle, const OpenMesh::Vec4f&) override {}

// Collects vertices and faces exactly as the reader delivers them, without building topology,
// so that nothing is merged, dropped or reordered on the way.
class RawImporter : public OpenMesh::IO::BaseImporter {
 public:
  using VertexHandle = OpenMesh::VertexHandle;
  using FaceHandle = OpenMesh::FaceHandle;
  using HalfedgeHandle = OpenMesh::HalfedgeHandle;
  using EdgeHandle = OpenMesh::EdgeHandle;
  using StatusInfo = OpenMesh::Attributes::StatusInfo;

  std::vector<Eigen::Vector3d> points;
  std::vector<std::vector<int>> faces;

  VertexHandle add_vertex(const OpenMesh::Vec3f& p) override { return add_point(p[0], p[1], p[2]); }
  VertexHandle add_vertex(const OpenMesh::Vec3d& p) override { return add_point(p[0], p[1], p[2]); }
  VertexHandle add_vertex() override { return add_point(0, 0, 0); }
  FaceHandle add_face(const VHandles& handles) override {
    std::vector<int> face;
    for (const auto& h : handles) face.push_back(h.idx());
    faces.push_back(std::move(face));
    return FaceHandle(static_cast<int>(faces.size()) - 1);
  }
  void set_point(VertexHandle vh, const OpenMesh::Vec3f& p) override {
    if (vh.idx() >= 0 && vh.idx() < static_cast<int>(points.size())) points[vh.idx()] = {p[0], p[1], p[2]};
  }
  std::size_t n_vertices() const override { return points.size(); }
  std::size_t n_faces() const override { return faces.size(); }
  std::size_t n_edges() const override { return 0; }

  // Attributes holdfast does not use.
  HalfedgeHandle add_edge(VertexHandle, VertexHandle) override { return HalfedgeHandle(); }
  FaceHandle add_face(HalfedgeHandle) override { return FaceHandle(); }
  void add_face_texcoords(FaceHandle, VertexHandle, const std::vector<OpenMesh::Vec2f>&) override {}
  void add_face_texcoords(FaceHandle, VertexHandle, const std::vector<OpenMesh::Vec3f>&) override {}
  void set_face_texindex(FaceHandle, int) override {}
  void set_halfedge(VertexHandle, HalfedgeHandle) override {}
  void set_normal(VertexHandle, const OpenMesh::Vec3f&) override {}
  void set_normal(VertexHandle, const OpenMesh::Vec3d&) override {}
  HOLDFAST_IGNORED_COLOURS(VertexHandle)
  void set_texcoord(VertexHandle, const OpenMesh::Vec2f&) override {}
  void set_status(VertexHandle, const StatusInfo&) override {}
  void set_next(HalfedgeHandle, HalfedgeHandle) override {}
  void set_face(HalfedgeHandle, FaceHandle) override {}
  void request_face_texcoords2D() override {}
  void set_texcoord(HalfedgeHandle, const OpenMesh::Vec2f&) override {}
  void set_texcoord(VertexHandle, const OpenMesh::Vec3f&) override {}
  void set_texcoord(HalfedgeHandle, const OpenMesh::Vec3f&) override {}
  void set_status(HalfedgeHandle, const StatusInfo&) override {}
  HOLDFAST_IGNORED_COLOURS(EdgeHandle)
  void set_status(EdgeHandle, const StatusInfo&) override {}
  void set_normal(FaceHandle, const OpenMesh::Vec3f&) override {}
  void set_normal(FaceHandle, const OpenMesh::Vec3d&) override {}
  HOLDFAST_IGNORED_COLOURS(FaceHandle)
  void set_status(FaceHandle, const StatusInfo&) override {}
  void add_texture_information(int, std::string) override {}

 private:
  VertexHandle add_point(double x, double y, double z) {
    points.emplace_back(x, y, z);
    return VertexHandle(static_cast<int>(points.size()) - 1);
  }
};

#undef HOLDFAST_IGNORED_COLOURS

// Runs one OpenMesh read of `path`, an InputError when it fails, with OpenMesh's chatter kept
// off standard error.
void read_quietly_with_openmesh(const std::string& path, const std::function<bool()>& read) {
  omerr().disable();
  omlog().disable();
  omout().disable();
  if (!read()) throw InputError(path, 0, "OpenMesh could not read this file as a mesh");
}

// The native format stores halfedge topology, which only a real OpenMesh mesh can take in; the
// faces come back with their vertex order (and so their orientation) as stored.
RawMesh read_om_in_this_process(const std::string& path) {
  struct DoubleTraits : OpenMesh::DefaultTraits {
    using Point = OpenMesh::Vec3d;
  };
  OpenMesh::PolyMesh_ArrayKernelT<DoubleTraits> polymesh;
  read_quietly_with_openmesh(path, [&] { return OpenMesh::IO::read_mesh(polymesh, path); });
  RawMesh mesh;
  for (const auto& v : polymesh.vertices()) {
    const auto& p = polymesh.point(v);
    mesh.vertices.emplace_back(p[0], p[1], p[2]);
  }
  for (const auto& f : polymesh.faces()) {
    std::vector<long long> face;
    for (const auto& v : polymesh.fv_range(f)) face.push_back(v.idx());
    add_polygon(mesh, face, path, 0);
  }
  return mesh;
}

// Any format OpenMesh reads, faces in file order, in this process.
RawMesh read_with_openmesh(const std::string& path) {
  RawImporter importer;
  OpenMesh::IO::Options options;
  read_quietly_with_openmesh(path, [&] { return OpenMesh::IO::IOManager().read(path, importer, options); });
  RawMesh mesh;
  mesh.vertices = std::move(importer.points);
  for (const auto& face : importer.faces) {
    add_polygon(mesh, std::vector<long long>(face.begin(), face.end()), path, 0);
  }
  return mesh;
}

}  // namespace

RawMesh read_om(const std::string& path) {
  return read_in_child_process(path, [&] { return read_om_in_this_process(path); });
}

// IOManager::can_read("om") opens a file named after the format to look at its header, so it
// says no to formats it reads; the registered filter list is what the readers declare.
bool openmesh_reads_extension(const std::string& extension) {
  const std::string filters = OpenMesh::IO::IOManager().qt_read_filters();
  return !extension.empty() && filters.find("*." + extension + " ") != std::string::npos;
}

}  // namespace mesh_formats

RawMesh read_mesh_with_openmesh(const std::string& path) {
  return mesh_formats::read_in_child_process(path, [&] { return mesh_formats::read_with_openmesh(path); });
}

}  // namespace holdfast
