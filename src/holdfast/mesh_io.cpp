#include "holdfast/mesh_io.h"

#include "holdfast/errors.h"
#include "holdfast/model.h"
#include "holdfast/model_io.h"
#include "holdfast/text_parsing.h"

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/IO/IOManager.hh>
#include <OpenMesh/Core/IO/importer/BaseImporter.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <OpenMesh/Core/System/omstream.hh>

#include <Eigen/Geometry>

#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <sys/time.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <ostream>
#include <stdexcept>

namespace holdfast {
namespace {

// Counts from a file header are not trusted for allocation.
constexpr std::size_t kMaxReserve = 1u << 20;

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

// ---------------------------------------------------------------------------------------- OFF

RawMesh read_off(std::istream& in, const std::string& file) {
  LineReader reader(in, file);
  std::string line;
  if (!reader.next(line)) throw InputError(file, 0, "empty file (expected an OFF header)");
  auto fields = split_fields(line);
  const std::string& keyword = fields[0];
  const bool is_off = keyword.size() >= 3 && keyword.compare(keyword.size() - 3, 3, "OFF") == 0;
  if (!is_off || keyword.find_first_of("4n") != std::string::npos) {
    throw InputError(file, reader.line_number(),
                     "expected an 'OFF' header (3D, text), found '" + keyword + "'");
  }
  const bool has_texture = keyword.find("ST") != std::string::npos;
  fields.erase(fields.begin());
  if (fields.empty()) {
    if (!reader.next(line)) throw InputError(file, reader.line_number(), "missing the vertex and face counts");
    fields = split_fields(line);
  }
  if (fields.size() < 2) {
    throw InputError(file, reader.line_number(), "expected the counts 'vertices faces [edges]'");
  }
  const long long nv = parse_integer(fields[0], file, reader.line_number(), "the vertex count");
  const long long nf = parse_integer(fields[1], file, reader.line_number(), "the face count");
  if (nv < 0 || nf < 0 || nv > std::numeric_limits<int>::max()) {
    throw InputError(file, reader.line_number(), "invalid vertex or face count");
  }
  (void)has_texture;  // extra per-vertex values (colour, normal, texture) are ignored below

  RawMesh mesh;
  mesh.vertices.reserve(std::min<std::size_t>(nv, kMaxReserve));
  for (long long i = 0; i < nv; ++i) {
    if (!reader.next(line)) {
      throw InputError(file, reader.line_number(),
                       "file ends after " + std::to_string(i) + " of " + std::to_string(nv) + " vertices");
    }
    const auto v = split_fields(line);
    if (v.size() < 3) {
      throw InputError(file, reader.line_number(),
                       "expected 3 coordinates per vertex, found " + std::to_string(v.size()));
    }
    const long at = reader.line_number();
    mesh.vertices.emplace_back(parse_number(v[0], file, at, "x"), parse_number(v[1], file, at, "y"),
                               parse_number(v[2], file, at, "z"));
  }
  for (long long f = 0; f < nf; ++f) {
    if (!reader.next(line)) {
      throw InputError(file, reader.line_number(),
                       "file ends after " + std::to_string(f) + " of " + std::to_string(nf) + " faces");
    }
    const auto tokens = split_fields(line);
    const long at = reader.line_number();
    const long long k = parse_integer(tokens[0], file, at, "the face's vertex count");
    if (k < 0 || static_cast<long long>(tokens.size()) - 1 < k) {
      throw InputError(file, at, "the face announces " + tokens[0] + " vertices but lists " +
                                     std::to_string(tokens.size() - 1));
    }
    std::vector<long long> ids;
    for (long long j = 1; j <= k; ++j) ids.push_back(parse_integer(tokens[j], file, at, "a vertex index"));
    add_polygon(mesh, ids, file, at);
  }
  if (reader.next(line)) {
    throw InputError(file, reader.line_number(),
                     "unexpected data after the " + std::to_string(nf) + " faces the header announced");
  }
  return mesh;
}

// Binary OFF, laid out as OpenMesh writes and reads it: the line "OFF BINARY", then 32-bit
// little-endian integers (the vertex, face and edge counts; per face, its vertex count and ids)
// and 32-bit floats (three per vertex). (OpenMesh's own reader loops over counts the file cannot
// hold, and reads colours and normals only on its writer's conventions: those are refused.) The
// stream is positioned after the header line.
RawMesh read_off_binary(std::istream& in, const std::string& header, const std::string& file) {
  const auto first = header.find_first_not_of(" \t\r");
  const auto last = header.find_last_not_of(" \t\r");
  if (first == std::string::npos || header.substr(first, last - first + 1) != "OFF BINARY") {
    std::string shown = header.substr(0, 40);
    for (char& c : shown) {
      if (!std::isprint(static_cast<unsigned char>(c))) c = '?';
    }
    throw InputError(file, 1, "binary OFF must start with the line 'OFF BINARY' (colours, normals and texture "
                              "coordinates are not read), found '" + shown + "'");
  }
  const auto data_start = in.tellg();
  in.seekg(0, std::ios::end);
  const auto data_end = in.tellg();
  in.seekg(data_start);
  long double left = static_cast<long double>(data_end - data_start);
  auto take = [&](void* out, std::size_t bytes, const std::string& what) {
    if (left < bytes || !in.read(static_cast<char*>(out), static_cast<std::streamsize>(bytes))) {
      throw InputError(file, 0, "binary OFF: the file ends in " + what);
    }
    left -= bytes;
  };
  std::uint32_t counts[3];
  take(counts, sizeof counts, "the vertex, face and edge counts");  // little-endian on every target
  const std::uint32_t nv = counts[0], nf = counts[1];
  if (12.0L * nv + 16.0L * nf > left) {
    throw InputError(file, 0,
                     "binary OFF: the header announces " + std::to_string(nv) + " vertices and " + std::to_string(nf) +
                         " faces, which take at least " + std::to_string(12ull * nv + 16ull * nf) +
                         " bytes, but the file has only " + std::to_string(static_cast<unsigned long long>(left)) +
                         " bytes after them");
  }
  RawMesh mesh;
  mesh.vertices.reserve(nv);  // bounded by the file's size, just checked
  for (std::uint32_t i = 0; i < nv; ++i) {
    float p[3];
    take(p, sizeof p, "vertex " + std::to_string(i));
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2])) {
      throw InputError(file, 0, "binary OFF: vertex " + std::to_string(i) + " has a coordinate that is not finite");
    }
    mesh.vertices.emplace_back(p[0], p[1], p[2]);
  }
  std::vector<long long> ids;
  for (std::uint32_t f = 0; f < nf; ++f) {
    std::uint32_t count = 0;
    take(&count, sizeof count, "face " + std::to_string(f));
    if (4.0L * count > left) {
      throw InputError(file, 0, "binary OFF: face " + std::to_string(f) + " announces " + std::to_string(count) +
                                    " vertices, more than the rest of the file holds");
    }
    ids.resize(count);
    for (auto& id : ids) {
      std::uint32_t value = 0;
      take(&value, sizeof value, "face " + std::to_string(f));
      id = value;
    }
    add_polygon(mesh, ids, file, 0);
  }
  return mesh;
}

// ---------------------------------------------------------------------------------------- OBJ

RawMesh read_obj(std::istream& in, const std::string& file) {
  LineReader reader(in, file);
  RawMesh mesh;
  std::string line;
  while (reader.next(line)) {
    const auto tokens = split_fields(line);
    const long at = reader.line_number();
    if (tokens[0] == "v") {
      if (tokens.size() < 4) {
        throw InputError(file, at, "expected 'v x y z', found " + std::to_string(tokens.size() - 1) + " numbers");
      }
      mesh.vertices.emplace_back(parse_number(tokens[1], file, at, "x"), parse_number(tokens[2], file, at, "y"),
                                 parse_number(tokens[3], file, at, "z"));
    } else if (tokens[0] == "f") {
      std::vector<long long> ids;
      for (std::size_t j = 1; j < tokens.size(); ++j) {
        // "i", "i/t", "i//n" or "i/t/n": the vertex index comes first; negative counts back.
        const std::string index = tokens[j].substr(0, tokens[j].find('/'));
        const long long id = parse_integer(index, file, at, "a vertex index");
        if (id == 0) throw InputError(file, at, "OBJ vertex indices start at 1, found 0");
        ids.push_back(id > 0 ? id - 1 : static_cast<long long>(mesh.vertices.size()) + id);
      }
      add_polygon(mesh, ids, file, at);
    }
    // Every other statement (vn, vt, g, o, s, usemtl, mtllib, l, p, ...) carries no geometry we use.
  }
  if (mesh.vertices.empty()) throw InputError(file, 0, "no vertices ('v x y z' lines) found");
  return mesh;
}

// ---------------------------------------------------------------------------------------- PLY

enum class PlyType { int8, uint8, int16, uint16, int32, uint32, float32, float64 };

struct PlyProperty {
  std::string name;
  PlyType type = PlyType::float32;
  bool is_list = false;
  PlyType count_type = PlyType::uint8;
};

struct PlyElement {
  std::string name;
  long long count = 0;
  std::vector<PlyProperty> properties;
};

PlyType ply_type(const std::string& name, const std::string& file, long line) {
  static const std::map<std::string, PlyType> types = {
      {"char", PlyType::int8},     {"int8", PlyType::int8},       {"uchar", PlyType::uint8},
      {"uint8", PlyType::uint8},   {"short", PlyType::int16},     {"int16", PlyType::int16},
      {"ushort", PlyType::uint16}, {"uint16", PlyType::uint16},   {"int", PlyType::int32},
      {"int32", PlyType::int32},   {"uint", PlyType::uint32},     {"uint32", PlyType::uint32},
      {"float", PlyType::float32}, {"float32", PlyType::float32}, {"double", PlyType::float64},
      {"float64", PlyType::float64}};
  const auto it = types.find(name);
  if (it == types.end()) throw InputError(file, line, "unknown PLY property type '" + name + "'");
  return it->second;
}

std::size_t ply_size_of(PlyType type) {
  switch (type) {
    case PlyType::int8: case PlyType::uint8: return 1;
    case PlyType::int16: case PlyType::uint16: return 2;
    case PlyType::int32: case PlyType::uint32: case PlyType::float32: return 4;
    case PlyType::float64: return 8;
  }
  return 1;
}

// Reads one binary value of `type` as a double (exact for every PLY type).
class PlyBinaryInput {
 public:
  PlyBinaryInput(std::istream& in, bool big_endian, std::string file)
      : in_(in), swap_(big_endian != host_is_big_endian()), file_(std::move(file)) {}

  double read(PlyType type, const std::string& where) {
    unsigned char bytes[8];
    const std::size_t size = ply_size_of(type);
    if (!in_.read(reinterpret_cast<char*>(bytes), static_cast<std::streamsize>(size))) {
      throw InputError(file_, 0, "file ends early, in " + where);
    }
    if (swap_) std::reverse(bytes, bytes + size);
    switch (type) {
      case PlyType::int8: return static_cast<double>(static_cast<std::int8_t>(bytes[0]));
      case PlyType::uint8: return static_cast<double>(bytes[0]);
      case PlyType::int16: return static_cast<double>(load<std::int16_t>(bytes));
      case PlyType::uint16: return static_cast<double>(load<std::uint16_t>(bytes));
      case PlyType::int32: return static_cast<double>(load<std::int32_t>(bytes));
      case PlyType::uint32: return static_cast<double>(load<std::uint32_t>(bytes));
      case PlyType::float32: return static_cast<double>(load<float>(bytes));
      case PlyType::float64: return load<double>(bytes);
    }
    return 0.0;
  }

 private:
  static bool host_is_big_endian() {
    const std::uint16_t probe = 1;
    unsigned char first;
    std::memcpy(&first, &probe, 1);
    return first == 0;
  }
  template <typename T>
  static T load(const unsigned char* bytes) {
    T value;
    std::memcpy(&value, bytes, sizeof value);
    return value;
  }

  std::istream& in_;
  bool swap_;
  std::string file_;
};

long long as_index(double value, const std::string& file, long line, const std::string& where) {
  if (value != std::floor(value) || std::abs(value) > 4e18) {
    throw InputError(file, line, "expected an integer in " + where);
  }
  return static_cast<long long>(value);
}

// The counts of a binary header are refused when the rest of the file cannot hold them (each
// element takes at least its fixed-size properties and its lists' lengths), before anything is
// read or reserved on their word.
void check_binary_ply_size(std::istream& in, const std::vector<PlyElement>& elements, const std::string& file) {
  const auto data_start = in.tellg();
  in.seekg(0, std::ios::end);
  const auto data_end = in.tellg();
  in.seekg(data_start);
  if (data_start < 0 || data_end < data_start) return;  // not seekable: the reads will tell
  const auto available = static_cast<long double>(data_end - data_start);
  long double needed = 0.0L;
  for (const auto& element : elements) {
    std::size_t smallest = 0;
    for (const auto& property : element.properties) {
      smallest += ply_size_of(property.is_list ? property.count_type : property.type);
    }
    needed += static_cast<long double>(element.count) * smallest;
    if (needed > available) {
      throw InputError(file, 0,
                       "the header announces " + std::to_string(element.count) + " '" + element.name +
                           "' elements of at least " + std::to_string(smallest) +
                           " bytes each, but the file has only " + std::to_string(data_end - data_start) +
                           " bytes after its header");
    }
  }
}

struct PlyHeader {
  std::string format;  // ascii, binary_little_endian or binary_big_endian
  std::vector<PlyElement> elements;
};

// The header after the magic line, up to and including 'end_header'.
PlyHeader read_ply_header(LineReader& reader, const std::string& file) {
  PlyHeader header;
  std::string& format = header.format;
  std::vector<PlyElement>& elements = header.elements;
  std::string line;
  for (;;) {
    if (!reader.next(line)) throw InputError(file, reader.line_number(), "the PLY header has no 'end_header'");
    const auto tokens = split_fields(line);
    const long at = reader.line_number();
    if (tokens[0] == "end_header") break;
    if (tokens[0] == "comment" || tokens[0] == "obj_info") continue;
    if (tokens[0] == "format") {
      if (tokens.size() < 2) throw InputError(file, at, "incomplete 'format' line");
      format = tokens[1];
      if (format != "ascii" && format != "binary_little_endian" && format != "binary_big_endian") {
        throw InputError(file, at, "unknown PLY format '" + format + "'");
      }
    } else if (tokens[0] == "element") {
      if (tokens.size() != 3) throw InputError(file, at, "expected 'element NAME COUNT'");
      const long long count = parse_integer(tokens[2], file, at, "the element count");
      if (count < 0) throw InputError(file, at, "negative element count");
      elements.push_back({tokens[1], count, {}});
    } else if (tokens[0] == "property") {
      if (elements.empty()) throw InputError(file, at, "'property' before any 'element'");
      PlyProperty property;
      if (tokens.size() == 5 && tokens[1] == "list") {
        property.is_list = true;
        property.count_type = ply_type(tokens[2], file, at);
        property.type = ply_type(tokens[3], file, at);
        property.name = tokens[4];
      } else if (tokens.size() == 3) {
        property.type = ply_type(tokens[1], file, at);
        property.name = tokens[2];
      } else {
        throw InputError(file, at, "expected 'property TYPE NAME' or 'property list COUNT_TYPE TYPE NAME'");
      }
      elements.back().properties.push_back(property);
    } else {
      throw InputError(file, at, "unknown PLY header line '" + tokens[0] + "'");
    }
  }
  if (format.empty()) throw InputError(file, 0, "the PLY header has no 'format' line");
  return header;
}

RawMesh read_ply(std::istream& in, const std::string& file) {
  LineReader reader(in, file, /*strip_comments=*/false);
  std::string line;
  if (!reader.next(line) || split_fields(line) != std::vector<std::string>{"ply"}) {
    throw InputError(file, reader.line_number(), "expected the PLY magic line 'ply'");
  }
  const PlyHeader header = read_ply_header(reader, file);
  const std::string& format = header.format;
  const std::vector<PlyElement>& elements = header.elements;

  const bool ascii = format == "ascii";
  if (!ascii) check_binary_ply_size(in, elements, file);

  RawMesh mesh;
  bool have_vertices = false, have_faces = false;
  PlyBinaryInput binary(in, format == "binary_big_endian", file);
  for (const auto& element : elements) {
    const bool is_vertex = element.name == "vertex";
    const bool is_face = element.name == "face";
    int x = -1, y = -1, z = -1, indices = -1;
    for (int p = 0; p < static_cast<int>(element.properties.size()); ++p) {
      const auto& property = element.properties[p];
      if (is_vertex && !property.is_list) {
        if (property.name == "x") x = p;
        if (property.name == "y") y = p;
        if (property.name == "z") z = p;
      }
      if (is_face && property.is_list && (property.name == "vertex_indices" || property.name == "vertex_index")) {
        indices = p;
      }
    }
    if (is_vertex) {
      if (x < 0 || y < 0 || z < 0) throw InputError(file, 0, "the PLY vertex element lacks x, y or z");
      have_vertices = true;
      mesh.vertices.reserve(std::min<std::size_t>(element.count, kMaxReserve));
    }
    if (is_face) {
      if (indices < 0) throw InputError(file, 0, "the PLY face element lacks a 'vertex_indices' list");
      have_faces = true;
    }
    // An element without properties holds nothing to read (in binary it takes no bytes, and its
    // count could be anything).
    if (element.properties.empty()) continue;
    for (long long i = 0; i < element.count; ++i) {
      const std::string where = "element '" + element.name + "' " + std::to_string(i);
      std::vector<std::string> tokens;
      std::size_t next_token = 0;
      long at = 0;
      if (ascii) {
        if (!reader.next(line)) throw InputError(file, reader.line_number(), "file ends early, in " + where);
        tokens = split_fields(line);
        at = reader.line_number();
      }
      auto value = [&](PlyType type) {
        if (!ascii) return binary.read(type, where);
        if (next_token >= tokens.size()) throw InputError(file, at, "too few values for " + where);
        (void)type;
        return parse_number(tokens[next_token++], file, at, "a PLY value");
      };
      Eigen::Vector3d point = Eigen::Vector3d::Zero();
      std::vector<long long> ids;
      for (int p = 0; p < static_cast<int>(element.properties.size()); ++p) {
        const auto& property = element.properties[p];
        if (!property.is_list) {
          const double v = value(property.type);
          if (is_vertex && (p == x || p == y || p == z)) point[p == x ? 0 : p == y ? 1 : 2] = v;
          continue;
        }
        const long long count = as_index(value(property.count_type), file, at, where);
        if (count < 0) throw InputError(file, at, "negative list length in " + where);
        for (long long k = 0; k < count; ++k) {
          const double v = value(property.type);
          if (p == indices) ids.push_back(as_index(v, file, at, where));
        }
      }
      if (ascii && next_token != tokens.size()) throw InputError(file, at, "too many values for " + where);
      if (is_vertex) {
        if (!point.allFinite()) throw InputError(file, at, "vertex coordinates must be finite, in " + where);
        mesh.vertices.push_back(point);
      }
      if (is_face) add_polygon(mesh, ids, file, at);
    }
  }
  if (!have_vertices || !have_faces) throw InputError(file, 0, "the PLY file needs a 'vertex' and a 'face' element");
  return mesh;
}

// ---------------------------------------------------------------------------------------- STL

RawMesh read_stl_text(std::istream& in, const std::string& file) {
  LineReader reader(in, file, /*strip_comments=*/false);
  RawMesh mesh;
  // STL repeats shared vertices in every facet; exactly equal coordinates are one vertex.
  std::map<std::array<double, 3>, int> vertex_ids;
  std::vector<long long> facet;
  bool in_facet = false;
  std::string line;
  while (reader.next(line)) {
    const auto tokens = split_fields(line);
    const long at = reader.line_number();
    const std::string& keyword = tokens[0];
    if (keyword == "solid" || keyword == "endsolid" || keyword == "outer" || keyword == "endloop") continue;
    if (keyword == "facet") {
      if (in_facet) throw InputError(file, at, "'facet' inside a facet (missing 'endfacet')");
      in_facet = true;
      facet.clear();
    } else if (keyword == "vertex") {
      if (!in_facet) throw InputError(file, at, "'vertex' outside a facet");
      if (tokens.size() != 4) throw InputError(file, at, "expected 'vertex x y z'");
      const std::array<double, 3> p = {parse_number(tokens[1], file, at, "x"), parse_number(tokens[2], file, at, "y"),
                                       parse_number(tokens[3], file, at, "z")};
      const auto [it, inserted] = vertex_ids.emplace(p, static_cast<int>(mesh.vertices.size()));
      if (inserted) mesh.vertices.emplace_back(p[0], p[1], p[2]);
      facet.push_back(it->second);
    } else if (keyword == "endfacet") {
      if (!in_facet) throw InputError(file, at, "'endfacet' without 'facet'");
      add_polygon(mesh, facet, file, at);
      in_facet = false;
    } else {
      throw InputError(file, at, "unexpected '" + keyword + "' in an ASCII STL file");
    }
  }
  if (in_facet) throw InputError(file, reader.line_number(), "file ends inside a facet");
  if (mesh.triangles.empty()) throw InputError(file, 0, "no facets found");
  return mesh;
}

// Binary STL: an 80-byte header, the triangle count (32-bit little-endian, checked against the
// file's size by the caller), then per facet a normal, three corners (32-bit floats) and two
// attribute bytes. Corners with exactly equal coordinates are one vertex, numbered in the order
// they first appear (as OpenMesh's reader and the ASCII reader number them). Read here rather than
// by OpenMesh, which drops degenerate facets without a word; here they reach the model's checks,
// which name them.
RawMesh read_stl_binary(std::istream& in, std::uint32_t count, const std::string& file) {
  RawMesh mesh;
  std::map<std::array<double, 3>, int> vertex_ids;
  mesh.triangles.reserve(count);  // the file's size holds them (checked by the caller)
  std::vector<long long> facet(3);
  for (std::uint32_t f = 0; f < count; ++f) {
    unsigned char record[50];
    if (!in.read(reinterpret_cast<char*>(record), sizeof record)) {
      throw InputError(file, 0, "binary STL: the file ends in facet " + std::to_string(f));
    }
    for (int k = 0; k < 3; ++k) {
      float corner[3];
      std::memcpy(corner, record + 12 + 12 * k, sizeof corner);  // little-endian on every target
      if (!std::isfinite(corner[0]) || !std::isfinite(corner[1]) || !std::isfinite(corner[2])) {
        throw InputError(file, 0, "facet " + std::to_string(f) + " has a corner that is not a finite number");
      }
      const std::array<double, 3> p = {corner[0], corner[1], corner[2]};
      const auto [it, inserted] = vertex_ids.emplace(p, static_cast<int>(mesh.vertices.size()));
      if (inserted) mesh.vertices.emplace_back(p[0], p[1], p[2]);
      facet[k] = it->second;
    }
    add_polygon(mesh, facet, file, 0);
  }
  return mesh;
}

// ------------------------------------------------------------------------------- via OpenMesh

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
  void set_color(VertexHandle, const OpenMesh::Vec3uc&) override {}
  void set_color(VertexHandle, const OpenMesh::Vec4uc&) override {}
  void set_color(VertexHandle, const OpenMesh::Vec3f&) override {}
  void set_color(VertexHandle, const OpenMesh::Vec4f&) override {}
  void set_texcoord(VertexHandle, const OpenMesh::Vec2f&) override {}
  void set_status(VertexHandle, const StatusInfo&) override {}
  void set_next(HalfedgeHandle, HalfedgeHandle) override {}
  void set_face(HalfedgeHandle, FaceHandle) override {}
  void request_face_texcoords2D() override {}
  void set_texcoord(HalfedgeHandle, const OpenMesh::Vec2f&) override {}
  void set_texcoord(VertexHandle, const OpenMesh::Vec3f&) override {}
  void set_texcoord(HalfedgeHandle, const OpenMesh::Vec3f&) override {}
  void set_status(HalfedgeHandle, const StatusInfo&) override {}
  void set_color(EdgeHandle, const OpenMesh::Vec3uc&) override {}
  void set_color(EdgeHandle, const OpenMesh::Vec4uc&) override {}
  void set_color(EdgeHandle, const OpenMesh::Vec3f&) override {}
  void set_color(EdgeHandle, const OpenMesh::Vec4f&) override {}
  void set_status(EdgeHandle, const StatusInfo&) override {}
  void set_normal(FaceHandle, const OpenMesh::Vec3f&) override {}
  void set_normal(FaceHandle, const OpenMesh::Vec3d&) override {}
  void set_color(FaceHandle, const OpenMesh::Vec3uc&) override {}
  void set_color(FaceHandle, const OpenMesh::Vec4uc&) override {}
  void set_color(FaceHandle, const OpenMesh::Vec3f&) override {}
  void set_color(FaceHandle, const OpenMesh::Vec4f&) override {}
  void set_status(FaceHandle, const StatusInfo&) override {}
  void add_texture_information(int, std::string) override {}

 private:
  VertexHandle add_point(double x, double y, double z) {
    points.emplace_back(x, y, z);
    return VertexHandle(static_cast<int>(points.size()) - 1);
  }
};

// Runs one OpenMesh read of `path`, an InputError when it fails, with OpenMesh's chatter kept
// off standard error.
void read_quietly_with_openmesh(const std::string& path, const std::function<bool()>& read) {
  omerr().disable();
  omlog().disable();
  omout().disable();
  if (!read()) throw InputError(path, 0, "OpenMesh could not read this file as a mesh");
}

// ------------------------------------------------------------- OpenMesh in a child process

// OpenMesh's readers trust their input: on malformed files they fail assertions (Debian builds
// keep them), or loop for billions of iterations on counts the file cannot hold. So every
// OpenMesh read runs in a child process, with limits on its time (half a second plus one per
// 20 MB of file) and its memory (4 GB more than the parent has mapped), and sends the mesh back
// through a pipe; a child that dies, overruns or sends more than the file could hold is a
// refusal. The child does only this: it has its own copy of OpenMesh's global streams and state.
void write_all(int fd, const std::string& bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t wrote = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (wrote < 0 && errno == EINTR) continue;
    if (wrote <= 0) return;
    done += static_cast<std::size_t>(wrote);
  }
}

template <typename T>
void append(std::string& bytes, const T& value) {
  bytes.append(reinterpret_cast<const char*>(&value), sizeof value);
}

std::string serialize(const RawMesh& mesh) {
  std::string bytes;
  append(bytes, static_cast<std::uint64_t>(mesh.vertices.size()));
  for (const auto& v : mesh.vertices) append(bytes, std::array<double, 3>{v.x(), v.y(), v.z()});
  append(bytes, static_cast<std::uint64_t>(mesh.triangles.size()));
  for (const auto& t : mesh.triangles) append(bytes, t);
  return bytes;
}

RawMesh deserialize(const std::string& bytes, const std::string& path) {
  std::size_t at = 0;
  auto take = [&](void* out, std::size_t size) {
    if (bytes.size() - at < size) throw InputError(path, 0, "OpenMesh's reader sent back an incomplete mesh");
    std::memcpy(out, bytes.data() + at, size);
    at += size;
  };
  RawMesh mesh;
  std::uint64_t count = 0;
  take(&count, sizeof count);
  if (count > (bytes.size() - at) / 24) throw InputError(path, 0, "OpenMesh's reader sent back an incomplete mesh");
  mesh.vertices.resize(count);
  for (auto& v : mesh.vertices) {
    std::array<double, 3> p;
    take(p.data(), sizeof p);
    v = {p[0], p[1], p[2]};
  }
  take(&count, sizeof count);
  if (count != (bytes.size() - at) / 12 || (bytes.size() - at) % 12 != 0) {
    throw InputError(path, 0, "OpenMesh's reader sent back an incomplete mesh");
  }
  mesh.triangles.resize(count);
  for (auto& t : mesh.triangles) take(t.data(), sizeof t);
  mesh.triangle_lines.assign(count, 0);
  return mesh;
}

// rt_sigaction's kernel argument (the same layout on x86-64 and AArch64).
struct KernelSigaction {
  void (*handler)(int);
  unsigned long flags;
  void (*restorer)();
  unsigned long mask;
};

void reset_signal_to_default(int signal_number) {
  KernelSigaction action{SIG_DFL, 0, nullptr, 0};
  ::syscall(SYS_rt_sigaction, signal_number, &action, nullptr, sizeof action.mask);
}

// The bytes of address space the process has mapped (with a sanitizer, its shadow too).
std::uint64_t mapped_bytes() {
  std::ifstream statm("/proc/self/statm");
  std::uint64_t pages = 0;
  statm >> pages;
  return pages * static_cast<std::uint64_t>(::sysconf(_SC_PAGESIZE));
}

RawMesh read_in_child_process(const std::string& path, const std::function<RawMesh()>& read) {
  std::error_code ignored;
  const std::uintmax_t size = std::filesystem::file_size(path, ignored);
  const std::uintmax_t file_bytes = size == static_cast<std::uintmax_t>(-1) ? 0 : size;
  // Processor time, not wall time: a reader running away burns it, while a loaded machine (or a
  // sanitizer build) only slows a good read down.
  const double seconds = 0.5 + static_cast<double>(file_bytes) / 20e6;
  const double wall_seconds = 20 * seconds;
  const std::uint64_t memory = mapped_bytes() + (4ull << 30);
  // A mesh as sent back takes 24 bytes per vertex and 12 per triangle: no format stores one in
  // fewer than a few bytes, so anything beyond this is a reader running away.
  const std::uintmax_t most = 64 * file_bytes + (1u << 20);

  int fds[2];
  if (::pipe(fds) != 0) throw std::runtime_error("cannot create a pipe to read " + path);
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    throw std::runtime_error("cannot start a process to read " + path);
  }
  if (pid == 0) {
    ::close(fds[0]);
    const int null = ::open("/dev/null", O_WRONLY);
    if (null >= 0) {
      ::dup2(null, STDOUT_FILENO);
      ::dup2(null, STDERR_FILENO);
    }
    // The parent's handlers (a fuzzer's, a sanitizer's, holdfast's own) are not the child's: a
    // failure in OpenMesh must end the child, nothing else. Sanitizer runtimes intercept
    // signal() and sigaction() and keep their own handlers, so the system call is made directly.
    for (int signal_number : {SIGABRT, SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGPROF, SIGALRM, SIGINT, SIGTERM, SIGPIPE}) {
      reset_signal_to_default(signal_number);
    }
    const rlimit address_space{memory, memory};
    ::setrlimit(RLIMIT_AS, &address_space);
    const auto start_timer = [](int which, double limit) {
      itimerval timer{};
      timer.it_value.tv_sec = static_cast<time_t>(limit);
      timer.it_value.tv_usec = static_cast<suseconds_t>((limit - static_cast<double>(timer.it_value.tv_sec)) * 1e6);
      ::setitimer(which, &timer, nullptr);
    };
    start_timer(ITIMER_PROF, seconds);
    start_timer(ITIMER_REAL, wall_seconds);  // a reader that waits rather than computes
    int code = 4;
    std::string payload;
    try {
      payload = serialize(read());
      code = 0;
    } catch (const InputError& error) {
      payload = error.problem();
      code = 3;
    } catch (...) {
    }
    write_all(fds[1], payload);
    ::_exit(code);
  }

  ::close(fds[1]);
  std::string bytes;
  char buffer[1 << 16];
  bool overran = false;
  for (;;) {
    const ssize_t got = ::read(fds[0], buffer, sizeof buffer);
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) break;
    bytes.append(buffer, static_cast<std::size_t>(got));
    if (bytes.size() > most) {
      overran = true;
      ::kill(pid, SIGKILL);
      break;
    }
  }
  ::close(fds[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (overran) throw InputError(path, 0, "OpenMesh's reader returned more than the file can hold");
  if (WIFSIGNALED(status)) {
    const int signal_number = WTERMSIG(status);
    throw InputError(path, 0,
                     signal_number == SIGPROF
                         ? "OpenMesh's reader did not finish in " + format_number(std::round(seconds * 10) / 10) +
                               " s of processor time on this file"
                     : signal_number == SIGALRM
                         ? "OpenMesh's reader did not finish in " + format_number(std::round(wall_seconds)) +
                               " s on this file"
                         : "OpenMesh's reader failed on this file (signal " + std::to_string(signal_number) + ")");
  }
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 4;
  if (code == 3) throw InputError(path, 0, bytes);
  if (code != 0) throw InputError(path, 0, "OpenMesh could not read this file as a mesh");
  return deserialize(bytes, path);
}

bool is_binary_stl(std::istream& in, std::uintmax_t size, std::uint32_t& declared) {
  char header[84];
  declared = 0;
  if (size < 84 || !in.read(header, 84)) return false;
  std::memcpy(&declared, header + 80, 4);  // little-endian on every machine holdfast targets
  return size == 84 + 50ull * declared;
}

std::uintmax_t file_size(std::istream& in) {
  in.seekg(0, std::ios::end);
  const auto size = static_cast<std::uintmax_t>(in.tellg());
  in.seekg(0, std::ios::beg);
  return size;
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

// IOManager::can_read("om") opens a file named after the format to look at its header, so it
// says no to formats it reads; the registered filter list is what the readers declare.
bool openmesh_reads_extension(const std::string& extension) {
  const std::string filters = OpenMesh::IO::IOManager().qt_read_filters();
  return !extension.empty() && filters.find("*." + extension + " ") != std::string::npos;
}

}  // namespace

RawMesh read_mesh_with_openmesh(const std::string& path) {
  return read_in_child_process(path, [&] {
    RawImporter importer;
    OpenMesh::IO::Options options;
    read_quietly_with_openmesh(path, [&] { return OpenMesh::IO::IOManager().read(path, importer, options); });
    RawMesh mesh;
    mesh.vertices = std::move(importer.points);
    for (const auto& face : importer.faces) {
      add_polygon(mesh, std::vector<long long>(face.begin(), face.end()), path, 0);
    }
    return mesh;
  });
}

SurfaceDefects surface_defects(const RawMesh& mesh) {
  struct Use {
    std::int64_t key;
    int triangle;
    bool operator<(const Use& other) const { return key != other.key ? key < other.key : triangle < other.triangle; }
  };
  std::vector<Use> uses;
  uses.reserve(3 * mesh.triangles.size());
  const std::int64_t n = static_cast<std::int64_t>(mesh.vertices.size()) + 1;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const int a = mesh.triangles[t][k], b = mesh.triangles[t][(k + 1) % 3];
      uses.push_back({std::min(a, b) * n + std::max(a, b), static_cast<int>(t)});
    }
  }
  std::sort(uses.begin(), uses.end());
  SurfaceDefects defects;
  int first_triangle = -1;
  for (std::size_t i = 0; i < uses.size();) {
    std::size_t j = i + 1;
    while (j < uses.size() && uses[j].key == uses[i].key) ++j;
    if (j - i != 2) {
      (j - i == 1 ? defects.boundary_edges : defects.nonmanifold_edges) += 1;
      if (first_triangle < 0 || uses[i].triangle < first_triangle) {
        first_triangle = uses[i].triangle;
        defects.first_edge = {static_cast<int>(uses[i].key / n), static_cast<int>(uses[i].key % n)};
      }
    }
    i = j;
  }
  if (first_triangle >= 0 && static_cast<std::size_t>(first_triangle) < mesh.triangle_lines.size()) {
    defects.first_edge_line = mesh.triangle_lines[first_triangle];
  }
  return defects;
}

RawMesh read_mesh_file(const std::string& path) {
  const std::string extension = file_extension(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "cannot open the file");

  if (extension == "obj") return read_obj(in, path);
  if (extension == "ply") return read_ply(in, path);
  if (extension == "off") {
    std::string first;
    std::getline(in, first);
    if (first.find("BINARY") != std::string::npos) return read_off_binary(in, first, path);
    in.seekg(0);
    return read_off(in, path);
  } else if (extension == "stl") {
    const auto size = file_size(in);
    std::uint32_t declared = 0;
    if (!is_binary_stl(in, size, declared)) {
      in.clear();
      in.seekg(0);
      // Binary headers often start with "solid" too; text has no NUL bytes, binary facets do
      // (in their attribute bytes and in most coordinates).
      std::string start(static_cast<std::size_t>(std::min<std::uintmax_t>(size, 4096)), '\0');
      in.read(start.data(), static_cast<std::streamsize>(start.size()));
      const bool text = start.rfind("solid", 0) == 0 && start.find('\0') == std::string::npos;
      if (text) {
        in.clear();
        in.seekg(0);
        return read_stl_text(in, path);
      }
      throw InputError(path, 0,
                       std::string("neither ASCII STL (") +
                           (start.rfind("solid", 0) == 0 ? "it holds binary data" : "no 'solid' at the start") +
                           ") nor binary STL (the header declares " + std::to_string(declared) +
                           " triangles, which take " + std::to_string(84 + 50ull * declared) +
                           " bytes, but the file has " + std::to_string(size) + ")");
    }
    in.clear();
    in.seekg(84);
    return read_stl_binary(in, declared, path);
  } else if (extension == "om") {
    return read_in_child_process(path, [&] { return read_om_in_this_process(path); });
  } else if (!openmesh_reads_extension(extension)) {
    throw InputError(path, 0,
                     (extension.empty() ? std::string("no file extension to tell the model format")
                                        : "unknown model format '." + extension + "'") +
                         " (expected .xy, .csv, .off, .obj, .ply, .stl or .om)");
  }
  return read_mesh_with_openmesh(path);
}

void write_mesh(const Model& model, std::ostream& out, const std::string& format) {
  const auto& vertices = model.vertices();
  const auto& triangles = model.triangles();
  auto point = [](const Eigen::Vector3d& p) {
    return format_number(p.x()) + " " + format_number(p.y()) + " " + format_number(p.z());
  };
  if (format == "off") {
    out << "OFF\n# holdfast mesh\n" << vertices.size() << ' ' << triangles.size() << " 0\n";
    for (const auto& v : vertices) out << point(v) << '\n';
    for (const auto& t : triangles) out << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
  } else if (format == "obj") {
    out << "# holdfast mesh: " << vertices.size() << " vertices, " << triangles.size() << " triangles\n";
    for (const auto& v : vertices) out << "v " << point(v) << '\n';
    for (const auto& t : triangles) out << "f " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << '\n';
  } else if (format == "ply") {
    out << "ply\nformat ascii 1.0\ncomment holdfast mesh\nelement vertex " << vertices.size()
        << "\nproperty double x\nproperty double y\nproperty double z\nelement face " << triangles.size()
        << "\nproperty list uchar int vertex_indices\nend_header\n";
    for (const auto& v : vertices) out << point(v) << '\n';
    for (const auto& t : triangles) out << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
  } else if (format == "stl") {
    out << "solid holdfast\n";
    for (const auto& t : triangles) {
      const Eigen::Vector3d n =
          (vertices[t[1]] - vertices[t[0]]).cross(vertices[t[2]] - vertices[t[0]]).normalized();
      out << "  facet normal " << point(n) << "\n    outer loop\n";
      for (int k = 0; k < 3; ++k) out << "      vertex " << point(vertices[t[k]]) << '\n';
      out << "    endloop\n  endfacet\n";
    }
    out << "endsolid holdfast\n";
  } else {
    throw InputError("cannot write meshes as '." + format + "' (use .off, .obj, .ply or .stl)");
  }
}

}  // namespace holdfast
