#include "commands.h"
#include "result_text.h"

#include "batch_evaluate.h"
#include "check_command.h"
#include "interrupt.h"
#include "help_format.h"
#include "output.h"
#include "picture_output.h"

#include <holdfast/contact.h>
#include <holdfast/element_ids.h>
#include <holdfast/errors.h>
#include <holdfast/mesh_io.h>
#include <holdfast/model_io.h>
#include <holdfast/problem.h>
#include <holdfast/quality.h>
#include <holdfast/result_json.h>
#include <holdfast/text_parsing.h>
#include <holdfast/wrench.h>

#include <Eigen/Geometry>
#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <ostream>
#include <stdexcept>

namespace holdfast::cli {

api::ModelSource load_refined_model(const ModelOptions& options, const std::string& flag) {
  return api::load_model_source(options.path, options.refine, flag);
}

ContactSet read_contact_set(const EvaluateOptions& options) {
  if (options.elements.empty() == options.contacts.empty()) {
    throw std::invalid_argument("give exactly one of --elements ID,ID,... and --contacts FILE.csv");
  }
  ParamMap given = options.case_settings;
  const CaseSettings settings = CaseSettings::take(given, /*search=*/false);
  const api::ModelSource source = load_refined_model(options.model);
  if (!options.elements.empty()) return api::element_set(source, settings, parse_element_ids(options.elements, "--elements"));
  std::vector<long> lines;
  std::vector<Contact> contacts = read_contacts(options.contacts, source.model->dimension(), &lines);
  return api::pose_set(source, settings, std::move(contacts), options.contacts, std::move(lines));
}

void print_contact_set(std::ostream& out, const ContactSet& set) {
  out << fmt::format("model          {}\n", describe_model(set.model(), set.source.refine));
  if (set.by_elements) {
    out << fmt::format("elements       {}\n", join_ids(set.ids));
  } else {
    out << fmt::format("contacts       {} from {}\n", set.contacts.size(), set.contacts_file);
  }
  out << labelled_line("contacts are", contact_summary(set.contact, set.frame, set.model().dimension()));
  out << fmt::format("kernel         {}\n", to_string(set.settings.kernel));
  out << fmt::format("force norm     {}\n", to_string(set.contact.force_norm));
  print_task(out, set.contact, set.model().dimension());
  print_contacts(out, set.contacts, set.model().dimension());
}

int evaluate_command(const EvaluateOptions& options, std::ostream& out, std::ostream& err) {
  if (!options.sets.empty()) return evaluate_sets_command(options, out, err);
  // --verify's LPs may take many seconds: a signal stops them, and the quality is still written.
  std::optional<InterruptGuard> guard;
  if (options.verify) guard.emplace();
  const ContactSet set = read_contact_set(options);
  refuse_wrong_dimension(options.pictures, set.model());
  Directions directions;
  const Quality quality = Evaluator(set.table, set.settings.kernel)
                              .evaluate(set.all(), set.settings.quality, options.verify ? &directions : nullptr);
  if (!options.contacts_out.empty()) write_contacts_file(options.contacts_out, set.contacts, set.model().dimension(), err);
  Result evaluated;
  evaluated.contacts = set.contacts;
  evaluated.quality = quality;
  write_pictures(options.pictures, set.model(),
                 result_picture(options.model, evaluated, set.contact.mu, {}, "evaluated as given"), err);
  write_result_distance_map(options.pictures, options.model, set.model(),
                            set.contacts.empty() ? -1 : set.contacts.front().element,
                            to_string(Neighborhood::extended), to_string(DistanceKind::euclidean), err);
  std::optional<api::SetVerification> verified;
  if (options.verify) {
    verified = api::verify_whole_set(*set.table, claim_of(quality, directions), quality, InterruptGuard::flag());
  }
  const check::CheckResult* verification = verified ? &verified->result : nullptr;
  const check::TaskCheck* task_verification = verified && verified->task ? &*verified->task : nullptr;
  const bool verify_cancelled = verified && verified->cancelled;
  const bool agrees = !verify_cancelled && (!verification || verification->agrees) &&
                      (!task_verification || task_verification->agrees);
  const int interrupted_status = options.verify ? InterruptGuard::exit_status() : 0;
  const int status = interrupted_status != 0 ? interrupted_status : agrees ? 0 : 1;
  // After the result: its quality is whole; only the LPs' verdict is missing.
  const auto say_interrupted = [&] {
    if (interrupted_status == 0) return;
    out.flush();
    err << "holdfast: evaluate interrupted by " << InterruptGuard::signal_name()
        << ": the quality above is complete; the LP check of --verify had not finished, so it has no verdict\n";
  };

  if (options.model.json) {
    nlohmann::json json = api::evaluation_json(set, quality);
    if (verification) json["verify"] = check_json(*verification);
    if (task_verification) {  // as search --verify's: both checks in "agrees"
      json["verify"]["task_check"] = api::task_check_json(*task_verification);
      json["verify"]["agrees"] = agrees;
    }
    if (verify_cancelled) {  // as check --json's
      json["verify"]["cancelled"] = true;
      json["verify"]["agrees"] = false;
    }
    out << json_text(json, 2) << '\n';
    say_interrupted();
    return status;
  }
  print_contact_set(out, set);
  print_quality(out, quality, closure_hint(static_cast<int>(set.contacts.size()), set.model().dimension(), set.contact.mu));
  if (verification) print_check(out, *verification);
  if (task_verification) print_task_check(out, *task_verification, quality.task_wrench);
  say_interrupted();
  return status;
}

}  // namespace holdfast::cli
