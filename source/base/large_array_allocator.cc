#include <intact/base/large_array_allocator.h>

#include <cstdlib>
#include <new>

#ifdef __linux__
#  include <sys/mman.h>
#endif

namespace intact::internal
{
  void *
  allocate_large_array(const std::size_t bytes)
  {
    constexpr std::size_t huge_page = std::size_t(2) << 20;
    const std::size_t rounded = (bytes + huge_page - 1) / huge_page * huge_page;
    void *const p = std::aligned_alloc(huge_page, rounded);
    if (p == nullptr)
      throw std::bad_alloc();
#ifdef MADV_HUGEPAGE
    // A hint: where the kernel refuses it, the pages are ordinary ones.
    madvise(p, rounded, MADV_HUGEPAGE);
#endif
    return p;
  }

  void
  free_large_array(void *const p) noexcept
  {
    std::free(p);
  }
} // namespace intact::internal
