// --svg, --ply and --distance-map: what the commands draw with holdfast::report, and where.
#pragma once

#include "commands.h"

#include <holdfast/model.h>
#include <holdfast/result.h>
#include <report/pictures.h>

#include <nlohmann/json_fwd.hpp>

#include <string>

namespace holdfast::cli {

// "lshape.xy refined 2 times": the file's name, as a picture's title names the model.
std::string model_label(const ModelOptions& options);

// Throws std::invalid_argument when --svg is given for a 3D model or --ply for a 2D one; called
// before any work, so that a refused picture costs nothing.
void refuse_wrong_dimension(const PictureOptions& pictures, const Model& model);

// search/evaluate --distance-map: the map from `pictures.from`, or from `default_from` when it is
// not given (a search's start element, an evaluated set's first element; -1 when there is none,
// which asks for --from). The search's neighbourhood and distance, as their names.
void write_result_distance_map(const PictureOptions& pictures, const ModelOptions& model_options, const Model& model,
                               int default_from, const std::string& neighborhood, const std::string& distance);

// Writes the pictures asked for, each through a temporary file renamed at the end.
void write_pictures(const PictureOptions& pictures, const Model& model, const report::ResultPicture& picture);

// The picture of a search's result: its contacts, its candidates and the elements it visited.
report::ResultPicture result_picture(const ModelOptions& model, const Result& result, double mu,
                                     const std::vector<int>& candidates, const std::string& how);

// info --distance-map: checks the options (before anything is computed when `model` is null),
// then draws the map. Returns what info --json reports of it.
void check_distance_map_options(const InfoOptions& options, const Model* model);
nlohmann::json write_distance_map(const InfoOptions& options, const Model& model);

}  // namespace holdfast::cli
