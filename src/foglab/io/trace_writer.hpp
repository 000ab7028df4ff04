// Streaming writers of output traces (SPEC.md "Output trace columns"), chosen by the file extension:
//   .csv  a header row with the column names, then one row per sample (%.17g: doubles round-trip exactly)
//   .npy  NumPy format 1.0, a structured array with one field per column ('<f8', or '<i8' for integer columns);
//         the header's shape is patched when the trace is closed
// Rows are streamed, so memory does not grow with the run. Both write atomically (AtomicFile): close() commits.
#pragma once

#include <memory>
#include <span>
#include <string>
#include <vector>

namespace foglab {

struct TraceColumn {
  std::string name;
  bool integer = false;  // stored as int64 in .npy, printed without a fraction in .csv
};

class TraceWriter {
 public:
  virtual ~TraceWriter() = default;
  // One value per column, in column order (integer columns carry integral doubles).
  virtual void write_row(std::span<const double> values) = 0;
  virtual void close() = 0;
};

// Throws InputError for an unsupported extension or an unwritable path.
std::unique_ptr<TraceWriter> make_trace_writer(const std::string& path, std::vector<TraceColumn> columns);

// "" when make_trace_writer takes `path`'s extension, else why not ("unsupported extension '.txt' (use .csv or
// .npy)"), for checking a file name before a run.
std::string trace_extension_problem(const std::string& path);

}  // namespace foglab
