#include "result_text.h"

#include "output.h"

#include <holdfast/text_parsing.h>

#include <fmt/core.h>

namespace holdfast::cli {

std::string describe_model(const Model& model, int refine) {
  return fmt::format("{} ({}D, {} {}{})", model.source(), model.dimension(), model.element_count(),
                     model.dimension() == 2 ? "segments" : "triangles",
                     refine > 0 ? ", refined " + count_of(refine, "time") : "");
}

void print_contacts(std::ostream& out, const std::vector<Contact>& contacts, int dimension) {
  if (contacts.empty()) return;
  auto coordinates = [dimension](const Eigen::Vector3d& raw) {
    const Eigen::Vector3d v = raw.array() + 0.0;  // -0 reads as 0
    return dimension == 2 ? fmt::format("({:.6g}, {:.6g})", v.x(), v.y())
                          : fmt::format("({:.6g}, {:.6g}, {:.6g})", v.x(), v.y(), v.z());
  };
  out << fmt::format("contacts       {:>7}  {:<36} {}\n", "element", "point", "inward normal");
  for (const auto& contact : contacts) {
    out << fmt::format("               {:>7}  {:<36} {}\n",
                       contact.element >= 0 ? std::to_string(contact.element) : std::string("-"),
                       coordinates(contact.point), coordinates(contact.normal));
  }
}

void print_quality(std::ostream& out, const Quality& quality, const std::string& hint) {
  out << fmt::format("force closure  {}\n", quality.force_closure ? "yes" : "no");
  if (!quality.force_closure && !hint.empty()) out << fmt::format("hint           {}\n", hint);
  out << fmt::format("Q1             {}\n", human(quality.q1));
  out << fmt::format("Q2             {}\n", quality.volume_computed ? human(quality.q2) : "not computed");
  out << fmt::format("Q3             {}\n", quality.volume_computed ? human(quality.q3) : "not computed");
  out << fmt::format("signed Q1      {}\n", human(quality.signed_q1));
  if (quality.task_factor) {
    out << fmt::format("task factor    {} (limited by task wrench {})\n", human(*quality.task_factor), quality.task_wrench);
  }
}

void print_task(std::ostream& out, const ContactSettings& settings, int dimension) {
  if (settings.task.empty() && !settings.gravity) return;
  std::string text;
  if (!settings.task.empty()) text = count_of(static_cast<long long>(settings.task.size()), "wrench", "wrenches") + " of --task";
  if (settings.gravity) {
    const Eigen::Vector3d& g = *settings.gravity;
    text += (text.empty() ? "" : ", then ") + std::string("the weight ") +
            (dimension == 2 ? fmt::format("({:.6g}, {:.6g})", g.x(), g.y())
                            : fmt::format("({:.6g}, {:.6g}, {:.6g})", g.x(), g.y(), g.z())) +
            " through the centroid";
  }
  out << fmt::format("task           {}\n", text);
}

}  // namespace holdfast::cli
