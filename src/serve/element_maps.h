// Values over every element, for the page's colouring: the distance from one element along the
// element graph (what the sampling walk measures), the deterministic sampling order from one
// element, and each element's contribution to a set's Q1.
#pragma once

#include <api/requests.h>

#include <nlohmann/json.hpp>

#include <atomic>
#include <optional>
#include <string>
#include <vector>

namespace holdfast::serve {

// {"from", "neighborhood", "distance", "distances": [...]} (null where unreachable).
nlohmann::json distance_map(const Model& model, int from, const std::string& neighborhood,
                            const std::string& distance);

// {"start", "order": [ids in the farthest-point order], "rank": [position of each element]}; the
// start, when not given, is the element closest to the centroid (the paper's first start).
nlohmann::json sampling_order(const Model& model, std::optional<int> start, const std::string& neighborhood,
                              const std::string& distance);

// {"q1", "signed_q1", "contribution": [...]}: for an element outside the set, the signed Q1 gained
// by adding it (signed, so that sets short of force closure still say which element helps);
// for a member, the signed Q1 lost by removing it. One evaluation per member and per element the
// support bound cannot prove to add nothing (0 then), on every core; `cancel` stops it (then
// throws std::runtime_error).
nlohmann::json contribution_map(const api::ModelSource& source, const std::vector<int>& elements,
                                const api::Request& request, const std::atomic<bool>* cancel);

}  // namespace holdfast::serve
