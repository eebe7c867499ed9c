// PLY meshes, ASCII and binary (either byte order): the 'vertex' element's x, y and z, the
// 'face' element's vertex index lists and its integer properties (as groups NAME=VALUE); every
// other element and property is read past.
#include "holdfast/errors.h"
#include "holdfast/mesh_formats.h"
#include "holdfast/text_parsing.h"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <istream>
#include <map>

namespace holdfast::mesh_formats {
namespace {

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

  // `where` names the value's element in the message of a file that ends early.
  template <typename Where>
  double read(PlyType type, const Where& where) {
    unsigned char bytes[8];
    const std::size_t size = ply_size_of(type);
    if (!in_.read(reinterpret_cast<char*>(bytes), static_cast<std::streamsize>(size))) {
      throw InputError(file_, 0, "file ends early, in " + where());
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

template <typename Where>
long long as_index(double value, const std::string& file, long line, const Where& where) {
  if (value != std::floor(value) || std::abs(value) > 4e18) {
    throw InputError(file, line, "expected an integer in " + where());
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

}  // namespace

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
  GroupLabels labels(mesh);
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
    // Reused from one element to the next: a million faces allocate nothing each.
    std::vector<std::string> tokens;
    std::vector<long long> ids;
    std::vector<std::string> groups;
    for (long long i = 0; i < element.count; ++i) {
      const auto where = [&] { return "element '" + element.name + "' " + std::to_string(i); };
      std::size_t next_token = 0;
      long at = 0;
      if (ascii) {
        if (!reader.next(line)) throw InputError(file, reader.line_number(), "file ends early, in " + where());
        split_fields(line, tokens);
        at = reader.line_number();
      }
      auto value = [&](PlyType type) {
        if (!ascii) return binary.read(type, where);
        if (next_token >= tokens.size()) throw InputError(file, at, "too few values for " + where());
        (void)type;
        return parse_number(tokens[next_token++], file, at, "a PLY value");
      };
      Eigen::Vector3d point = Eigen::Vector3d::Zero();
      ids.clear();
      groups.clear();
      for (int p = 0; p < static_cast<int>(element.properties.size()); ++p) {
        const auto& property = element.properties[p];
        if (!property.is_list) {
          const double v = value(property.type);
          if (is_vertex && (p == x || p == y || p == z)) point[p == x ? 0 : p == y ? 1 : 2] = v;
          if (is_face && property.type != PlyType::float32 && property.type != PlyType::float64 && v == std::floor(v)) {
            groups.push_back(property.name + "=" + std::to_string(static_cast<long long>(v)));
          }
          continue;
        }
        const long long count = as_index(value(property.count_type), file, at, where);
        if (count < 0) throw InputError(file, at, "negative list length in " + where());
        for (long long k = 0; k < count; ++k) {
          const double v = value(property.type);
          if (p == indices) ids.push_back(as_index(v, file, at, where));
        }
      }
      if (ascii && next_token != tokens.size()) throw InputError(file, at, "too many values for " + where());
      if (is_vertex) {
        if (!point.allFinite()) throw InputError(file, at, "vertex coordinates must be finite, in " + where());
        mesh.vertices.push_back(point);
      }
      if (is_face) {
        add_polygon(mesh, ids, file, at);
        labels.label(groups);
      }
    }
  }
  labels.finish();
  if (!have_vertices || !have_faces) throw InputError(file, 0, "the PLY file needs a 'vertex' and a 'face' element");
  return mesh;
}

}  // namespace holdfast::mesh_formats
