// OFF meshes: the text format and OpenMesh's binary one.
#include "holdfast/errors.h"
#include "holdfast/mesh_formats.h"
#include "holdfast/text_parsing.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <istream>
#include <limits>

namespace holdfast::mesh_formats {
namespace {

RawMesh read_off_text(std::istream& in, const std::string& file) {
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
  std::vector<std::string> v;  // each line's fields, reused
  for (long long i = 0; i < nv; ++i) {
    if (!reader.next(line)) {
      throw InputError(file, reader.line_number(),
                       "file ends after " + std::to_string(i) + " of " + std::to_string(nv) + " vertices");
    }
    split_fields(line, v);
    if (v.size() < 3) {
      throw InputError(file, reader.line_number(),
                       "expected 3 coordinates per vertex, found " + std::to_string(v.size()));
    }
    const long at = reader.line_number();
    mesh.vertices.emplace_back(parse_number(v[0], file, at, "x"), parse_number(v[1], file, at, "y"),
                               parse_number(v[2], file, at, "z"));
  }
  std::vector<std::string>& tokens = v;
  std::vector<long long> ids;
  for (long long f = 0; f < nf; ++f) {
    if (!reader.next(line)) {
      throw InputError(file, reader.line_number(),
                       "file ends after " + std::to_string(f) + " of " + std::to_string(nf) + " faces");
    }
    split_fields(line, tokens);
    const long at = reader.line_number();
    const long long k = parse_integer(tokens[0], file, at, "the face's vertex count");
    if (k < 0 || static_cast<long long>(tokens.size()) - 1 < k) {
      throw InputError(file, at, "the face announces " + tokens[0] + " vertices but lists " +
                                     std::to_string(tokens.size() - 1));
    }
    ids.clear();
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

}  // namespace

RawMesh read_off(std::istream& in, const std::string& file) {
  std::string first;
  std::getline(in, first);
  if (first.find("BINARY") != std::string::npos) return read_off_binary(in, first, file);
  in.seekg(0);
  return read_off_text(in, file);
}

}  // namespace holdfast::mesh_formats
