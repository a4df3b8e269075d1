#include "zipit/param/sparse_cholesky.hpp"

#include <Eigen/SparseCholesky>
#ifdef ZIPIT_HAVE_CHOLMOD
#include <dlfcn.h>

#include <Eigen/CholmodSupport>
#endif

#include "zipit/param/detail/openmp_inline.hpp"
#include "zipit/param/detail/suitesparse_lock.hpp"

namespace zipit {

namespace {

#ifdef ZIPIT_HAVE_CHOLMOD
// Debian's CHOLMOD runs each supernode in an OpenMP region with a fixed team of four threads.
// On a two-core machine they spin and wake each other through the kernel for every supernode:
// a 33k-face T took 3.6 s instead of 2.7 s. While CHOLMOD runs (under the SuiteSparse lock), its
// regions run inline on the calling thread (detail/openmp_inline.hpp: even a one-thread team
// costs a system call per supernode); where they still reach the runtime (inside a caller's
// own parallel region) they are made inactive. The OpenMP runtime is looked up at run time:
// it is CHOLMOD's dependency, not zipit's, and may be absent.
class SerialOpenMP {
public:
  SerialOpenMP() {
    if (api().set && api().get) {
      saved_ = api().get();
      api().set(0);
    }
  }
  ~SerialOpenMP() {
    if (saved_ >= 0) api().set(saved_);
  }
  SerialOpenMP(const SerialOpenMP&) = delete;
  SerialOpenMP& operator=(const SerialOpenMP&) = delete;

private:
  struct Api {
    void (*set)(int) = nullptr;
    int (*get)() = nullptr;
  };
  static const Api& api() {
    static const Api functions = [] {
      Api a;
      a.set = reinterpret_cast<void (*)(int)>(dlsym(RTLD_DEFAULT, "omp_set_max_active_levels"));
      a.get = reinterpret_cast<int (*)()>(dlsym(RTLD_DEFAULT, "omp_get_max_active_levels"));
      return a;
    }();
    return functions;
  }
  int saved_ = -1;
  detail::InlineOpenMPRegions inline_;
};
using Backend = Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>, Eigen::Lower>;
#else
struct SerialOpenMP {};
using Backend = Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower>;
#endif

} // namespace

struct SparseCholesky::Factorization {
  Factorization() {
#ifdef ZIPIT_HAVE_CHOLMOD
    // A failed factorization is reported by factorize(), not printed: the library never writes
    // to stderr (the solvers expect failures while they shift an indefinite Hessian).
    solver.cholmod().print = 0;
#endif
  }
  Backend solver;
};

SparseCholesky::SparseCholesky() : factorization_(std::make_unique<Factorization>()) {}
SparseCholesky::~SparseCholesky() = default;
SparseCholesky::SparseCholesky(SparseCholesky&&) noexcept = default;
SparseCholesky& SparseCholesky::operator=(SparseCholesky&&) noexcept = default;

const char* SparseCholesky::backend() {
#ifdef ZIPIT_HAVE_CHOLMOD
  return "cholmod";
#else
  return "eigen-simplicial-ldlt";
#endif
}

void SparseCholesky::analyze(const Eigen::SparseMatrix<double>& A) {
  const auto lock = detail::lock_suitesparse();
  const SerialOpenMP serial;
  factorization_->solver.analyzePattern(A);
}

bool SparseCholesky::factorize(const Eigen::SparseMatrix<double>& A) {
  const auto lock = detail::lock_suitesparse();
  const SerialOpenMP serial;
  factorization_->solver.factorize(A);
  return factorization_->solver.info() == Eigen::Success;
}

Eigen::VectorXd SparseCholesky::solve(const Eigen::VectorXd& b) {
  const auto lock = detail::lock_suitesparse();
  const SerialOpenMP serial;
  return factorization_->solver.solve(b);
}

} // namespace zipit
