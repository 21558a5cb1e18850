// A large model's Newton iteration streams a dozen arrays of 8 bytes a DOF, the band and the
// element objects through memory; with 4 KiB pages every stream misses the TLB every 512
// entries, and a million elements' step runs 8 % slower than with 2 MiB pages
// (docs/benchmarks.md). Debian's kernels hand huge pages only to memory marked with
// madvise(MADV_HUGEPAGE), which glibc's malloc does for all its memory when its tunable
// glibc.malloc.hugetlb=1 is set; tunables are read when the process starts, hence the
// re-execution with it set in the environment (which children then inherit: harmless).
#include "apps/strand/huge_pages.hpp"

#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>

namespace strand::cli {

namespace {

bool kernel_pages_on_request() {
  std::ifstream mode("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string line;
  return std::getline(mode, line) && line.find("[madvise]") != std::string::npos;
}

bool under_valgrind() {  // its execve of /proc/self/exe would leave the tool
  const char* preload = std::getenv("LD_PRELOAD");
  return preload != nullptr && std::strstr(preload, "vgpreload") != nullptr;
}

}  // namespace

void reexec_with_huge_pages(char** argv) {
#if defined(__linux__) && defined(__GLIBC__)
  if (std::getenv("GLIBC_TUNABLES") != nullptr) return;  // the user's (or our first run's) choice
  if (const char* choice = std::getenv("STRAND_HUGE_PAGES"); choice != nullptr && std::strcmp(choice, "0") == 0) return;
  if (under_valgrind() || !kernel_pages_on_request()) return;
  if (setenv("GLIBC_TUNABLES", "glibc.malloc.hugetlb=1", 1) != 0) return;
  execv("/proc/self/exe", argv);
  unsetenv("GLIBC_TUNABLES");  // exec failed: run on with ordinary pages
#else
  (void)argv;
#endif
}

}  // namespace strand::cli
