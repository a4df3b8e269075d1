#include "zipit/param/detail/suitesparse_lock.hpp"

namespace zipit::detail {

std::unique_lock<std::mutex> lock_suitesparse() {
#if defined(ZIPIT_HAVE_CHOLMOD) || defined(ZIPIT_HAVE_UMFPACK)
  static std::mutex suitesparse;
  return std::unique_lock<std::mutex>(suitesparse);
#else
  return {};
#endif
}

} // namespace zipit::detail
