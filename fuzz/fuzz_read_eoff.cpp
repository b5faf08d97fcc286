// libFuzzer target: see read_eoff_one() in fuzz_targets.h. A finding aborts, so
// libFuzzer saves the input (crash-*); add it to test/data/fuzz/read_eoff/.
#include "fuzz_targets.h"

#include <cstdio>
#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string finding = nonobtuse_fuzz::read_eoff_one(data, size);
  if (!finding.empty()) {
    std::fprintf(stderr, "nonobtuse fuzz finding: %s\n", finding.c_str());
    std::abort();
  }
  return 0;
}
