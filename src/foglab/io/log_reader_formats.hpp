// The concrete readers behind open_log() (io/log_reader.hpp), one per format, each in the file named for it.
#pragma once

#include <memory>
#include <string>

#include "foglab/io/log_reader.hpp"

namespace foglab {

std::unique_ptr<LogReader> open_delimited_log(const std::string& path);
std::unique_ptr<LogReader> open_json_lines_log(const std::string& path);
// The header is checked against the file's actual size before anything is allocated for the shape it states.
std::unique_ptr<LogReader> open_npy_log(const std::string& path);

}  // namespace foglab

namespace foglab {

// `text` as a finite double (std::from_chars, an optional leading '+', surrounding blanks allowed); otherwise
// InputError "path:line: column: ...".
double parse_log_number(std::string_view text, const std::string& path, long line, const std::string& column);

}  // namespace foglab
