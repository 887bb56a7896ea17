/**
 * @file
 * An allocator for the few arrays that hold a whole mesh (the tet records
 * and flags): it asks the kernel for transparent huge pages for them.
 *
 * The recovery and the refinement read those arrays in an order set by
 * the geometry, not by the memory, so with 4 KiB pages nearly every step
 * to a neighbour tet misses the TLB.  Debian's kernels give huge pages
 * only to memory that asks (`madvise`).  Setting
 * `GLIBC_TUNABLES=glibc.malloc.hugetlb=1` took hammer.obj's recovery from
 * 690 to 586 ms in session 14 (doc/recovery.md), but a library cannot set
 * its users' environment; this allocator asks for the arrays alone.
 */
#pragma once

#include <cstddef>
#include <memory>

namespace intact
{
  namespace internal
  {
    /// Below one huge page (2 MiB) an array takes the ordinary allocator;
    /// above, the rounding wastes less than one page per array.
    inline constexpr std::size_t large_array_bytes = std::size_t(2) << 20;

    /// @p bytes aligned to 2 MiB and rounded up to it, advised for huge
    /// pages where the system has them; throws std::bad_alloc.
    void *
    allocate_large_array(std::size_t bytes);

    /// Frees what allocate_large_array() returned.
    void
    free_large_array(void *p) noexcept;
  } // namespace internal

  /// std::allocator, but huge pages for arrays of internal::large_array_bytes or more.
  template <typename T>
  struct LargeArrayAllocator
  {
    using value_type = T;

    LargeArrayAllocator() = default;

    template <typename U>
    LargeArrayAllocator(const LargeArrayAllocator<U> &) noexcept
    {}

    T *
    allocate(const std::size_t n)
    {
      if (n * sizeof(T) >= internal::large_array_bytes)
        return static_cast<T *>(internal::allocate_large_array(n * sizeof(T)));
      return std::allocator<T>().allocate(n);
    }

    void
    deallocate(T *const p, const std::size_t n) noexcept
    {
      // n is the n of allocate(): the same test finds the same allocator.
      if (n * sizeof(T) >= internal::large_array_bytes)
        internal::free_large_array(p);
      else
        std::allocator<T>().deallocate(p, n);
    }

    friend bool
    operator==(const LargeArrayAllocator &, const LargeArrayAllocator &) noexcept
    {
      return true;
    }

    friend bool
    operator!=(const LargeArrayAllocator &, const LargeArrayAllocator &) noexcept
    {
      return false;
    }
  };
} // namespace intact
