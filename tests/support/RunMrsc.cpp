// The built binary is run through std::system with its outputs redirected to temporary files, so
// that a test sees exactly what a user's terminal would and a crash shows as code -1.
#include "support/RunMrsc.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace mrsc::test {
namespace {

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

std::string quote(const std::string& text) {
  std::string s = "'";
  for (char c : text) {
    if (c == '\'') s += "'\\''";
    else s += c;
  }
  s += "'";
  return s;
}

std::string example(const std::string& relative) {
  std::string path = MRSC_SOURCE_DIR;
  path += "/examples/";
  path += relative;
  return quote(path);
}

CliRun run_mrsc(const std::string& args) {
  static std::atomic<int> counter{0};
  const auto dir = std::filesystem::temp_directory_path() / ("mrsc-test-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const int k = counter++;
  const auto out = dir / ("out" + std::to_string(k));
  const auto err = dir / ("err" + std::to_string(k));
  std::string command = quote(MRSC_BINARY);
  command += " " + args + " </dev/null >" + quote(out.string()) + " 2>" + quote(err.string());
  const int status = std::system(command.c_str());
  CliRun r;
  r.code = (status != -1 && WIFEXITED(status)) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  std::filesystem::remove(out);
  std::filesystem::remove(err);
  return r;
}

}  // namespace mrsc::test
