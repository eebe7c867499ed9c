// What `evaluate --json` prints, written once over an output (holdfast/result_fields.h): the
// JSON functions of contact_set.h and output.h write through JsonFields, the Python module
// through its dict writer, so that a Python result is the CLI's key for key without a JSON
// object made in between.
#pragma once

#include "api/contact_set.h"
#include "api/output.h"

#include <holdfast/result_fields.h>

#include <string>

namespace holdfast::api {

// The library's version, as results print it.
const char* version_text();

// boundary_edges, normals ("as wound" or "flipped"), torque_origin_default.
template <class Out>
void write_open_surface(Out& out, const Model& model) {
  out.integer(ResultKey::boundary_edges, model.boundary_edges());
  out.text(ResultKey::normals, model.reversed() ? "flipped" : "as wound");
  out.text(ResultKey::torque_origin_default, "area centroid");
}

// mu, cone_edges, edges_per_contact, cone_norm, force_norm, lambda (the value used),
// lambda_setting, rho, torque_origin, torque_origin_setting.
template <class Out>
void write_contact_settings(Out& out, const ContactSettings& settings, const TorqueFrame& frame, int dimension) {
  out.number(ResultKey::mu, settings.mu);
  out.integer(ResultKey::cone_edges, dimension == 2 ? 2 : settings.cone_edges);  // a 2D cone has its two edges
  out.integer(ResultKey::edges_per_contact, settings.mu == 0.0 ? 1 : dimension == 2 ? 2 : settings.cone_edges);
  out.text(ResultKey::cone_norm, to_string(settings.cone_norm));
  out.text(ResultKey::force_norm, to_string(settings.force_norm));
  out.number(ResultKey::lambda, frame.lambda);
  out.text(ResultKey::lambda_setting, frame.lambda_auto ? "auto" : "explicit");
  out.number(ResultKey::rho, frame.rho);
  out.point(ResultKey::torque_origin, frame.origin, dimension);
  out.text(ResultKey::torque_origin_setting, frame.origin_at_centroid ? "centroid" : "explicit");
}

// task and gravity as their flags take them ("none" when not given): the task a task factor is of.
template <class Out>
void write_task_settings(Out& out, const CaseSettings& settings) {
  out.text(ResultKey::task, settings.printed("task"));
  out.text(ResultKey::gravity, settings.printed("gravity"));
}

// model, refine, dimension, element_count, elements, contacts, contacts_file, contact_count,
// wrenches, kernel, the contact settings and, for an open surface, open_surface.
template <class Out>
void write_contact_set(Out& out, const ContactSet& set) {
  const Model& model = set.model();
  out.text(ResultKey::model, set.source.name);
  out.integer(ResultKey::refine, set.source.refine);
  out.integer(ResultKey::dimension, model.dimension());
  out.integer(ResultKey::element_count, model.element_count());
  if (set.by_elements) {
    out.integers(ResultKey::elements, set.ids);
  } else {
    out.null(ResultKey::elements);
  }
  write_contacts(out, ResultKey::contacts, set.contacts, model.dimension());
  if (set.contacts_file.empty()) {
    out.null(ResultKey::contacts_file);
  } else {
    out.text(ResultKey::contacts_file, set.contacts_file);
  }
  out.integer(ResultKey::contact_count, static_cast<long long>(set.contacts.size()));
  out.integer(ResultKey::wrenches, static_cast<long long>(set.table->wrenches().cols()));
  out.text(ResultKey::kernel, to_string(set.settings.kernel));
  write_contact_settings(out, set.contact, set.frame, model.dimension());
  write_task_settings(out, set.settings);
  if (!model.closed()) out.object(ResultKey::open_surface, [&](auto& inner) { write_open_surface(inner, model); });
}

// `evaluate --json` of the set and its quality (without `verify`).
template <class Out>
void write_evaluation(Out& out, const ContactSet& set, const Quality& quality) {
  write_quality(out, quality);
  out.text(ResultKey::command, "evaluate");
  write_contact_set(out, set);
  if (!quality.force_closure) {
    const std::string hint = closure_hint(static_cast<int>(set.contacts.size()), set.model().dimension(), set.contact.mu);
    if (!hint.empty()) out.text(ResultKey::hint, hint);
  }
  out.text(ResultKey::version, version_text());
}

}  // namespace holdfast::api
