#include "zipit/param/detail/suitesparse_lock.hpp"

#if defined(ZIPIT_HAVE_SUITESPARSE_CONFIG)
#include <cstdlib>
#include <cstring>

#include <SuiteSparse_config.h>
#if defined(__linux__)
#include <sys/mman.h>
#endif
#endif

namespace zipit::detail {

namespace {

#if defined(ZIPIT_HAVE_SUITESPARSE_CONFIG) && defined(__linux__) && defined(MADV_HUGEPAGE)
// A factor's values are written once per factorization, and the first time each page is touched
// the kernel faults it in. On this machine's virtual machine, 4 KiB at a time, that made the
// first factorization of a 30k-face tube 0.15 s against 0.036 s for the next ones. So
// SuiteSparse's large blocks are aligned to 2 MiB and marked for transparent huge pages: the
// first factorization takes 0.07 s, the whole cold solve 0.38 -> 0.32 s. Smaller blocks, and
// every block where the kernel has no huge pages to give, are as plain malloc.
constexpr std::size_t huge_page = std::size_t(2) << 20, huge_block = std::size_t(4) << 20;

void* huge_page_malloc(std::size_t size) {
  if (size < huge_block) return std::malloc(size);
  void* p = nullptr;
  if (posix_memalign(&p, huge_page, size) != 0) return nullptr;
  madvise(p, size - size % huge_page, MADV_HUGEPAGE); // a hint: without THP nothing changes
  return p;
}

void* huge_page_calloc(std::size_t count, std::size_t size) {
  if (size != 0 && count > std::size_t(-1) / size) return nullptr;
  if (count * size < huge_block) return std::calloc(count, size);
  void* p = huge_page_malloc(count * size);
  if (p) std::memset(p, 0, count * size);
  return p;
}

// Only where SuiteSparse still has its own defaults: a program's own allocator stays. Blocks are
// released with free() either way.
void use_huge_pages() {
  if (SuiteSparse_config.malloc_func == &std::malloc && SuiteSparse_config.calloc_func == &std::calloc) {
    SuiteSparse_config.malloc_func = &huge_page_malloc;
    SuiteSparse_config.calloc_func = &huge_page_calloc;
  }
}
#else
void use_huge_pages() {}
#endif

} // namespace

std::unique_lock<std::mutex> lock_suitesparse() {
#if defined(ZIPIT_HAVE_CHOLMOD) || defined(ZIPIT_HAVE_UMFPACK)
  static std::mutex suitesparse;
  std::unique_lock<std::mutex> lock(suitesparse);
  static const bool configured = (use_huge_pages(), true);
  (void)configured;
  return lock;
#else
  return {};
#endif
}

} // namespace zipit::detail
