#include "holdfast/contact.h"

#include "holdfast/errors.h"
#include "holdfast/model_io.h"
#include "holdfast/text_parsing.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <utility>

namespace holdfast {

const NameTable<ConeNorm>& cone_norm_names() {
  static const NameTable<ConeNorm> names("cone normalisation",
                                         {{ConeNorm::unit_normal, "unit-normal"}, {ConeNorm::unit_edge, "unit-edge"}});
  return names;
}

std::string to_string(ConeNorm norm) { return cone_norm_names().to_string(norm); }
ConeNorm cone_norm_from_string(const std::string& name) { return cone_norm_names().from_string(name); }

void ContactSettings::validate() const {
  if (!(mu >= 0.0) || !std::isfinite(mu)) {
    throw std::invalid_argument("friction coefficient mu must be a finite number >= 0, got " + format_number(mu));
  }
  // Beyond this a cone is a half-space to every digit the hull can resolve.
  if (mu > 1e6) throw std::invalid_argument("friction coefficient mu must be at most 1e6, got " + format_number(mu));
  if (cone_edges < 3) {
    throw std::invalid_argument("a friction cone needs at least 3 edges, got " + std::to_string(cone_edges));
  }
  if (cone_edges > 1024) {
    throw std::invalid_argument("at most 1024 cone edges, got " + std::to_string(cone_edges));
  }
  if (lambda && (!(*lambda > 0.0) || !std::isfinite(*lambda))) {
    throw std::invalid_argument("lambda must be a finite number > 0 (or auto), got " + format_number(*lambda));
  }
  if (torque_origin && !torque_origin->allFinite()) {
    throw std::invalid_argument("the torque origin must have finite coordinates");
  }
}

std::vector<Contact> element_contacts(const Model& model) {
  std::vector<Contact> contacts(model.element_count());
  for (int e = 0; e < model.element_count(); ++e) contacts[e] = {model.centre(e), model.inward_normal(e), e};
  return contacts;
}

std::vector<Contact> read_contacts(const std::string& path, int dimension) {
  std::error_code ignored;
  if (std::filesystem::is_directory(path, ignored)) throw InputError(path, 0, "is a folder, not a contacts file");
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, "cannot open the contacts file");
  LineReader reader(in, path);
  const std::size_t expected = dimension == 2 ? 4 : 6;
  const char* layout = dimension == 2 ? "x,y,nx,ny" : "x,y,z,nx,ny,nz";
  std::vector<Contact> contacts;
  const auto header = split_fields(layout, /*commas_separate=*/true);
  std::string line;
  bool first_line = true;
  while (reader.next(line)) {
    const auto fields = split_fields(line, /*commas_separate=*/true);
    const long at = reader.line_number();
    // A spreadsheet's header line naming the columns, exactly in this layout, is skipped.
    if (std::exchange(first_line, false) && fields == header) continue;
    if (fields.size() != expected) {
      throw InputError(path, at, "expected " + std::to_string(expected) + " numbers (" + layout + ") for a " +
                                     std::to_string(dimension) + "D contact, found " + std::to_string(fields.size()));
    }
    std::vector<double> v;
    for (const auto& field : fields) v.push_back(parse_number(field, path, at, "a contact coordinate"));
    Contact contact;
    const int d = dimension;
    contact.point = Eigen::Vector3d(v[0], v[1], d == 3 ? v[2] : 0.0);
    contact.normal = Eigen::Vector3d(v[d], v[d + 1], d == 3 ? v[d + 2] : 0.0);
    // stableNorm: the squares of components beyond 1e154 overflow (found by fuzz_contacts: a
    // normal (1e200, 0) came back as zero).
    const double length = contact.normal.stableNorm();
    if (!(length > 1e-300)) throw InputError(path, at, "the contact normal is zero");
    contact.normal /= length;
    contacts.push_back(contact);
  }
  if (contacts.empty()) throw InputError(path, 0, std::string("no contacts found (expected lines ") + layout + ")");
  return contacts;
}

void write_contacts(const std::string& path, const std::vector<Contact>& contacts, int dimension) {
  write_file_atomically(path, [&](std::ostream& out) {
    out << (dimension == 2 ? "x,y,nx,ny\n" : "x,y,z,nx,ny,nz\n");
    for (const auto& contact : contacts) {
      std::string line;
      // + 0.0 turns -0 into 0.
      for (int i = 0; i < dimension; ++i) line += format_number(contact.point[i] + 0.0) + ",";
      for (int i = 0; i < dimension; ++i) {
        line += format_number(contact.normal[i] + 0.0) + (i + 1 < dimension ? "," : "");
      }
      if (contact.element >= 0) line += "  # element " + std::to_string(contact.element);
      out << line << '\n';
    }
  });
}

TorqueFrame torque_frame(const Model& model, const ContactSettings& settings) {
  TorqueFrame frame;
  frame.origin_at_centroid = !settings.torque_origin.has_value();
  frame.origin = settings.torque_origin.value_or(model.centroid());
  if (model.dimension() == 2) frame.origin.z() = 0.0;
  // Torques take p - o: far enough away, rounding in that difference swallows where on the
  // object the contacts are (at 1e6 radii, they keep 1e-10 of the radius).
  const double radius = model.radius_about(model.centroid());
  const double offset = (frame.origin - model.centroid()).stableNorm();
  if (offset > 1e6 * radius) {
    throw std::invalid_argument("the torque origin is " + format_number(offset) +
                                " from the model's centroid, more than 1e6 times the model's radius (" +
                                format_number(radius) + "): torques would lose the contact positions to rounding");
  }
  frame.rho = model.radius_about(frame.origin);
  frame.lambda_auto = !settings.lambda.has_value();
  frame.lambda = settings.lambda.value_or(1.0 / frame.rho);
  return frame;
}

}  // namespace holdfast
