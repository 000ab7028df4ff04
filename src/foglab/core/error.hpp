// The three tiers of errors (STYLE.md point 9).
//  - InputError: the user's input is wrong (config file, command line, log file). It carries a message that already
//    names the file, line, key or argument; the CLI prints it as one line and exits with status 2. The message is
//    made printable() at construction (core/safe_text.hpp: control bytes escaped, at most kMessageBytes), so no
//    message built from user text can write escape sequences to a terminal or run to megabytes.
//  - InternalError: a broken invariant; the CLI exits with status 1.
//  - FOGLAB_DEBUG_ASSERT: for hot loops only, compiled out in Release.
#pragma once

#include <cassert>
#include <stdexcept>
#include <string>

namespace foglab {

class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message);
};

class InternalError : public std::logic_error {
 public:
  explicit InternalError(const std::string& message) : std::logic_error(message) {}
};

// "file:line: key: message", leaving out the parts that are empty or zero.
std::string located_message(const std::string& file, long line, const std::string& key, const std::string& message);

// Always-on invariant check: throws InternalError naming the condition.
#define FOGLAB_CHECK(cond, msg)                                                                    \
  do {                                                                                              \
    if (!(cond)) throw ::foglab::InternalError(std::string("check failed: " #cond ": ") + (msg)); \
  } while (0)

#define FOGLAB_DEBUG_ASSERT(cond) assert(cond)

}  // namespace foglab
