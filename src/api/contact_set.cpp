#include "api/contact_set.h"

#include "api/evaluation_fields.h"
#include "api/output.h"

#include <holdfast/result_json.h>

#include <holdfast/element_ids.h>
#include <holdfast/errors.h>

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
  set.contacts = element_contacts(set.model(), set.ids);
  build_table(set);
  return set;
}

ContactSet pose_set(const ModelSource& source, const CaseSettings& settings, std::vector<Contact> contacts,
                    const std::string& contacts_file, std::vector<long> lines) {
  ContactSet set = resolved(source, settings);
  set.by_elements = false;
  set.contacts_file = contacts_file;
  if (!contacts_file.empty() || !lines.empty()) {
    check_contacts_on_surface(set.model(), contacts, contacts_file.empty() ? "contacts" : contacts_file, lines);
  } else if (const auto off = contact_off_surface(set.model(), contacts)) {
    // Contacts given as an array (Python, JSON) are named by their index in it: "contacts[3]: ...".
    throw InputError("contacts[" + std::to_string(off->index) + "]: " + off->problem);
  }
  set.contacts = std::move(contacts);
  build_table(set);
  return set;
}

const char* version_text() { return HOLDFAST_VERSION; }

nlohmann::json contact_set_json(const ContactSet& set) {
  JsonFields out;
  write_contact_set(out, set);
  return out.take();
}

nlohmann::json evaluation_json(const ContactSet& set, const Quality& quality) {
  JsonFields out;
  write_evaluation(out, set, quality);
  return out.take();
}

}  // namespace holdfast::api
