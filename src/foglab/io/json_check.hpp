// JSON output refuses non-finite numbers (SPEC.md: nothing prints NaN silently): a NaN or an infinity that reaches a
// result's JSON is a bug upstream, reported with its path ($.fit.scale_sd) instead of printed as null.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace foglab {

// Throws InternalError("non-finite number in JSON output at <where>...") for the first NaN or infinity in `j`.
void check_finite_json(const nlohmann::ordered_json& j, const std::string& where = "$");

}  // namespace foglab
