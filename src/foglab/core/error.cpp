#include "foglab/core/error.hpp"

#include "foglab/core/safe_text.hpp"

namespace foglab {

InputError::InputError(const std::string& message) : std::runtime_error(printable(message, kMessageBytes)) {}

std::string located_message(const std::string& file, long line, const std::string& key, const std::string& message) {
  std::string out;
  out.reserve(file.size() + key.size() + message.size() + 24);
  if (!file.empty()) {
    out.append(file);
    if (line > 0) out.append(":").append(std::to_string(line));
    out.append(": ");
  }
  if (!key.empty()) out.append(key).append(": ");
  out.append(message);
  return out;
}

}  // namespace foglab
