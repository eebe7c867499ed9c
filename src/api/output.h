// JSON and human-readable renderings of models, contact settings, qualities and results, shared
// by every front end (the JSON of qualities and results is the kernel's: holdfast/result_json.h).
#pragma once

#include <holdfast/contact.h>
#include <holdfast/model.h>
#include <holdfast/quality.h>
#include <holdfast/result.h>
#include <holdfast/result_json.h>

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace holdfast::api {

nlohmann::json point_json(const Eigen::Vector3d& point, int dimension);
nlohmann::json model_json(const Model& model, int refine);
// The memory a swap search on the model will take (search_memory.h): `bytes` in all and its parts,
// at the default cone edges and starts.
nlohmann::json search_memory_json(const Model& model);
// mu, cone_edges, cone_norm, force_norm, lambda (the value used), lambda_setting, rho, torque_origin, ...
// What results say of an open surface (--allow-open): its boundary, its normals ("as wound" or
// "flipped") and the default torque origin.
nlohmann::json open_surface_json(const Model& model);
nlohmann::json contact_json(const ContactSettings& settings, const TorqueFrame& frame, int dimension);

// Ten significant digits: what a person reads; --json carries every digit.
std::string human(double value);
// "label   text" with the text wrapped at word boundaries to 80 columns, continuation lines
// indented under it; ends with a newline.
std::string labelled_line(const std::string& label, const std::string& text, std::size_t indent = 15);
// "1 point", "2 points": a count with its noun in the right number.
std::string count_of(long long count, const std::string& singular, const std::string& plural = "");
// A hint when m contacts cannot be force closure in this dimension with this friction, else empty.
std::string closure_hint(int contacts, int dimension, double mu);
// Coordinates below 1e-12 of `scale` (or of the point's largest one) print as 0.
std::string human_point(const Eigen::Vector3d& point, int dimension, double scale = 0.0);
std::string join_ids(const std::vector<int>& ids);
std::string contact_summary(const ContactSettings& settings, const TorqueFrame& frame, int dimension);

}  // namespace holdfast::api
