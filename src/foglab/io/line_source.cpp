#include "foglab/io/line_source.hpp"

#include <cstring>

#include "foglab/core/error.hpp"

namespace foglab {

namespace {
// The read size and the first buffer: 64 KiB (a small file costs no 1 MiB allocation); longer lines grow the buffer.
constexpr std::size_t kChunk = std::size_t{1} << 16;
}

LineSource::LineSource(const std::string& path, std::string_view what)
    : path_(path), file_(open_regular_file(path, what).file), buffer_(kChunk) {}

// Moves the unread tail to the front and appends the next chunk; grows the buffer for lines longer than it.
bool LineSource::refill() {
  if (eof_) return false;
  const std::size_t tail = end_ - begin_;
  if (begin_ > 0) std::memmove(buffer_.data(), buffer_.data() + begin_, tail);
  begin_ = 0;
  end_ = tail;
  if (buffer_.size() - end_ < kChunk / 2) buffer_.resize(buffer_.size() * 2);
  const std::size_t got = std::fread(buffer_.data() + end_, 1, buffer_.size() - end_, file_.get());
  if (got == 0) {
    if (std::ferror(file_.get())) throw InputError(located_message(path_, line_, "", "read error"));
    eof_ = true;
    return false;
  }
  end_ += got;
  return true;
}

void LineSource::throw_line_too_long() const {
  throw InputError(located_message(path_, line_ + 1, "", "line longer than " + byte_size_text(kMaxLineBytes) +
                                                             ", the limit for one row (is this a text log?)"));
}

bool LineSource::next(std::string_view& line) {
  if (replay_) {  // the buffer has not moved since last_ was handed out
    replay_ = false;
    line = last_;
    return true;
  }
  std::size_t scanned = begin_;
  for (;;) {
    const char* start = buffer_.data() + scanned;
    const void* nl = std::memchr(start, '\n', end_ - scanned);
    if (nl) {
      const auto pos = static_cast<std::size_t>(static_cast<const char*>(nl) - buffer_.data());
      std::size_t len = pos - begin_;
      if (len > kMaxLineBytes) throw_line_too_long();
      if (len > 0 && buffer_[begin_ + len - 1] == '\r') --len;
      line = std::string_view(buffer_.data() + begin_, len);
      begin_ = pos + 1;
      ++line_;
      unterminated_ = false;
      last_ = line;
      return true;
    }
    const std::size_t offset = end_ - begin_;
    if (offset > kMaxLineBytes) throw_line_too_long();  // before the buffer grows further
    if (!refill()) {
      if (end_ == begin_) return false;
      std::size_t len = end_ - begin_;
      if (len > kMaxLineBytes) throw_line_too_long();
      if (buffer_[begin_ + len - 1] == '\r') --len;
      line = std::string_view(buffer_.data() + begin_, len);
      begin_ = end_;
      ++line_;
      unterminated_ = true;
      last_ = line;
      return true;
    }
    scanned = begin_ + offset;
  }
}

}  // namespace foglab
