// Reading input files under a size limit and writing output files whole or not at all: the one home of
// file I/O for every reader (model, layout, controller) and every writer (synth -o, export, construction).
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

namespace mrsc {

// The default of --max-input-bytes: no model or layout file of ours comes near it.
inline constexpr std::uint64_t kDefaultMaxInputBytes = 64ull << 20;

// "64 MiB", "1000 bytes": a byte count for messages.
std::string byte_text(std::uint64_t bytes);

// The whole file, read incrementally so that a device or a pipe that never ends (/dev/zero) stops
// once it passes max_bytes. Throws InputError naming the file: a directory, cannot be opened or
// read, larger than max_bytes (the message names --max-input-bytes).
std::string read_input_file(const std::string& path, std::uint64_t max_bytes = kDefaultMaxInputBytes);

// An output file that is either written whole or not at all: the text goes to a temporary file in the
// target's directory, renamed over the target by commit(). A target that exists and is not a regular
// file (/dev/null, /dev/full, a FIFO) cannot be renamed onto and is written directly, errors checked.
// Without commit() (an exception, a stop) the temporary file is removed and the target is untouched.
class OutputFile {
public:
  // Throws InputError when the file cannot be created (no such directory, no permission).
  explicit OutputFile(std::string path);
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  std::FILE* stream() { return file_; }  // for fprintf; errors are caught by commit()
  void write(std::string_view text);
  // Flushes, closes and checks every error, then renames. Throws ResourceError when the data could
  // not be written (disk full, I/O error). Returns the number of bytes written.
  std::uint64_t commit();

  const std::string& path() const { return path_; }

private:
  void discard() noexcept;

  std::string path_;    // as given, for messages
  std::string target_;  // what the temporary file is renamed to (path_ through symbolic links)
  std::string temp_;    // empty when written directly
  std::FILE* file_ = nullptr;
  bool committed_ = false;
};

// Removes the temporary files of every OutputFile not committed yet: for an exit that cannot unwind
// (cli/Supervisor.hpp's hard stop).
void remove_pending_outputs() noexcept;

}  // namespace mrsc
