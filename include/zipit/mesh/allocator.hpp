#pragma once
// One process-wide setting for programs built on zipit (the command line and the benchmarks
// call it first thing). The library itself never changes it.

namespace zipit {

/// Tells the C allocator to keep freed memory for reuse instead of handing it back to the
/// kernel. CHOLMOD allocates and frees its workspace in every factorization; by default glibc
/// unmaps large freed blocks at once, so every Newton iteration pays for the kernel mapping and
/// zeroing them again (page faults were ~30% of a 30k-face solve on a 2-core VM). Afterwards the
/// process keeps its peak memory until it exits. Does nothing where the C library is not glibc.
/// Returns whether the setting was applied.
bool keep_freed_memory();

} // namespace zipit
