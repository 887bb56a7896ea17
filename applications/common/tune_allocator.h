// The tools' allocator policy: freed memory stays in the process for the
// next phase.  A run allocates and frees arrays of megabytes phase after
// phase (the Delaunay's mesh, the checks' sorted sides, the exterior's
// flood fill).  glibc's default serves each first block of a size from
// mmap and gives freed memory back to the kernel, so the next phase takes
// fresh page faults, which on this machine's VM are costly (a tenth of a
// hammer.obj run under perf).  Measured, alternated runs of hammer.obj with
// --stats (medians of 10-15): 0.647 -> 0.616 s and 0.684 -> 0.622 s, boot.obj
// 0.370 -> 0.350 s.  The trim threshold alone made hammer 20% slower: it
// switches off glibc's rising mmap threshold, so both are set.  The library
// never does this; it is the process's choice.
#pragma once

#include <malloc.h>

namespace intact::tools
{
  inline void
  keep_freed_memory()
  {
    // glibc's largest mmap threshold on 64-bit machines; blocks above it
    // (meshes of millions of tets) are still mapped on their own.
    mallopt(M_MMAP_THRESHOLD, 32 << 20);
    mallopt(M_TRIM_THRESHOLD, 1 << 30);
  }
} // namespace intact::tools
