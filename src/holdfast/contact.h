// Contacts and the settings that turn them into wrenches (SPEC section 2).
#pragma once

#include "holdfast/model.h"
#include "holdfast/name_table.h"

#include <Eigen/Core>

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace holdfast {

// How the cone edges are scaled: normal component 1 (edge length sqrt(1 + mu^2), as GraspIt!
// and Dex-Net), or each edge of unit length (as OpenRAVE and Simox).
enum class ConeNorm { unit_normal, unit_edge };

const NameTable<ConeNorm>& cone_norm_names();
std::string to_string(ConeNorm norm);
ConeNorm cone_norm_from_string(const std::string& name);  // throws std::invalid_argument

// How the contact forces are bounded (SPEC section 3, Force norm): l1, their total normal force
// is 1 (the paper's wrench set, conv(W)); linf, each contact's normal force is at most 1 (the
// Minkowski sum over contacts of conv(0, the contact's edge wrenches)).
enum class ForceNorm { l1, linf };

const NameTable<ForceNorm>& force_norm_names();
std::string to_string(ForceNorm norm);

struct ContactSettings {
  double mu = 0.1;                               // Coulomb friction, equal at every contact
  int cone_edges = 8;                            // edges of the polyhedral cone (3D only)
  ConeNorm cone_norm = ConeNorm::unit_normal;
  std::optional<double> lambda;                  // torque scale; empty = auto = 1 / rho
  std::optional<Eigen::Vector3d> torque_origin;  // empty = the object's centroid
  ForceNorm force_norm = ForceNorm::l1;          // read by the quality measures, not the wrenches
  bool allow_open = false;                       // an open surface (Model::closed() false) is taken
  // Task wrenches (task_factor.h), physical: force, then torque about the torque origin (3 or 6
  // components); and a weight (force) through the centroid, added after them. Read by the task
  // factor, which scales the torques by lambda as the contacts' are.
  std::vector<std::vector<double>> task;
  std::optional<Eigen::Vector3d> gravity;

  // Throws std::invalid_argument naming the bad value.
  void validate() const;
};

// A point on the object's surface with the inward unit normal (the direction a fixture pushes),
// and the element it lies on (-1 when not known, as for contacts read from a file).
struct Contact {
  Eigen::Vector3d point;
  Eigen::Vector3d normal;
  int element = -1;
};

// The candidate contact of every element: its centre and inward normal, in element order.
std::vector<Contact> element_contacts(const Model& model);
// The same for the elements `elements` alone (ids in range), in the order given.
std::vector<Contact> element_contacts(const Model& model, const std::vector<int>& elements);

// Reads "x,y,nx,ny" (2D) or "x,y,z,nx,ny,nz" (3D) per line; normals are normalised. `lines`, if
// given, receives each contact's file line.
std::vector<Contact> read_contacts(const std::string& path, int dimension, std::vector<long>* lines = nullptr);

// Given contacts must lie on the model: a contact farther from the surface than 1e-3 rho (rho the
// largest distance from the centroid to a vertex), or whose normal points out of the model (its
// dot product with the inward normal of every nearest element is negative), is not. Contacts
// exactly at an edge or a vertex take the best of the elements there. The first such contact,
// by index, with the problem, if there is one.
struct OffSurface {
  std::size_t index = 0;
  std::string problem;
};
std::optional<OffSurface> contact_off_surface(const Model& model, const std::vector<Contact>& contacts);

// Throws InputError(path, lines[i], problem) for the first contact off the surface.
void check_contacts_on_surface(const Model& model, const std::vector<Contact>& contacts, const std::string& path,
                               const std::vector<long>& lines);
// Writes contacts in the format read_contacts reads (a header line naming the columns, every
// digit, the host element as a comment), through a temporary file renamed at the end.
void write_contacts(const std::string& path, const std::vector<Contact>& contacts, int dimension);

// Where torques are taken and how they are scaled, resolved against a model.
struct TorqueFrame {
  Eigen::Vector3d origin;
  double rho = 0.0;     // largest distance from the origin to a vertex of the model
  double lambda = 0.0;  // the torque scale used
  bool lambda_auto = true;
  bool origin_at_centroid = true;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();  // the model's: where --gravity acts
};

TorqueFrame torque_frame(const Model& model, const ContactSettings& settings);

}  // namespace holdfast
