// Reading and writing models: the .xy polygon reader, the mesh formats (OFF, OBJ, PLY, STL, OM),
// agreement with OpenMesh, precision, errors with file and line, and save_model round trips.
#include "test_support.h"

#include <holdfast/contact.h>
#include <holdfast/errors.h>
#include <holdfast/mesh_io.h>
#include <holdfast/model.h>
#include <holdfast/model_io.h>

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

using namespace holdfast;
using namespace holdfast::test;

namespace {

Caught load_error(const std::string& path) {
  return input_error([&] { load_model(path); });
}

// DIR/NAME holding `text` is refused: its error names `line` (0: any line) and says every one
// of `parts`. Returns what was caught, for the checks of one case.
Caught expect_refused(const std::string& dir, const std::string& name, const std::string& text, long line,
                      const std::vector<std::string>& parts = {}) {
  write_text(dir + "/" + name, text);
  const Caught caught = load_error(dir + "/" + name);
  if (line > 0) {
    EXPECT_EQ(caught.line, line) << name << ": " << caught.message;
  }
  for (const auto& part : parts) EXPECT_TRUE(contains(caught.message, part)) << name << ": " << caught.message;
  return caught;
}

// -------------------------------------------------------------------------- the test mesh
// The octahedron of octahedron.off scaled by 1.25 and moved by (0.5, -2, 3): every coordinate is
// exactly a float (multiples of 1/4 below 8).
struct Mesh {
  std::vector<std::array<double, 3>> vertices;
  std::vector<std::array<int, 3>> triangles;
};

Mesh octahedron(double scale, const std::array<double, 3>& shift) {
  const std::vector<std::array<double, 3>> unit = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  Mesh mesh;
  for (const auto& v : unit) mesh.vertices.push_back({scale * v[0] + shift[0], scale * v[1] + shift[1], scale * v[2] + shift[2]});
  mesh.triangles = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  return mesh;
}

Mesh exact_octahedron() { return octahedron(1.25, {0.5, -2, 3}); }

// Shortest round-trip text (via %.17g: always exact for doubles).
std::string num(double v) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

std::string point_text(const std::array<double, 3>& p) { return num(p[0]) + " " + num(p[1]) + " " + num(p[2]); }

std::string off_text(const Mesh& mesh) {
  std::string text = "OFF\n" + std::to_string(mesh.vertices.size()) + " " + std::to_string(mesh.triangles.size()) + " 0\n";
  for (const auto& v : mesh.vertices) text += point_text(v) + "\n";
  for (const auto& t : mesh.triangles) text += "3 " + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]) + "\n";
  return text;
}

std::string obj_text(const Mesh& mesh) {
  std::string text;
  for (const auto& v : mesh.vertices) text += "v " + point_text(v) + "\n";
  for (const auto& t : mesh.triangles) {
    text += "f " + std::to_string(t[0] + 1) + " " + std::to_string(t[1] + 1) + " " + std::to_string(t[2] + 1) + "\n";
  }
  return text;
}

std::string ply_ascii_text(const Mesh& mesh, const std::string& type = "double") {
  std::string text = "ply\nformat ascii 1.0\ncomment written by the test\nelement vertex " +
                     std::to_string(mesh.vertices.size()) + "\nproperty " + type + " x\nproperty " + type +
                     " y\nproperty " + type + " z\nelement face " + std::to_string(mesh.triangles.size()) +
                     "\nproperty list uchar int vertex_indices\nend_header\n";
  for (const auto& v : mesh.vertices) text += point_text(v) + "\n";
  for (const auto& t : mesh.triangles) text += "3 " + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]) + "\n";
  return text;
}

std::string stl_ascii_text(const Mesh& mesh) {
  std::string text = "solid test\n";
  for (const auto& t : mesh.triangles) {
    text += "  facet normal 0 0 0\n    outer loop\n";
    for (int k = 0; k < 3; ++k) text += "      vertex " + point_text(mesh.vertices[t[k]]) + "\n";
    text += "    endloop\n  endfacet\n";
  }
  return text + "endsolid test\n";
}

template <typename T>
void put(std::string& bytes, T value) {
  char raw[sizeof(T)];
  std::memcpy(raw, &value, sizeof(T));  // little-endian host (x86-64)
  bytes.append(raw, sizeof(T));
}

// Binary little-endian PLY with float or double coordinates; the float variant also carries a
// colour property that must be skipped.
std::string ply_binary_text(const Mesh& mesh, bool doubles) {
  std::string text = "ply\nformat binary_little_endian 1.0\nelement vertex " + std::to_string(mesh.vertices.size()) + "\n";
  const std::string type = doubles ? "double" : "float";
  text += "property " + type + " x\nproperty " + type + " y\nproperty " + type + " z\n";
  if (!doubles) text += "property uchar red\n";
  text += "element face " + std::to_string(mesh.triangles.size()) + "\nproperty list uchar int vertex_indices\nend_header\n";
  for (const auto& v : mesh.vertices) {
    for (double c : v) {
      if (doubles) put<double>(text, c);
      else put<float>(text, static_cast<float>(c));
    }
    if (!doubles) put<std::uint8_t>(text, 200);
  }
  for (const auto& t : mesh.triangles) {
    put<std::uint8_t>(text, 3);
    for (int k = 0; k < 3; ++k) put<std::int32_t>(text, t[k]);
  }
  return text;
}

// Binary STL: 80-byte header, uint32 count, per facet 12 floats and a uint16.
std::string stl_binary_text(const Mesh& mesh, const std::string& header_start = "binary stl by the test") {
  std::string bytes(80, ' ');
  bytes.replace(0, header_start.size(), header_start);
  put<std::uint32_t>(bytes, static_cast<std::uint32_t>(mesh.triangles.size()));
  for (const auto& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) put<float>(bytes, 0.0f);
    for (int k = 0; k < 3; ++k)
      for (int c = 0; c < 3; ++c) put<float>(bytes, static_cast<float>(mesh.vertices[t[k]][c]));
    put<std::uint16_t>(bytes, 0);
  }
  return bytes;
}

Eigen::Vector3d vec(const std::array<double, 3>& p) { return {p[0], p[1], p[2]}; }

// Element order follows the file: triangle t's centre is the mean of the file's triangle t.
void expect_file_order(const Model& model, const Mesh& mesh, const std::string& what) {
  ASSERT_EQ(model.element_count(), static_cast<int>(mesh.triangles.size())) << what;
  for (int t = 0; t < model.element_count(); ++t) {
    const auto& tri = mesh.triangles[t];
    const Eigen::Vector3d centre = (vec(mesh.vertices[tri[0]]) + vec(mesh.vertices[tri[1]]) + vec(mesh.vertices[tri[2]])) / 3.0;
    EXPECT_EQ(model.centre(t), centre) << what << " triangle " << t;
  }
}

void expect_same_model(const Model& a, const Model& b, const std::string& what) {
  ASSERT_EQ(a.element_count(), b.element_count()) << what;
  for (int t = 0; t < a.element_count(); ++t) {
    EXPECT_EQ(a.centre(t), b.centre(t)) << what << " element " << t;
    EXPECT_EQ(a.inward_normal(t), b.inward_normal(t)) << what << " element " << t;
  }
  EXPECT_EQ(a.centroid(), b.centroid()) << what;
  EXPECT_EQ(a.content(), b.content()) << what;
  EXPECT_EQ(a.reversed(), b.reversed()) << what;
}

// Triangle corners as coordinates (independent of vertex numbering).
std::vector<std::array<Eigen::Vector3d, 3>> corners(const Model& model) {
  std::vector<std::array<Eigen::Vector3d, 3>> out;
  for (const auto& t : model.triangles()) out.push_back({model.vertices()[t[0]], model.vertices()[t[1]], model.vertices()[t[2]]});
  return out;
}

bool has_temporary(const std::string& dir) {
  for (const auto& name : list_dir(dir))
    if (contains(name, ".tmp-")) return true;
  return false;
}

// `mesh` written by OpenMesh itself, binary, in the format of the path's ending; false on failure.
bool write_binary_with_openmesh(const Model& mesh, const std::string& path) {
  OpenMesh::TriMesh_ArrayKernelT<> written;
  std::vector<OpenMesh::VertexHandle> handles;
  for (const auto& v : mesh.vertices()) handles.push_back(written.add_vertex({v.x(), v.y(), v.z()}));
  for (const auto& t : mesh.triangles()) written.add_face(handles[t[0]], handles[t[1]], handles[t[2]]);
  return OpenMesh::IO::write_mesh(written, path, OpenMesh::IO::Options::Binary);
}

}  // namespace

// ------------------------------------------------------------------------------ the .xy reader

TEST(PolygonIo, CommentsBlankLinesCommasWhitespaceAndCrlf) {
  const std::string dir = temp_dir();
  const std::string path = dir + "/square.xy";
  write_text(path,
             "# the unit square\r\n"
             "\r\n"
             "0,0\r\n"
             "  1 , 0   # trailing comment\r\n"
             "\t1\t1\r\n"
             "   \r\n"
             "0, 1");  // no final newline
  const Model square = load_model(path);
  ASSERT_EQ(square.vertex_count(), 4);
  EXPECT_EQ(square.vertices()[0], Eigen::Vector3d(0, 0, 0));
  EXPECT_EQ(square.vertices()[1], Eigen::Vector3d(1, 0, 0));
  EXPECT_EQ(square.vertices()[2], Eigen::Vector3d(1, 1, 0));
  EXPECT_EQ(square.vertices()[3], Eigen::Vector3d(0, 1, 0));
  EXPECT_DOUBLE_EQ(square.content(), 1.0);
  EXPECT_EQ(square.source(), path);
}

TEST(PolygonIo, CsvExtensionAndExponentsAccepted) {
  const std::string dir = temp_dir();
  write_text(dir + "/tri.CSV", "0,0\n2e0,0\n0,1.0E+0\n");
  const Model triangle = load_model(dir + "/tri.CSV");
  EXPECT_EQ(triangle.element_count(), 3);
  EXPECT_DOUBLE_EQ(triangle.content(), 1.0);
}

TEST(PolygonIo, ErrorsNameFileAndLine) {
  const std::string dir = temp_dir();
  struct Case {
    const char* name;
    std::string text;
    long line;
    const char* says;
  };
  const std::vector<Case> cases = {
      {"three.xy", "# c\n0 0\n1 0\n1 1 1\n0 1\n", 4, "expected 2 numbers"},
      {"one.xy", "0 0\n\n1\n1 1\n", 3, "expected 2 numbers"},
      {"word.xy", "0 0\n1 zero\n1 1\n", 2, "'zero'"},
      {"nan.xy", "0 0\n1 0\n\n\nnan 1\n0 1\n", 5, "finite"},
      {"inf.xy", "0 0\n1 0\n1 inf\n", 3, "finite"},
      {"huge.xy", "0 0\n1 0\n1 1e999\n", 3, "finite"},
      {"trailing.xy", "0 0\n1 0x\n1 1\n", 2, "'0x'"},
  };
  for (const auto& c : cases) {
    const std::string path = dir + "/" + c.name;
    write_text(path, c.text);
    const Caught caught = load_error(path);
    EXPECT_EQ(caught.line, c.line) << c.name << ": " << caught.message;
    EXPECT_EQ(caught.message.rfind(path + ":" + std::to_string(c.line) + ": ", 0), 0u) << caught.message;
    EXPECT_TRUE(contains(caught.message, c.says)) << caught.message;
  }
}

TEST(PolygonIo, MissingAndEmptyFiles) {
  const std::string dir = temp_dir();
  const Caught missing = load_error(dir + "/nothing-here.xy");
  EXPECT_TRUE(contains(missing.message, dir + "/nothing-here.xy")) << missing.message;
  EXPECT_TRUE(contains(missing.message, "cannot open")) << missing.message;

  write_text(dir + "/empty.xy", "");
  const Caught empty = load_error(dir + "/empty.xy");
  EXPECT_TRUE(contains(empty.message, dir + "/empty.xy")) << empty.message;
  EXPECT_TRUE(contains(empty.message, "no vertices")) << empty.message;

  write_text(dir + "/comments.xy", "# only\n\n# comments\n");
  EXPECT_TRUE(contains(load_error(dir + "/comments.xy").message, "no vertices"));
}

// --------------------------------------------------------------------------- mesh formats

TEST(MeshIo, EveryFormatGivesTheSameModel) {
  const std::string dir = temp_dir();
  const Mesh mesh = exact_octahedron();
  write_text(dir + "/m.off", off_text(mesh));
  write_text(dir + "/m.obj", obj_text(mesh));
  write_text(dir + "/m.ply", ply_ascii_text(mesh));
  write_text(dir + "/m-float.ply", ply_ascii_text(mesh, "float"));
  write_text(dir + "/m-binary-float.ply", ply_binary_text(mesh, false));
  write_text(dir + "/m-binary-double.ply", ply_binary_text(mesh, true));
  write_text(dir + "/m.stl", stl_ascii_text(mesh));
  write_text(dir + "/m-binary.stl", stl_binary_text(mesh));
  // A binary STL whose header starts with "solid" (common in the wild) is still binary.
  write_text(dir + "/m-binary-solid.stl", stl_binary_text(mesh, "solid but binary"));

  const Model reference = load_model(dir + "/m.off");
  expect_file_order(reference, mesh, "off");
  // By hand: an octahedron of "radius" r has volume 4 r^3 / 3; r = 1.25.
  EXPECT_NEAR(reference.content(), 4.0 / 3.0 * 1.25 * 1.25 * 1.25, 1e-14);
  EXPECT_NEAR((reference.centroid() - Eigen::Vector3d(0.5, -2, 3)).norm(), 0.0, 1e-15);
  for (const char* name : {"m.obj", "m.ply", "m-float.ply", "m-binary-float.ply", "m-binary-double.ply", "m.stl",
                           "m-binary.stl", "m-binary-solid.stl"}) {
    SCOPED_TRACE(name);
    const Model model = load_model(dir + "/" + name);
    expect_same_model(model, reference, name);
    expect_file_order(model, mesh, name);
  }
}

TEST(MeshIo, ObjQuadsAreSplitIntoAFanInFileOrder) {
  const std::string dir = temp_dir();
  const std::vector<std::array<int, 4>> quads = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                                                 {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  std::string text = "# cube of quads\n";
  const double coords[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                               {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
  for (const auto& c : coords) text += "v " + num(c[0]) + " " + num(c[1]) + " " + num(c[2]) + "\n";
  for (const auto& q : quads) {
    text += "f " + std::to_string(q[0] + 1) + " " + std::to_string(q[1] + 1) + " " + std::to_string(q[2] + 1) + " " +
            std::to_string(q[3] + 1) + "\n";
  }
  write_text(dir + "/cube.obj", text);
  const RawMesh raw = read_mesh_file(dir + "/cube.obj");
  ASSERT_EQ(raw.triangles.size(), 12u);
  for (int k = 0; k < 6; ++k) {
    const auto& q = quads[k];
    EXPECT_EQ(raw.triangles[2 * k], (std::array<int, 3>{q[0], q[1], q[2]})) << k;
    EXPECT_EQ(raw.triangles[2 * k + 1], (std::array<int, 3>{q[0], q[2], q[3]})) << k;
    EXPECT_EQ(raw.triangle_lines[2 * k], 10 + k);  // 1 comment + 8 vertex lines before
    EXPECT_EQ(raw.triangle_lines[2 * k + 1], 10 + k);
  }
  const Model cube = load_model(dir + "/cube.obj");
  EXPECT_NEAR(cube.content(), 8.0, 1e-14);
  EXPECT_FALSE(cube.reversed());

  // A pentagon fan: (0,1,2), (0,2,3), (0,3,4).
  write_text(dir + "/penta.obj", "v 0 0 0\nv 1 0 0\nv 2 1 0\nv 1 2 0\nv 0 1 0\nf 1 2 3 4 5\n");
  const RawMesh penta = read_mesh_file(dir + "/penta.obj");
  ASSERT_EQ(penta.triangles.size(), 3u);
  EXPECT_EQ(penta.triangles[0], (std::array<int, 3>{0, 1, 2}));
  EXPECT_EQ(penta.triangles[1], (std::array<int, 3>{0, 2, 3}));
  EXPECT_EQ(penta.triangles[2], (std::array<int, 3>{0, 3, 4}));
}

TEST(MeshIo, ObjRelativeIndicesSlashFormsAndIgnoredStatements) {
  const std::string dir = temp_dir();
  // tetrahedron.off, written with relative indices interleaved with the vertices, the three
  // slash forms, and statements that carry nothing we use.
  write_text(dir + "/tetra.obj",
             "mtllib tetra.mtl\n"
             "o tetrahedron\n"
             "g part\n"
             "v 1 1 1\n"
             "v 1 -1 -1\n"
             "v -1 1 -1\n"
             "vn 0 0 1\n"
             "vt 0.5 0.5\n"
             "usemtl steel\n"
             "s off\n"
             "f -3 -2 -1\n"          // (0, 1, 2): the last three vertices so far
             "v -1 -1 1\n"
             "f -4/1 -1/1 -3/1\n"    // (0, 3, 1)
             "f 1/1/1 3/1/1 4/1/1\n" // (0, 2, 3)
             "f 2//1 -1//1 3//1\n"); // (1, 3, 2)
  const RawMesh raw = read_mesh_file(dir + "/tetra.obj");
  ASSERT_EQ(raw.vertices.size(), 4u);
  const std::vector<std::array<int, 3>> expected = {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}};
  EXPECT_EQ(raw.triangles, expected);
  const Model obj = load_model(dir + "/tetra.obj");
  const Model off = load_model(dataset("tetrahedron.off"));
  EXPECT_EQ(obj.vertices(), off.vertices());
  EXPECT_EQ(obj.triangles(), off.triangles());
  EXPECT_EQ(obj.content(), off.content());
}

TEST(MeshIo, ObjErrorsNameTheLine) {
  const std::string dir = temp_dir();
  expect_refused(dir, "zero.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", 4);
  expect_refused(dir, "far.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 2 3 9\nf 1 4 3\n", 7,
                 {"vertex 8"});
  expect_refused(dir, "back.obj", "v 0 0 0\nv 1 0 0\nf -1 -2 -3\n", 3);
  expect_refused(dir, "short.obj", "v 0 0\n", 1);
  expect_refused(dir, "empty.obj", "# nothing\n", 0, {"no vertices"});
}

TEST(MeshIo, OffHeaderWithCountsAndComments) {
  const std::string dir = temp_dir();
  write_text(dir + "/oct.off",
             "OFF 6 8 0   # counts on the header line\n"
             "# a comment line\n"
             "1 0 0\n-1 0 0\n0 1 0 # comment after a vertex\n0 -1 0\n0 0 1\n0 0 -1\n"
             "\n"
             "3 0 2 4\n3 2 1 4\n3 1 3 4\n3 3 0 4\n3 2 0 5\n3 1 2 5\n3 3 1 5\n3 0 3 5\n");
  const Model model = load_model(dir + "/oct.off");
  const Model reference = load_model(dataset("octahedron.off"));
  EXPECT_EQ(model.vertices(), reference.vertices());
  EXPECT_EQ(model.triangles(), reference.triangles());
  EXPECT_NEAR(model.content(), 4.0 / 3.0, 1e-15);
}

TEST(MeshIo, OffErrorsNameTheLine) {
  const std::string dir = temp_dir();
  // Ends after 2 of 6 vertices: the last line read is line 4.
  expect_refused(dir, "short.off", "OFF\n6 8 0\n1 0 0\n-1 0 0\n", 4, {"2 of 6 vertices"});

  const std::string vertices = "1 0 0\n-1 0 0\n0 1 0\n0 -1 0\n0 0 1\n0 0 -1\n";
  // Line 3 + 6 vertices = lines 3..8; faces from line 9; the 4th face (line 12) is bad.
  expect_refused(dir, "announce.off",
                 "OFF\n6 8 0\n" + vertices + "3 0 2 4\n3 2 1 4\n3 1 3 4\n4 3 0 4\n3 2 0 5\n3 1 2 5\n3 3 1 5\n3 0 3 5\n",
                 12, {"announces 4"});
  expect_refused(dir, "extra.off",
                 "OFF\n6 8 0\n" + vertices +
                     "3 0 2 4\n3 2 1 4\n3 1 3 4\n3 3 0 4\n3 2 0 5\n3 1 2 5\n3 3 1 5\n3 0 3 5\n\n3 0 1 2\n",
                 18, {"after the 8 faces"});
  expect_refused(dir, "few-faces.off", "OFF\n6 8 0\n" + vertices + "3 0 2 4\n", 0, {"1 of 8 faces"});
  // An index out of range is reported by the model with the face's line (line 10).
  expect_refused(dir, "range.off",
                 "OFF\n6 8 0\n" + vertices + "3 0 2 4\n3 2 1 6\n3 1 3 4\n3 3 0 4\n3 2 0 5\n3 1 2 5\n3 3 1 5\n3 0 3 5\n",
                 10, {dir + "/range.off:10:"});

  expect_refused(dir, "header.off", "PLY\n6 8 0\n", 1);
  expect_refused(dir, "count.off", "OFF\nsix 8 0\n", 2);
  expect_refused(dir, "badvertex.off", "OFF\n6 8 0\n1 0 0\n-1 0\n", 4);
}

TEST(MeshIo, PlyHeaderErrors) {
  const std::string dir = temp_dir();
  expect_refused(dir, "noend.ply", "ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\n", 0,
                 {"end_header", dir + "/noend.ply"});

  // Without end_header the data lines are taken for header lines: refused, on the first one.
  const Mesh mesh = exact_octahedron();
  std::string text = ply_ascii_text(mesh);
  text.replace(text.find("end_header\n"), 11, "");
  expect_refused(dir, "noend-data.ply", text, 10);

  expect_refused(dir, "format.ply", "ply\nformat binary_middle_endian 1.0\nend_header\n", 2, {"binary_middle_endian"});
  expect_refused(dir, "noformat.ply", "ply\nelement vertex 0\nend_header\n", 0, {"format"});
  expect_refused(dir, "noface.ply",
                 "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                 "end_header\n0 0 0\n1 0 0\n0 1 0\n",
                 0, {"'face'"});
  expect_refused(dir, "magic.ply", "PLY\nformat ascii 1.0\n", 1);
  expect_refused(dir, "type.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty quad x\nend_header\n", 4);
}

TEST(MeshIo, PlyDataErrors) {
  const std::string dir = temp_dir();
  const Mesh mesh = exact_octahedron();
  // The header has 10 lines; vertex i is on line 11 + i. Drop a value from vertex 2 (line 13).
  std::string text = ply_ascii_text(mesh);
  const std::string third = point_text(mesh.vertices[2]) + "\n";
  text.replace(text.find(third), third.size(), num(mesh.vertices[2][0]) + " " + num(mesh.vertices[2][1]) + "\n");
  write_text(dir + "/few.ply", text);
  const Caught few = load_error(dir + "/few.ply");
  EXPECT_EQ(few.line, 13) << few.message;

  // A truncated binary file.
  std::string binary = ply_binary_text(mesh, true);
  binary.resize(binary.size() - 7);
  write_text(dir + "/cut.ply", binary);
  const Caught cut = load_error(dir + "/cut.ply");
  EXPECT_TRUE(contains(cut.message, "ends early")) << cut.message;
}

TEST(MeshIo, StlErrors) {
  const std::string dir = temp_dir();
  // Neither ASCII nor binary: a binary header whose count does not match the size.
  std::string bytes = stl_binary_text(exact_octahedron());
  bytes.resize(bytes.size() - 10);
  write_text(dir + "/cut.stl", bytes);
  const Caught cut = load_error(dir + "/cut.stl");
  EXPECT_TRUE(contains(cut.message, dir + "/cut.stl")) << cut.message;

  write_text(dir + "/open-facet.stl", "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n");
  const Caught open = load_error(dir + "/open-facet.stl");
  EXPECT_TRUE(contains(open.message, "inside a facet")) << open.message;

  write_text(dir + "/word.stl", "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 zero\n");
  EXPECT_EQ(load_error(dir + "/word.stl").line, 4);
}

TEST(MeshIo, TextParsersAgreeWithOpenMesh) {
  const std::string dir = temp_dir();
  // The exact octahedron and one whose coordinates are not floats (OpenMesh rounds to float).
  const std::vector<std::pair<std::string, Mesh>> meshes = {{"exact", exact_octahedron()},
                                                            {"inexact", octahedron(1.1, {0.1, 0.2, 0.3})}};
  for (const auto& [label, mesh] : meshes) {
    const std::vector<std::pair<std::string, std::string>> files = {{label + ".off", off_text(mesh)},
                                                                    {label + ".obj", obj_text(mesh)},
                                                                    {label + ".ply", ply_ascii_text(mesh)},
                                                                    {label + ".stl", stl_ascii_text(mesh)}};
    for (const auto& [name, text] : files) {
      SCOPED_TRACE(name);
      const std::string path = dir + "/" + name;
      write_text(path, text);
      const RawMesh ours = read_mesh_file(path);
      const RawMesh theirs = read_mesh_with_openmesh(path);
      ASSERT_EQ(ours.triangles.size(), mesh.triangles.size());
      EXPECT_EQ(ours.triangles, theirs.triangles);
      ASSERT_EQ(ours.vertices.size(), theirs.vertices.size());
      for (std::size_t v = 0; v < ours.vertices.size(); ++v) {
        for (int c = 0; c < 3; ++c) {
          EXPECT_EQ(static_cast<double>(static_cast<float>(ours.vertices[v][c])), theirs.vertices[v][c])
              << "vertex " << v << " coordinate " << c;
        }
      }
      // Ours keeps the double text exactly.
      if (name.find(".stl") == std::string::npos) {
        for (std::size_t v = 0; v < ours.vertices.size(); ++v) EXPECT_EQ(ours.vertices[v], vec(mesh.vertices[v]));
      }
    }
  }
}

TEST(MeshIo, SeventeenDigitCoordinatesAreReadExactly) {
  const std::string dir = temp_dir();
  const std::vector<std::array<std::string, 3>> text = {
      {"0.1234567890123456", "0.98765432109876543", "1.2345678901234567"},
      {"1.0000000000000002", "-0.99999999999999989", "-1.0000000000000004"},
      {"-0.99999999999999978", "1.0000000000000007", "-1.2345678901234567e-0"},
      {"-1.2345678901234568", "-0.33333333333333331", "0.99999999999999989"}};
  Mesh mesh;
  for (const auto& p : text) mesh.vertices.push_back({std::strtod(p[0].c_str(), nullptr), std::strtod(p[1].c_str(), nullptr), std::strtod(p[2].c_str(), nullptr)});
  mesh.triangles = {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}};
  std::string obj, off = "OFF\n4 4 0\n";
  for (const auto& p : text) {
    obj += "v " + p[0] + " " + p[1] + " " + p[2] + "\n";
    off += p[0] + " " + p[1] + " " + p[2] + "\n";
  }
  obj += "f 1 2 3\nf 1 4 2\nf 1 3 4\nf 2 4 3\n";
  off += "3 0 1 2\n3 0 3 1\n3 0 2 3\n3 1 3 2\n";
  write_text(dir + "/precise.obj", obj);
  write_text(dir + "/precise.off", off);
  for (const char* name : {"precise.obj", "precise.off"}) {
    const Model model = load_model(dir + "/" + name);
    ASSERT_EQ(model.vertex_count(), 4) << name;
    for (int v = 0; v < 4; ++v) EXPECT_EQ(model.vertices()[v], vec(mesh.vertices[v])) << name << " vertex " << v;
  }
  // These coordinates are not floats: a float reader would have changed them.
  EXPECT_NE(static_cast<double>(static_cast<float>(mesh.vertices[0][0])), mesh.vertices[0][0]);
}

TEST(MeshIo, UnknownExtensionDirectoryAndUnreadablePaths) {
  const std::string dir = temp_dir();
  write_text(dir + "/model.xyz", off_text(exact_octahedron()));
  const Caught unknown = load_error(dir + "/model.xyz");
  EXPECT_TRUE(contains(unknown.message, dir + "/model.xyz")) << unknown.message;
  EXPECT_TRUE(contains(unknown.message, "xyz")) << unknown.message;

  write_text(dir + "/noextension", off_text(exact_octahedron()));
  EXPECT_TRUE(contains(load_error(dir + "/noextension").message, dir + "/noextension"));

  for (const char* name : {"folder.off", "folder.obj", "folder.ply", "folder.stl", "folder.xy", "folder.om"}) {
    const std::string path = dir + "/" + name;
    std::filesystem::create_directory(path);
    const Caught caught = load_error(path);
    EXPECT_TRUE(contains(caught.message, path)) << caught.message;
  }
  // A path through a regular file cannot be opened.
  for (const char* name : {"model.xyz/a.off", "model.xyz/a.xy", "model.xyz/a.stl"}) {
    const Caught caught = load_error(dir + "/" + name);
    EXPECT_TRUE(contains(caught.message, "cannot open")) << caught.message;
  }
}

// Binary OFF is read by holdfast in the layout OpenMesh writes: OpenMesh's own file of the
// octahedron gives the same vertices (float-rounded) and triangles.
TEST(MeshIo, OpenMeshBinaryOffIsRead) {
  const Model reference = load_model(dataset("octahedron.off"));
  const std::string path = temp_dir() + "/octahedron.off";
  ASSERT_TRUE(write_binary_with_openmesh(reference, path));
  ASSERT_EQ(read_text(path).rfind("OFF BINARY\n", 0), 0u);
  const Model model = load_model(path);
  EXPECT_EQ(model.triangles(), reference.triangles());
  EXPECT_EQ(model.vertices(), reference.vertices());  // the octahedron's coordinates are floats
  // Cut short, it is refused with what is missing.
  const std::string text = read_text(path);
  write_text(path, text.substr(0, text.size() - 3));
  const auto caught = input_error([&] { load_model(path); });
  EXPECT_TRUE(contains(caught.message, "6 vertices and 8 faces, which take at least 200 bytes, but the file has only 197"))
      << caught.message;
}

TEST(MeshIo, OpenMeshNativeOmFileIsRead) {
  // SPEC 1 and model_io.h promise that .om is read: OpenMesh itself writes the octahedron.
  const Model reference = load_model(dataset("octahedron.off"));
  const std::string path = temp_dir() + "/octahedron.om";
  ASSERT_TRUE(write_binary_with_openmesh(reference, path));
  Model model = load_model(dataset("octahedron.off"));  // replaced below when .om is read
  try {
    model = load_model(path);
  } catch (const std::exception& error) {
    FAIL() << "a valid OpenMesh .om file is refused: " << error.what();
  }
  ASSERT_EQ(model.element_count(), 8);
  EXPECT_EQ(model.vertices(), reference.vertices());
  EXPECT_NEAR(model.content(), 4.0 / 3.0, 1e-15);
  for (int t = 0; t < 8; ++t) EXPECT_TRUE(model.centre(t).isApprox(reference.centre(t), 1e-15)) << t;
}

// ----------------------------------------------------------------------------- shared meshes

TEST(MeshIo, SharedClosedMeshesLoadWithTheirTriangleCounts) {
  const std::vector<std::pair<const char*, int>> meshes = {{"fandisk.obj", 12946}, {"spot.obj", 5856}, {"rocker-arm.obj", 20088}};
  for (const auto& [name, triangles] : meshes) {
    const std::string path = shared_mesh(name);
    if (path.empty()) GTEST_SKIP() << "../shared/meshes is missing";
    const Model model = load_model(path);
    EXPECT_EQ(model.element_count(), triangles) << name;
    EXPECT_GT(model.content(), 0.0) << name;
    // Normals point inward on average: sum over t of area * n . (centre - centroid) < 0.
    double flux = 0.0;
    for (int t = 0; t < model.element_count(); ++t) {
      flux += model.element_size(t) * model.inward_normal(t).dot(model.centre(t) - model.centroid());
    }
    // By the divergence theorem this is -3 V exactly (outward normals give +3 V).
    EXPECT_NEAR(flux, -3.0 * model.content(), 1e-9 * model.content()) << name;
  }
}

TEST(MeshIo, SharedTeapotIsRefusedAsOpen) {
  const std::string path = shared_mesh("teapot.obj");
  if (path.empty()) GTEST_SKIP() << "../shared/meshes is missing";
  // Read as an open surface (consistently oriented, no edge on three triangles); evaluating it
  // is refused unless told --allow-open.
  const Model teapot = load_model(path);
  EXPECT_FALSE(teapot.closed());
  const Caught caught = input_error([&] { torque_frame(teapot, ContactSettings{}); });
  EXPECT_TRUE(contains(caught.message, path)) << caught.message;
  EXPECT_TRUE(contains(caught.message, "not closed")) << caught.message;
  // SOURCES.md: 1,036 boundary or non-manifold edges (all of them boundary edges).
  EXPECT_TRUE(contains(caught.message, ": 1036 ")) << caught.message;
  EXPECT_TRUE(contains(caught.message, "--allow-open")) << caught.message;
  // The file itself has 6,320 triangles (SOURCES.md).
  EXPECT_EQ(read_mesh_file(path).triangles.size(), 6320u);
}

// ------------------------------------------------------------------------------ save_model

TEST(ModelIo, SaveAndLoadRoundTripsEveryDataset) {
  const std::string dir = temp_dir();
  const std::vector<std::string> meshes = {"cube.off", "octahedron.off", "tetrahedron.off", "tetrahedron-256.off",
                                           "dodecahedron-60.off", "dodecahedron-960.off", "pawn-312.off", "pawn-1248.off"};
  const std::vector<std::string> polygons = {"square.xy", "triangle.xy", "lshape.xy", "rectangle-3x1.xy",
                                             "rectangle-3x1-256.xy", "ellipse-2x1-400.xy"};
  std::vector<std::string> written;
  // `model` saved as DIR/FILE and loaded back.
  const auto written_back = [&](const Model& model, const std::string& file) {
    save_model(model, dir + "/" + file);
    written.push_back(file);
    return load_model(dir + "/" + file);
  };
  for (const auto& name : meshes) {
    const Model model = load_model(dataset(name));
    for (const char* extension : {"off", "obj", "ply", "stl"}) {
      SCOPED_TRACE(name + "." + extension);
      const Model back = written_back(model, name + "." + extension);
      ASSERT_EQ(back.element_count(), model.element_count());
      if (std::string(extension) == "stl") {
        // STL has no shared vertices: the same corners, facet by facet, and the same vertex count
        // after merging exactly equal points.
        EXPECT_EQ(corners(back), corners(model));
        EXPECT_EQ(back.vertex_count(), model.vertex_count());
      } else {
        EXPECT_EQ(back.vertices(), model.vertices());
        EXPECT_EQ(back.triangles(), model.triangles());
      }
      if (std::string(extension) == "stl") {
        // Renumbered vertices change the order of the sums: equal to rounding.
        EXPECT_NEAR(back.content(), model.content(), 1e-13 * model.content());
      } else {
        EXPECT_EQ(back.content(), model.content());
      }
    }
  }
  for (const auto& name : polygons) {
    const Model model = load_model(dataset(name));
    for (const char* extension : {"xy", "csv"}) {
      SCOPED_TRACE(name + "." + extension);
      const Model back = written_back(model, name + "." + extension);
      EXPECT_EQ(back.vertices(), model.vertices());
      EXPECT_EQ(back.content(), model.content());
    }
  }
  std::sort(written.begin(), written.end());
  EXPECT_EQ(list_dir(dir), written);  // nothing else, in particular no *.tmp-* file
  EXPECT_FALSE(has_temporary(dir));
}

TEST(ModelIo, SavedFilesAreValidForOpenMeshToo) {
  const std::string dir = temp_dir();
  const Model model = holdfast::test::transformed(load_model(dataset("pawn-312.off")),
                                                     holdfast::test::rotation(0.7, {1, 1, 0}), {0.1, 0.2, 0.3});
  for (const char* extension : {"obj", "ply", "stl"}) {
    const std::string path = dir + "/pawn." + extension;
    save_model(model, path);
    const RawMesh theirs = read_mesh_with_openmesh(path);
    EXPECT_EQ(theirs.triangles.size(), model.triangles().size()) << extension;
  }
  // Our own readers give back every bit of the rotated (non-float) coordinates.
  save_model(model, dir + "/pawn.off");
  EXPECT_EQ(load_model(dir + "/pawn.off").vertices(), model.vertices());
}

TEST(ModelIo, SaveRefusesTheWrongKindOfFile) {
  const std::string dir = temp_dir();
  const Model square = load_model(dataset("square.xy"));
  const Model cube = load_model(dataset("cube.off"));
  for (const char* name : {"square.off", "square.stl", "square.obj"}) {
    const Caught caught = input_error([&] { save_model(square, dir + "/" + name); });
    EXPECT_TRUE(contains(caught.message, name)) << caught.message;
  }
  for (const char* name : {"cube.xy", "cube.csv", "cube.om", "cube.abc", "cube"}) {
    const Caught caught = input_error([&] { save_model(cube, dir + "/" + name); });
    EXPECT_TRUE(contains(caught.message, name)) << caught.message;
  }
  EXPECT_TRUE(list_dir(dir).empty());
  // An output folder that does not exist: refused, nothing written anywhere.
  const Caught missing = input_error([&] { save_model(cube, dir + "/no-such-folder/cube.off"); });
  EXPECT_TRUE(contains(missing.message, "no-such-folder/cube.off")) << missing.message;
  EXPECT_TRUE(list_dir(dir).empty());
}

TEST(ModelIo, SaveOverAFolderLeavesNoTemporaryFile) {
  const std::string dir = temp_dir();
  std::filesystem::create_directory(dir + "/taken.off");  // the rename onto it must fail
  const Model cube = load_model(dataset("cube.off"));
  input_error([&] { save_model(cube, dir + "/taken.off"); });
  EXPECT_EQ(list_dir(dir), std::vector<std::string>{"taken.off"});
  EXPECT_TRUE(std::filesystem::is_empty(dir + "/taken.off"));
}

TEST(ModelIo, SaveReplacesAnExistingFile) {
  const std::string dir = temp_dir();
  write_text(dir + "/m.off", "old contents that are much longer than nothing at all ...");
  save_model(load_model(dataset("tetrahedron.off")), dir + "/m.off");
  EXPECT_EQ(load_model(dir + "/m.off").element_count(), 4);
  EXPECT_EQ(list_dir(dir), std::vector<std::string>{"m.off"});
}

TEST(ModelIo, WriteFileAtomicallyRemovesTheTemporaryOnFailure) {
  const std::string dir = temp_dir();
  const std::string path = dir + "/out.txt";
  EXPECT_THROW(write_file_atomically(path,
                                     [](std::ostream& out) {
                                       out << "half";
                                       throw std::runtime_error("writer failed");
                                     }),
               std::runtime_error);
  EXPECT_TRUE(list_dir(dir).empty());
  write_file_atomically(path, [](std::ostream& out) { out << "whole"; });
  EXPECT_EQ(read_text(path), "whole");
  EXPECT_EQ(list_dir(dir), std::vector<std::string>{"out.txt"});
}

TEST(ModelIo, FileExtension) {
  EXPECT_EQ(file_extension("a/b.OFF"), "off");
  EXPECT_EQ(file_extension("model.tar.Stl"), "stl");
  EXPECT_EQ(file_extension("dir.v2/model"), "");
  EXPECT_EQ(file_extension("model"), "");
}
