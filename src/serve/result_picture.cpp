#include "serve/result_picture.h"

#include "serve/content_types.h"

#include <api/contact_set.h>
#include <report/pictures.h>

#include <fmt/format.h>

#include <filesystem>
#include <sstream>
#include <stdexcept>

namespace holdfast::serve {

PictureFile result_picture(const api::ModelSource& source, const std::vector<Contact>& contacts,
                           const api::Request& settings) {
  ParamMap given = settings;
  const CaseSettings case_settings = CaseSettings::take(given, /*search=*/false);
  if (!given.empty()) throw std::invalid_argument("--" + given.begin()->first + " does not apply to a picture");
  const api::ContactSet set = api::pose_set(source, case_settings, contacts, "");
  report::ResultPicture picture;
  // As the command line names the model: the file's name, and its refinement.
  const std::string name = std::filesystem::path(source.name).filename().string();
  picture.model_label =
      source.refine == 0 ? name : fmt::format("{} refined {} time{}", name, source.refine, source.refine == 1 ? "" : "s");
  picture.how = "evaluated as given";
  picture.contacts = contacts;
  picture.mu = set.contact.mu;
  picture.quality = Evaluator(set.table, case_settings.kernel).evaluate(set.all(), QualityParts::all);
  std::ostringstream out;
  if (source.model->dimension() == 2) {
    report::write_result_svg(*source.model, picture, out);
    return {"svg", kSvgType, out.str()};
  }
  report::write_result_ply(*source.model, picture, out);
  return {"ply", "application/octet-stream", out.str()};
}

}  // namespace holdfast::serve
