// Input under a size limit and whole-or-nothing output (model/Files.hpp), on POSIX calls so that every
// error has its errno: mkstemp in the target's directory, fchmod, rename.
#include "mrsc/model/Files.hpp"

#include "mrsc/model/Errors.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <set>
#include <vector>

namespace mrsc {
namespace {

std::mutex g_pending_mutex;
std::set<std::string>& pending() {
  static std::set<std::string> files;
  return files;
}

std::string why(int err) { return std::strerror(err); }

SourceLoc at(const std::string& path) { return SourceLoc{path, 0, 0}; }

}  // namespace

std::string byte_text(std::uint64_t bytes) {
  if (bytes >= (1ull << 20) && bytes % (1ull << 20) == 0) return std::to_string(bytes >> 20) + " MiB";
  if (bytes >= (1ull << 10) && bytes % (1ull << 10) == 0) return std::to_string(bytes >> 10) + " KiB";
  return std::to_string(bytes) + (bytes == 1 ? " byte" : " bytes");
}

std::string read_input_file(const std::string& path, std::uint64_t max_bytes) {
  auto too_big = [&] {
    return InputError(at(path), "the file is larger than the input limit of " + byte_text(max_bytes) +
                                    " (--max-input-bytes raises it)");
  };
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) {
    if (S_ISDIR(st.st_mode)) throw InputError(at(path), "is a directory, not a file");
    // A regular file says its size: refuse it before reading any of it.
    if (S_ISREG(st.st_mode) && static_cast<std::uint64_t>(st.st_size) > max_bytes) throw too_big();
  }
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) throw InputError(at(path), "cannot open the file: " + why(errno));
  std::string text;
  std::vector<char> buf(1 << 16);
  while (true) {
    const std::size_t n = std::fread(buf.data(), 1, buf.size(), f);
    text.append(buf.data(), n);
    if (text.size() > max_bytes) {
      std::fclose(f);
      throw too_big();
    }
    if (n < buf.size()) break;
  }
  const bool failed = std::ferror(f) != 0;
  const int err = errno;
  std::fclose(f);
  if (failed) throw InputError(at(path), "cannot read the file: " + why(err));
  return text;
}

OutputFile::OutputFile(std::string path) : path_(std::move(path)) {
  if (path_.empty()) throw InputError("an output file name is empty");
  struct stat st {};
  const bool exists = ::stat(path_.c_str(), &st) == 0;
  if (exists && S_ISDIR(st.st_mode)) throw InputError(at(path_), "is a directory; expected a file to write");
  if (exists && !S_ISREG(st.st_mode)) {
    // A device or a FIFO: nothing to rename onto, and nothing half-written can stay behind in it.
    file_ = std::fopen(path_.c_str(), "w");
    if (!file_) throw InputError(at(path_), "cannot write this file: " + why(errno));
    return;
  }
  // Through a symbolic link, the temporary file goes next to the file the link names, so the rename
  // replaces that file and keeps the link.
  std::filesystem::path target = path_;
  std::error_code ec;
  if (exists) {
    auto real = std::filesystem::canonical(target, ec);
    if (!ec) target = real;
  }
  std::filesystem::path dir = target.parent_path();
  if (dir.empty()) dir = ".";
  std::string templ = (dir / ("." + target.filename().string() + ".tmp-XXXXXX")).string();
  std::vector<char> name(templ.begin(), templ.end());
  name.push_back('\0');
  const int fd = ::mkstemp(name.data());
  if (fd < 0) throw InputError(at(path_), "cannot create a file in " + dir.string() + ": " + why(errno));
  temp_ = name.data();
  {
    std::lock_guard lock(g_pending_mutex);
    pending().insert(temp_);
  }
  // mkstemp makes the file private (0600); give it what a plain create would (or the old file's mode).
  mode_t mode = 0;
  if (exists) {
    mode = st.st_mode & 07777;
  } else {
    const mode_t mask = ::umask(0);
    ::umask(mask);
    mode = 0666 & ~mask;
  }
  ::fchmod(fd, mode);
  file_ = ::fdopen(fd, "w");
  if (!file_) {
    const int err = errno;
    ::close(fd);
    discard();
    throw ResourceError("cannot write " + path_ + ": " + why(err));
  }
  target_ = target.string();
}

OutputFile::~OutputFile() {
  if (!committed_) discard();
}

void OutputFile::discard() noexcept {
  if (file_) std::fclose(file_);
  file_ = nullptr;
  if (!temp_.empty()) {
    ::unlink(temp_.c_str());
    std::lock_guard lock(g_pending_mutex);
    pending().erase(temp_);
  }
}

void OutputFile::write(std::string_view text) {
  if (file_ && !text.empty()) std::fwrite(text.data(), 1, text.size(), file_);
}

std::uint64_t OutputFile::commit() {
  if (committed_ || !file_) throw std::logic_error("OutputFile::commit called twice");
  const long written = std::ftell(file_);
  errno = 0;
  bool bad = std::fflush(file_) != 0 || std::ferror(file_) != 0;
  int err = errno;
  if (std::fclose(file_) != 0 && !bad) {
    bad = true;
    err = errno;
  }
  file_ = nullptr;
  if (bad) {
    discard();
    throw ResourceError("cannot write " + path_ + ": " + why(err ? err : EIO) +
                        (temp_.empty() ? "" : "; the file was left as it was"));
  }
  if (!temp_.empty()) {
    if (::rename(temp_.c_str(), target_.c_str()) != 0) {
      err = errno;
      discard();
      throw ResourceError("cannot write " + path_ + ": " + why(err));
    }
    std::lock_guard lock(g_pending_mutex);
    pending().erase(temp_);
  }
  committed_ = true;
  return written < 0 ? 0 : static_cast<std::uint64_t>(written);
}

void remove_pending_outputs() noexcept {
  std::lock_guard lock(g_pending_mutex);
  for (const auto& f : pending()) ::unlink(f.c_str());
  pending().clear();
}

}  // namespace mrsc
