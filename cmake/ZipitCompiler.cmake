# Compiler settings shared by every zipit target.
include(GNUInstallDirs)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

# CGAL-heavy translation units are slow to compile; ccache makes rebuilds cheap.
find_program(ZIPIT_CCACHE ccache)
if(ZIPIT_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${ZIPIT_CCACHE})
endif()

# Sanitized builds report undefined behaviour and carry on, so that tests/sanitizers.supp can
# silence findings inside third-party headers; run them with UBSAN_OPTIONS=halt_on_error=1 (as
# scripts/test-sanitizers.sh does) so that every other finding fails the run.
if(ZIPIT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

function(zipit_target_warnings target)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  endif()
endfunction()
