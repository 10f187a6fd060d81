#pragma once
// OctoMap allocates each of a city's millions of octree nodes on its own. With the heap in 4 kB
// pages, page faults take half the time of loading a cached city (NYC Midtown East: 0.58 s, and
// 0.19 s with huge pages). glibc backs its heap with transparent huge pages only when its tunable
// says so at start-up, so the executables start themselves again, once, with it set. A
// GLIBC_TUNABLES of the user's own is left as it is; HANGARPLAN_SMALL_PAGES=1 turns this off.

namespace hp {

// Returns only if no restart happened (already set, turned off, or exec failed).
void restart_with_huge_page_heap(char** argv);

}  // namespace hp
