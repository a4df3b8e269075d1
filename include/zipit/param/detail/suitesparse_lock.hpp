#pragma once
// One process-wide lock for every call into SuiteSparse (CHOLMOD, UMFPACK).
#include <mutex>

namespace zipit::detail {

/// Held for the duration of a SuiteSparse call. Debian's serial OpenBLAS, which CHOLMOD and
/// UMFPACK call, is not safe to enter from two threads at once (two pipelines on two threads gave
/// different results, and CHOLMOD "not positive definite"). An empty lock without SuiteSparse.
/// The first call also points SuiteSparse's allocator at one that asks for transparent huge
/// pages for blocks of 4 MiB or more, unless the program has set an allocator of its own.
std::unique_lock<std::mutex> lock_suitesparse();

} // namespace zipit::detail
