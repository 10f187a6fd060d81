#include "huge_page_heap.h"

#include <unistd.h>

#include <cstdlib>

namespace hp {

void restart_with_huge_page_heap(char** argv) {
  if (std::getenv("GLIBC_TUNABLES") || std::getenv("HANGARPLAN_SMALL_PAGES")) return;
  if (setenv("GLIBC_TUNABLES", "glibc.malloc.hugetlb=1", 0) != 0) return;
  execv("/proc/self/exe", argv);
  unsetenv("GLIBC_TUNABLES");  // exec failed: carry on as we are
}

}  // namespace hp
