// libFuzzer's entry point over the interpreter (scripts/fuzz builds and runs it).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz/fuzz_one_input.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  sph::fuzz::prepareProcess();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  sph::fuzz::runOneInput(std::string_view(reinterpret_cast<const char*>(data), size));
  return 0;
}
