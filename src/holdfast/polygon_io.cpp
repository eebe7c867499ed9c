#include "holdfast/polygon_io.h"

#include "holdfast/errors.h"
#include "holdfast/text_parsing.h"

#include <ostream>

namespace holdfast {

Model read_polygon(std::istream& in, const std::string& source) {
  LineReader reader(in, source);
  std::vector<Eigen::Vector2d> vertices;
  std::vector<long> lines;
  std::string line;
  while (reader.next(line)) {
    const auto fields = split_fields(line, /*commas_separate=*/true);
    if (fields.size() != 2) {
      throw InputError(source, reader.line_number(),
                       "expected 2 numbers (x y) per vertex, found " + std::to_string(fields.size()) +
                           (fields.size() == 1 ? " field" : " fields"));
    }
    const double x = parse_number(fields[0], source, reader.line_number(), "x");
    const double y = parse_number(fields[1], source, reader.line_number(), "y");
    vertices.emplace_back(x, y);
    lines.push_back(reader.line_number());
  }
  if (vertices.empty()) throw InputError(source, 0, "no vertices found (expected one 'x y' per line)");
  return Model::polygon(std::move(vertices), source, std::move(lines));
}

void write_polygon(const Model& model, std::ostream& out, char separator) {
  out << "# holdfast polygon: " << model.vertex_count() << " vertices, the last joins the first\n";
  for (const auto& v : model.vertices()) {
    out << format_number(v.x()) << separator << format_number(v.y()) << '\n';
  }
}

}  // namespace holdfast
