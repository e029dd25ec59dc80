// skyeditor entry point: tunes the allocator for frame-to-frame reuse, runs the command line and turns any
// escaping exception into one line on stderr and a non-zero exit code.
#include <exception>
#include <iostream>
#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include "app/cli/cli.h"

namespace {

// glibc hands a freed block of more than M_MMAP_THRESHOLD (128 KiB at first, raised as such blocks are
// freed) back to the kernel, and trims the heap's free top beyond M_TRIM_THRESHOLD; a frame that allocates
// and frees the same large blocks again then page-faults them in anew, zeroed, every frame (on llvmpipe,
// perf showed those faults under the terrain's glDrawElements calls). Fixed thresholds keep such blocks in
// the heap: the terrain pass 22-26 -> 11 ms of a 1280 x 720 frame on llvmpipe (docs/performance.md, "The
// allocator"), at the price of up to 256 MiB of freed memory kept for reuse instead of returned.
void TuneAllocator() {
#if defined(__GLIBC__)
  constexpr int kMmapThreshold = 32 << 20;  // glibc's upper bound for it on 64-bit
  constexpr int kTrimThreshold = 256 << 20;
  mallopt(M_MMAP_THRESHOLD, kMmapThreshold);
  mallopt(M_TRIM_THRESHOLD, kTrimThreshold);
#endif
}

}  // namespace

int main(int argc, char** argv) {
  TuneAllocator();
  try {
    return sky::app::RunCli(argc, argv, std::cout, std::cerr);
  } catch (const std::exception& error) {
    std::cerr << "skyeditor: " << error.what() << "\n";
  } catch (...) {
    std::cerr << "skyeditor: unknown error\n";
  }
  return 1;
}
