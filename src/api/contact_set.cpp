#include "api/contact_set.h"

#include "api/output.h"

#include <holdfast/result_json.h>

#include <holdfast/element_ids.h>

namespace holdfast::api {
namespace {

ContactSet resolved(const ModelSource& source, const CaseSettings& settings) {
  ContactSet set;
  set.source = source;
  set.source.model = settings.surface(source.model);
  set.settings = settings;
  set.contact = settings.contact(set.model());
  set.frame = torque_frame(set.model(), set.contact);
  return set;
}

void build_table(ContactSet& set) {
  set.table = std::make_shared<const WrenchTable>(set.contacts, set.model().dimension(), set.contact, set.frame);
}

}  // namespace

std::vector<int> ContactSet::all() const {
  std::vector<int> indices(contacts.size());
  for (std::size_t i = 0; i < indices.size(); ++i) indices[i] = static_cast<int>(i);
  return indices;
}

ContactSet element_set(const ModelSource& source, const CaseSettings& settings, std::vector<int> ids) {
  ContactSet set = resolved(source, settings);
  check_element_ids(ids, set.model(), source.refine, "--elements");
  set.ids = std::move(ids);
  for (int id : set.ids) set.contacts.push_back({set.model().centre(id), set.model().inward_normal(id), id});
  build_table(set);
  return set;
}

ContactSet pose_set(const ModelSource& source, const CaseSettings& settings, std::vector<Contact> contacts,
                    const std::string& contacts_file, std::vector<long> lines) {
  ContactSet set = resolved(source, settings);
  set.by_elements = false;
  set.contacts_file = contacts_file;
  if (lines.empty()) {
    for (std::size_t i = 0; i < contacts.size(); ++i) lines.push_back(static_cast<long>(i + 1));
  }
  check_contacts_on_surface(set.model(), contacts, contacts_file.empty() ? "contacts" : contacts_file, lines);
  set.contacts = std::move(contacts);
  build_table(set);
  return set;
}

nlohmann::json contact_set_json(const ContactSet& set) {
  const Model& model = set.model();
  nlohmann::json json;
  json["model"] = set.source.name;
  json["refine"] = set.source.refine;
  json["dimension"] = model.dimension();
  json["element_count"] = model.element_count();
  json["elements"] = set.by_elements ? nlohmann::json(set.ids) : nlohmann::json();
  json["contacts"] = contacts_json(set.contacts, model.dimension());
  json["contacts_file"] = set.contacts_file.empty() ? nlohmann::json() : nlohmann::json(set.contacts_file);
  json["contact_count"] = set.contacts.size();
  json["wrenches"] = set.table->wrenches().cols();
  json["kernel"] = to_string(set.settings.kernel);
  json.update(contact_json(set.contact, set.frame, model.dimension()));
  if (!model.closed()) json["open_surface"] = open_surface_json(model);
  return json;
}

nlohmann::json evaluation_json(const ContactSet& set, const Quality& quality) {
  nlohmann::json json = quality_json(quality);
  json["command"] = "evaluate";
  json.update(contact_set_json(set));
  const std::string hint = closure_hint(static_cast<int>(set.contacts.size()), set.model().dimension(), set.contact.mu);
  if (!quality.force_closure && !hint.empty()) json["hint"] = hint;
  json["version"] = HOLDFAST_VERSION;
  return json;
}

}  // namespace holdfast::api
