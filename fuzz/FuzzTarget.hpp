// The four fuzz targets of fuzz/ as plain functions, so the gcc build can replay the regression inputs
// (tests/fuzz): each returns 0 for any input, or throws FuzzFinding / lets another exception escape.
#pragma once

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace mrsc::fuzz {

// An invariant the target checks broke (not an input error): under libFuzzer it escapes and aborts.
class FuzzFinding : public std::logic_error {
public:
  explicit FuzzFinding(const std::string& what) : std::logic_error("fuzz finding: " + what) {}
};

int model_reader(const std::uint8_t* data, std::size_t size);
int rule_text(const std::uint8_t* data, std::size_t size);
int layout_reader(const std::uint8_t* data, std::size_t size);
int property_parser(const std::uint8_t* data, std::size_t size);

}  // namespace mrsc::fuzz

// Each fuzz/<target>.cpp ends with MRSC_FUZZ_ENTRY(<target>): the libFuzzer entry point in the fuzz
// build (MRSC_FUZZ_MAIN defined), nothing in the regression test.
#ifdef MRSC_FUZZ_MAIN
#define MRSC_FUZZ_ENTRY(target)                                                                  \
  extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {            \
    return mrsc::fuzz::target(data, size);                                                       \
  }
#else
#define MRSC_FUZZ_ENTRY(target)
#endif
