#include <catch2/catch.hpp>

#include <cstdlib>
#include <cstring>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include "zipit/mesh/allocator.hpp"

TEST_CASE("keep_freed_memory: a freed 64 MiB block stays in the heap for the next one", "[allocator]") {
#if !defined(__GLIBC__) || defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  WARN("not glibc's own allocator: nothing to check");
#else
  REQUIRE(zipit::keep_freed_memory());
  const std::size_t size = std::size_t(64) << 20;
  char* volatile block = static_cast<char*>(std::malloc(size));
  REQUIRE(block != nullptr);
  std::memset(block, 1, size);
  std::free(block);
  // Without the setting glibc serves such a block from its own mapping and unmaps it on free.
  CHECK(mallinfo2().fordblks >= size);
#endif
}
