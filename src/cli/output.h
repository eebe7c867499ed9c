// The renderings the command line shares with the other front ends (api/output.h).
#pragma once

#include <api/output.h>

namespace holdfast::cli {

using api::closure_hint;
using api::contact_json;
using api::contact_summary;
using api::count_of;
using api::human;
using api::human_point;
using api::join_ids;
using api::labelled_line;
using api::model_json;
using api::point_json;

}  // namespace holdfast::cli
