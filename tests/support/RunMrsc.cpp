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

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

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

namespace {

// Runs a shell script in which MRSC is the quoted binary and OUT, ERR the capture files.
CliRun run_script(const std::string& script) {
  static std::atomic<int> counter{0};
  const auto dir = std::filesystem::temp_directory_path() / ("mrsc-test-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const int k = counter++;
  const auto out = dir / ("out" + std::to_string(k));
  const auto err = dir / ("err" + std::to_string(k));
  std::string body = script;
  auto replace_all = [&](const std::string& from, const std::string& to) {
    for (std::size_t at = body.find(from); at != std::string::npos; at = body.find(from, at + to.size())) body.replace(at, from.size(), to);
  };
  replace_all("MRSC", quote(MRSC_BINARY));
  replace_all("OUT", quote(out.string()));
  replace_all("ERR", quote(err.string()));
  const std::string command = "sh -c " + quote(body);
  const int status = std::system(command.c_str());
  CliRun r;
  r.code = (status != -1 && WIFEXITED(status)) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  std::filesystem::remove(out);
  std::filesystem::remove(err);
  return r;
}

}  // namespace

CliRun run_mrsc(const std::string& args) { return run_script("MRSC " + args + " </dev/null >OUT 2>ERR"); }

CliRun run_mrsc_with(const std::string& env, const std::string& args) {
  return run_script(env + " MRSC " + args + " </dev/null >OUT 2>ERR");
}

CliRun run_mrsc_interrupted(const std::string& args, double seconds, int signals) {
  const std::string wait = "sleep " + std::to_string(seconds) + "; kill -INT $p; ";
  return run_script("MRSC " + args + " </dev/null >OUT 2>ERR & p=$!; " + wait + (signals > 1 ? wait : "") + "wait $p");
}

CliRun run_mrsc_interrupted_burst(const std::string& args, double seconds, int count) {
  std::string kills;
  for (int i = 0; i < count; ++i) kills += "kill -INT $p; ";
  return run_script("MRSC " + args + " </dev/null >OUT 2>ERR & p=$!; sleep " + std::to_string(seconds) + "; " + kills + "wait $p");
}

CliRun run_mrsc_signalled_until_exit(const std::string& args, double seconds, double every, int most) {
  return run_script("MRSC " + args + " </dev/null >OUT 2>ERR & p=$!; sleep " + std::to_string(seconds) + "; n=0; while [ $n -lt " +
                    std::to_string(most) + " ] && kill -INT $p 2>/dev/null; do n=$((n+1)); sleep " + std::to_string(every) +
                    "; done; wait $p");
}

CliRun run_mrsc_limited(const std::string& args, long kib) {
  return run_script("ulimit -v " + std::to_string(kib) + "; MRSC " + args + " </dev/null >OUT 2>ERR");
}

CliRun run_mrsc_launched(const std::string& launcher, const std::string& args) {
  return run_script(launcher + " MRSC " + args + " </dev/null >OUT 2>ERR");
}

}  // namespace mrsc::test
