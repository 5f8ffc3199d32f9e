// Replays every file under tests/fuzz-regressions/<target>/ through that fuzz target (fuzz/<target>.cpp):
// each must come back as accepted or as an InputError, never as another exception (or a sanitizer report).
#include "FuzzTarget.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using Target = int (*)(const std::uint8_t*, std::size_t);

// The regression inputs of one target, sorted; README files and dot files are not inputs.
std::vector<fs::path> inputs(const std::string& target) {
  std::vector<fs::path> out;
  const fs::path dir = fs::path(MRSC_SOURCE_DIR) / "tests" / "fuzz-regressions" / target;
  if (!fs::is_directory(dir)) return out;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (entry.is_regular_file() && name[0] != '.' && name.rfind("README", 0) != 0) out.push_back(entry.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

void replay(const std::string& target, Target run) {
  for (const fs::path& p : inputs(target)) {
    std::ifstream in(p, std::ios::binary);
    REQUIRE(in);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    INFO(target << ": " << p.filename().string());
    CHECK_NOTHROW(run(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()));
  }
}

}  // namespace

TEST_CASE("fuzz regressions: the model reader") { replay("model_reader", mrsc::fuzz::model_reader); }
TEST_CASE("fuzz regressions: the rule-text parser") { replay("rule_text", mrsc::fuzz::rule_text); }
TEST_CASE("fuzz regressions: the layout reader") { replay("layout_reader", mrsc::fuzz::layout_reader); }
TEST_CASE("fuzz regressions: the property parser") { replay("property_parser", mrsc::fuzz::property_parser); }
