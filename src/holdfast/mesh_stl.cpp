// STL meshes, ASCII and binary; corners with exactly equal coordinates are one vertex.
#include "holdfast/errors.h"
#include "holdfast/mesh_formats.h"
#include "holdfast/text_parsing.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <istream>
#include <unordered_map>

namespace holdfast::mesh_formats {
namespace {

// Corners with exactly equal coordinates (== on doubles, so -0 and 0 are one) share an id.
struct CornerHash {
  std::size_t operator()(const std::array<double, 3>& p) const {
    std::uint64_t hash = 0;
    for (double coordinate : p) {
      const double unsigned_zero = coordinate + 0.0;  // -0 + 0 is +0: equal values hash alike
      std::uint64_t bits;
      std::memcpy(&bits, &unsigned_zero, sizeof bits);
      hash = (hash ^ bits) * 0x9e3779b97f4a7c15ull;
      hash ^= hash >> 29;
    }
    return static_cast<std::size_t>(hash);
  }
};
using CornerIds = std::unordered_map<std::array<double, 3>, int, CornerHash>;

RawMesh read_stl_text(std::istream& in, const std::string& file) {
  LineReader reader(in, file, /*strip_comments=*/false);
  RawMesh mesh;
  // STL repeats shared vertices in every facet; exactly equal coordinates are one vertex.
  CornerIds vertex_ids;
  std::vector<long long> facet;
  bool in_facet = false;
  std::string line;
  std::vector<std::string> tokens;  // each line's fields, reused
  while (reader.next(line)) {
    split_fields(line, tokens);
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
      const auto [it, inserted] = vertex_ids.try_emplace(p, static_cast<int>(mesh.vertices.size()));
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
  CornerIds vertex_ids;
  vertex_ids.reserve(count / 2 + 3);  // a closed mesh has about half as many vertices as facets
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
      const auto [it, inserted] = vertex_ids.try_emplace(p, static_cast<int>(mesh.vertices.size()));
      if (inserted) mesh.vertices.emplace_back(p[0], p[1], p[2]);
      facet[k] = it->second;
    }
    add_polygon(mesh, facet, file, 0);
  }
  return mesh;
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

}  // namespace

RawMesh read_stl(std::istream& in, const std::string& path) {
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
}

}  // namespace holdfast::mesh_formats
