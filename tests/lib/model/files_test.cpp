// Input files under a size limit (devices included) and output files that are written whole or not at
// all (issue 12, defects 6 and 7): the contract of model/Files.hpp.
#include "mrsc/model/Errors.hpp"
#include "mrsc/model/Files.hpp"

#include <catch2/catch.hpp>

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;
using namespace mrsc;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("mrsc-files-test-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir / name;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

int entries(const fs::path& dir) {
  int n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++n;
  return n;
}

}  // namespace

TEST_CASE("a device that never ends is read only up to the limit, quickly", "[files]") {
  const auto t0 = std::chrono::steady_clock::now();
  try {
    read_input_file("/dev/zero", 1 << 20);
    FAIL("read /dev/zero to its end");
  } catch (const InputError& e) {
    CHECK_THAT(e.what(), Catch::Contains("/dev/zero: error: the file is larger than the input limit of 1 MiB (--max-input-bytes"));
  }
  CHECK(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() < 5.0);
}

TEST_CASE("a regular file is read whole within the limit and refused beyond it, before reading", "[files]") {
  const fs::path p = scratch("input.txt");
  std::ofstream(p) << std::string(1000, 'x');
  CHECK(read_input_file(p.string(), 1000).size() == 1000);
  CHECK_THROWS_WITH(read_input_file(p.string(), 999), Catch::Contains("larger than the input limit of 999 bytes"));
  CHECK_THROWS_WITH(read_input_file(p.parent_path().string()), Catch::Contains("is a directory"));
  CHECK_THROWS_WITH(read_input_file((p.parent_path() / "missing").string()), Catch::Contains("cannot open the file: No such file"));
  fs::remove_all(p.parent_path());
}

TEST_CASE("an output file appears only when committed, with the whole text", "[files]") {
  const fs::path p = scratch("out.txt");
  std::ofstream(p) << "old";
  {
    OutputFile f(p.string());
    f.write("new text");
    CHECK(slurp(p) == "old");  // the target is untouched until commit
    CHECK(f.commit() == 8);
  }
  CHECK(slurp(p) == "new text");
  CHECK(entries(p.parent_path()) == 1);  // no temporary left
  {
    OutputFile f(p.string());
    f.write("half");
    // destroyed without commit, as when an exception or a stop unwinds
  }
  CHECK(slurp(p) == "new text");
  CHECK(entries(p.parent_path()) == 1);
  fs::remove_all(p.parent_path());
}

TEST_CASE("a write to a full device fails at commit, with the reason", "[files]") {
  OutputFile f("/dev/full");
  f.write(std::string(100000, 'x'));
  CHECK_THROWS_AS(f.commit(), ResourceError);
}

TEST_CASE("an output file that cannot be created is invalid input naming it", "[files]") {
  CHECK_THROWS_AS(OutputFile("/nonexistent-dir/x.txt"), InputError);
  CHECK_THROWS_WITH(OutputFile("/nonexistent-dir/x.txt"), Catch::Contains("/nonexistent-dir/x.txt"));
  const fs::path dir = scratch("");
  CHECK_THROWS_WITH(OutputFile(dir.string()), Catch::Contains("is a directory"));
}

TEST_CASE("remove_pending_outputs removes the temporary files of uncommitted outputs", "[files]") {
  const fs::path p = scratch("pending.txt");
  OutputFile f(p.string());
  f.write("x");
  CHECK(entries(p.parent_path()) == 1);
  remove_pending_outputs();
  CHECK(entries(p.parent_path()) == 0);
  fs::remove_all(p.parent_path());
}
