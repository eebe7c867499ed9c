// The set that evaluate and check take: contacts at element centres (ids) or anywhere on the
// surface (poses), with their model, contact settings and wrenches.
#pragma once

#include "api/requests.h"

#include <memory>
#include <string>
#include <vector>

namespace holdfast::api {

struct ContactSet {
  ModelSource source;
  CaseSettings settings;
  ContactSettings contact;
  TorqueFrame frame;
  std::vector<Contact> contacts;
  bool by_elements = true;    // ids given (contacts at their centres), or poses
  std::vector<int> ids;       // the ids, in the order given; empty for poses
  std::string contacts_file;  // where the poses came from; empty when from arrays
  std::shared_ptr<const WrenchTable> table;  // one contact per entry, in the order given

  const Model& model() const { return *source.model; }
  std::vector<int> all() const;  // 0 .. contacts.size() - 1, the whole set in the table
};

// Ids checked against the model as `--elements` is ("--elements: element 9 is out of range ...").
ContactSet element_set(const ModelSource& source, const CaseSettings& settings, std::vector<int> ids);
// Poses checked to lie on the model's surface, facing into it; messages name `contacts_file`
// and the line of each contact in `lines` (or "contact N" when there is no file).
ContactSet pose_set(const ModelSource& source, const CaseSettings& settings, std::vector<Contact> contacts,
                    const std::string& contacts_file, std::vector<long> lines = {});

// model, refine, dimension, element_count, elements, contacts, contacts_file, contact_count,
// wrenches, kernel and the contact settings: what evaluate and check print about the set.
nlohmann::json contact_set_json(const ContactSet& set);

// What `evaluate --json` prints for the set and its quality (without `verify`).
nlohmann::json evaluation_json(const ContactSet& set, const Quality& quality);

// An evaluation before it is written out (evaluation_json, or write_evaluation of
// evaluation_fields.h straight into another output): what api::evaluate and
// api::evaluate_contacts compute, with their checks. Defined in requests.cpp beside them.
struct Evaluation {
  ContactSet set;
  Quality quality;
};
Evaluation evaluation_of_elements(const ModelSource& source, const std::vector<int>& elements, const Request& request);
Evaluation evaluation_of_contacts(const ModelSource& source, const std::vector<Contact>& contacts,
                                  const Request& request, const std::string& contacts_file = "");

}  // namespace holdfast::api
