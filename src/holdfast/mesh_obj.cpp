// OBJ meshes: vertices, faces and the faces' groups (`g` names and the `usemtl` material);
// every other statement is skipped.
#include "holdfast/errors.h"
#include "holdfast/mesh_formats.h"
#include "holdfast/text_parsing.h"

#include <istream>

namespace holdfast::mesh_formats {

RawMesh read_obj(std::istream& in, const std::string& file) {
  LineReader reader(in, file);
  RawMesh mesh;
  GroupLabels labels(mesh);
  std::vector<std::string> groups;  // of the last `g`
  std::string material;             // of the last `usemtl`
  std::string line;
  std::vector<std::string> tokens;  // each line's fields, reused
  std::vector<long long> ids;
  std::vector<std::string> names;
  while (reader.next(line)) {
    split_fields(line, tokens);
    const long at = reader.line_number();
    if (tokens[0] == "v") {
      if (tokens.size() < 4) {
        throw InputError(file, at, "expected 'v x y z', found " + std::to_string(tokens.size() - 1) + " numbers");
      }
      mesh.vertices.emplace_back(parse_number(tokens[1], file, at, "x"), parse_number(tokens[2], file, at, "y"),
                                 parse_number(tokens[3], file, at, "z"));
    } else if (tokens[0] == "f") {
      ids.clear();
      for (std::size_t j = 1; j < tokens.size(); ++j) {
        // "i", "i/t", "i//n" or "i/t/n": the vertex index comes first; negative counts back.
        const std::string index = tokens[j].substr(0, tokens[j].find('/'));
        const long long id = parse_integer(index, file, at, "a vertex index");
        if (id == 0) throw InputError(file, at, "OBJ vertex indices start at 1, found 0");
        ids.push_back(id > 0 ? id - 1 : static_cast<long long>(mesh.vertices.size()) + id);
      }
      add_polygon(mesh, ids, file, at);
      names = groups;
      if (!material.empty()) names.push_back(material);
      labels.label(names);
    } else if (tokens[0] == "g") {
      groups.assign(tokens.begin() + 1, tokens.end());
    } else if (tokens[0] == "usemtl") {
      material = tokens.size() > 1 ? tokens[1] : "";
    }
    // Every other statement (vn, vt, o, s, mtllib, l, p, ...) carries nothing we use.
  }
  labels.finish();
  if (mesh.vertices.empty()) throw InputError(file, 0, "no vertices ('v x y z' lines) found");
  return mesh;
}

}  // namespace holdfast::mesh_formats
