#pragma once
// Transparent huge pages for strand's memory (see huge_pages.cpp).

namespace strand::cli {

/// Re-executes the program once with glibc's malloc set to ask for transparent huge pages,
/// when the kernel gives them only to memory that asks (THP "madvise", Debian's default) and
/// the environment does not decide otherwise (GLIBC_TUNABLES already set, STRAND_HUGE_PAGES=0,
/// or running under valgrind). Returns when it does not re-execute (or exec fails).
void reexec_with_huge_pages(char** argv);

}  // namespace strand::cli
