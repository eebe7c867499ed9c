// The keys of an evaluation's result (what `evaluate --json` prints), declared once, and its
// writers as templates over an output: JsonFields makes the nlohmann::json the command line
// prints, the Python module's writer makes the dict straight away (src/python/result_python.h),
// so that the keys and the values' shapes are written once for both.
//
// An output `Out` has number, integer, boolean, text, null, point (2 or 3 numbers), integers (a
// list), object (a nested object filled by a callable) and objects (a list of them); writing a
// key again replaces its value, as in JSON.
#pragma once

#include "holdfast/contact.h"
#include "holdfast/quality.h"

#include <nlohmann/json.hpp>

#include <Eigen/Core>

#include <cstddef>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace holdfast {

#define HOLDFAST_RESULT_KEYS(X)                                                                       \
  X(q1) X(q2) X(q3) X(signed_q1) X(force_closure) X(element) X(point) X(normal) X(command) X(model)     \
  X(refine) X(dimension) X(element_count) X(elements) X(contacts) X(contacts_file) X(contact_count)    \
  X(wrenches) X(kernel) X(mu) X(cone_edges) X(edges_per_contact) X(cone_norm) X(force_norm) X(lambda) \
  X(lambda_setting) X(rho) X(torque_origin) X(torque_origin_setting) X(open_surface) X(boundary_edges) \
  X(normals) X(torque_origin_default) X(hint) X(version) X(task_factor) X(task_wrench) X(task) X(gravity)

enum class ResultKey : int {
#define HOLDFAST_RESULT_KEY_ENUM(name) name,
  HOLDFAST_RESULT_KEYS(HOLDFAST_RESULT_KEY_ENUM)
#undef HOLDFAST_RESULT_KEY_ENUM
};

inline constexpr const char* kResultKeyNames[] = {
#define HOLDFAST_RESULT_KEY_NAME(name) #name,
    HOLDFAST_RESULT_KEYS(HOLDFAST_RESULT_KEY_NAME)
#undef HOLDFAST_RESULT_KEY_NAME
};
inline constexpr int kResultKeyCount = static_cast<int>(sizeof kResultKeyNames / sizeof kResultKeyNames[0]);

inline const char* key_name(ResultKey key) { return kResultKeyNames[static_cast<int>(key)]; }

// The output that makes nlohmann::json.
class JsonFields {
 public:
  void number(ResultKey key, double value) { json_[key_name(key)] = value; }
  void integer(ResultKey key, long long value) { json_[key_name(key)] = value; }
  void boolean(ResultKey key, bool value) { json_[key_name(key)] = value; }
  void text(ResultKey key, std::string_view value) { json_[key_name(key)] = std::string(value); }
  void null(ResultKey key) { json_[key_name(key)] = nullptr; }
  void point(ResultKey key, const Eigen::Vector3d& point, int dimension) {
    nlohmann::json json = nlohmann::json::array({point.x(), point.y()});
    if (dimension == 3) json.push_back(point.z());
    json_[key_name(key)] = std::move(json);
  }
  void integers(ResultKey key, const std::vector<int>& values) { json_[key_name(key)] = values; }
  template <class Fill>
  void object(ResultKey key, Fill&& fill) {
    JsonFields inner;
    fill(inner);
    json_[key_name(key)] = inner.take();
  }
  // count objects, the i-th filled by each(i, out).
  template <class Each>
  void objects(ResultKey key, std::size_t count, Each&& each) {
    nlohmann::json list = nlohmann::json::array();
    for (std::size_t i = 0; i < count; ++i) {
      JsonFields inner;
      each(i, inner);
      list.push_back(inner.take());
    }
    json_[key_name(key)] = std::move(list);
  }
  nlohmann::json take() { return std::move(json_); }

 private:
  nlohmann::json json_ = nlohmann::json::object();
};

// q1, q2, q3, signed_q1, force_closure; q2 and q3 null when not computed (--quality q1);
// task_factor and task_wrench with a task.
template <class Out>
void write_quality(Out& out, const Quality& quality) {
  out.number(ResultKey::q1, quality.q1);
  if (quality.volume_computed) {
    out.number(ResultKey::q2, quality.q2);
    out.number(ResultKey::q3, quality.q3);
  } else {
    out.null(ResultKey::q2);
    out.null(ResultKey::q3);
  }
  out.number(ResultKey::signed_q1, quality.signed_q1);
  out.boolean(ResultKey::force_closure, quality.force_closure);
  // Absent without a task, so that results and run logs without one stay as they were.
  if (quality.task_factor) {
    out.number(ResultKey::task_factor, *quality.task_factor);
    out.integer(ResultKey::task_wrench, quality.task_wrench);
  }
}

// {element, point, normal}: a contact in model coordinates, the normal inward; element null for
// a contact given as a pose.
template <class Out>
void write_contact_pose(Out& out, const Contact& contact, int dimension) {
  if (contact.element >= 0) {
    out.integer(ResultKey::element, contact.element);
  } else {
    out.null(ResultKey::element);
  }
  out.point(ResultKey::point, contact.point, dimension);
  out.point(ResultKey::normal, contact.normal, dimension);
}

template <class Out>
void write_contacts(Out& out, ResultKey key, const std::vector<Contact>& contacts, int dimension) {
  out.objects(key, contacts.size(),
              [&](std::size_t i, auto& inner) { write_contact_pose(inner, contacts[i], dimension); });
}

}  // namespace holdfast
