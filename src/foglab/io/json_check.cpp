#include "foglab/io/json_check.hpp"

#include <cmath>

#include "foglab/core/error.hpp"

namespace foglab {

void check_finite_json(const nlohmann::ordered_json& j, const std::string& where) {
  if (j.is_number_float() && !std::isfinite(j.get<double>())) {
    throw InternalError("non-finite number in JSON output at " + where);
  }
  if (j.is_object()) {
    for (const auto& [k, v] : j.items()) check_finite_json(v, where + "." + k);
  } else if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i) check_finite_json(j[i], where + "[" + std::to_string(i) + "]");
  }
}

}  // namespace foglab
