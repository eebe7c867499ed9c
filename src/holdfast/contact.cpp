#include "holdfast/contact.h"

#include "holdfast/enum_names.h"
#include "holdfast/errors.h"
#include "holdfast/model_io.h"
#include "holdfast/text_parsing.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <utility>

namespace holdfast {

HOLDFAST_DEFINE_ENUM_NAMES(ConeNorm, cone_norm, "cone normalisation",
                           {{ConeNorm::unit_normal, "unit-normal"}, {ConeNorm::unit_edge, "unit-edge"}})
HOLDFAST_DEFINE_ENUM_PARSER(ConeNorm, cone_norm)
HOLDFAST_DEFINE_ENUM_NAMES(ForceNorm, force_norm, "force norm", {{ForceNorm::l1, "l1"}, {ForceNorm::linf, "linf"}})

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

std::vector<Contact> element_contacts(const Model& model, const std::vector<int>& elements) {
  std::vector<Contact> contacts(elements.size());
  for (std::size_t i = 0; i < elements.size(); ++i) {
    const int e = elements[i];
    contacts[i] = {model.centre(e), model.inward_normal(e), e};
  }
  return contacts;
}

std::vector<Contact> read_contacts(const std::string& path, int dimension, std::vector<long>* lines) {
  std::error_code ignored;
  if (std::filesystem::is_directory(path, ignored)) throw InputError::cannot_open(path, "is a folder, not a contacts file");
  std::ifstream in(path);
  if (!in) throw InputError::cannot_open(path, "cannot open the contacts file");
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
    if (lines != nullptr) lines->push_back(at);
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
  // Every evaluation and search takes its frame here: the one place an open surface is refused.
  if (!model.closed() && !settings.allow_open) {
    throw InputError(model.source(), 0,
                     "the mesh is not closed: " + std::to_string(model.boundary_edges()) +
                         " boundary edges (each on one triangle); --allow-open takes it as an open surface, "
                         "normals as its triangles wind");
  }
  TorqueFrame frame;
  frame.origin_at_centroid = !settings.torque_origin.has_value();
  frame.origin = settings.torque_origin.value_or(model.centroid());
  frame.centroid = model.centroid();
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

namespace {

Eigen::Vector3d closest_on_segment(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / std::max(ab.squaredNorm(), 1e-300), 0.0, 1.0);
  return a + t * ab;
}

// Ericson, Real-Time Collision Detection, 5.1.5: the point of triangle abc nearest p.
Eigen::Vector3d closest_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                    const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + d1 / (d1 - d3) * ab;
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + d2 / (d2 - d6) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
  const double denominator = 1.0 / (va + vb + vc);
  return a + ab * (vb * denominator) + ac * (vc * denominator);
}

}  // namespace

std::optional<OffSurface> contact_off_surface(const Model& model, const std::vector<Contact>& contacts) {
  const double rho = model.radius_about(model.centroid());
  const double tolerance = 1e-3 * rho;
  const auto& vertices = model.vertices();
  std::vector<double> distance(model.element_count());
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    const Contact& contact = contacts[i];
    double nearest = std::numeric_limits<double>::infinity();
    for (int e = 0; e < model.element_count(); ++e) {
      const auto ids = model.element_vertices(e);
      const Eigen::Vector3d q = model.dimension() == 2
                                    ? closest_on_segment(contact.point, vertices[ids[0]], vertices[ids[1]])
                                    : closest_on_triangle(contact.point, vertices[ids[0]], vertices[ids[1]],
                                                          vertices[ids[2]]);
      distance[e] = (contact.point - q).norm();
      nearest = std::min(nearest, distance[e]);
    }
    if (nearest > tolerance) {
      char message[160];
      std::snprintf(message, sizeof message, "the contact is %.6g from the model's surface (at most 1e-3 rho = %.6g)",
                    nearest, tolerance);
      return OffSurface{i, message};
    }
    double best_alignment = -2.0;
    for (int e = 0; e < model.element_count(); ++e) {
      if (distance[e] <= nearest + 1e-9 * rho) {
        best_alignment = std::max(best_alignment, contact.normal.dot(model.inward_normal(e)));
      }
    }
    if (best_alignment < 0.0) {
      return OffSurface{i, "the contact normal points out of the model (normals must point inward)"};
    }
  }
  return std::nullopt;
}

void check_contacts_on_surface(const Model& model, const std::vector<Contact>& contacts, const std::string& path,
                               const std::vector<long>& lines) {
  if (const auto off = contact_off_surface(model, contacts)) {
    throw InputError(path, off->index < lines.size() ? lines[off->index] : 0, off->problem);
  }
}

}  // namespace holdfast
