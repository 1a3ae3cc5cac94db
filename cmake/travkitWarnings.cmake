# Warning flags for travkit's own tests, benchmarks and examples. The target
# is private (never installed or exported), so nothing leaks to consumers.
add_library(travkit_warnings INTERFACE)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(travkit_warnings INTERFACE
    -Wall -Wextra -Wpedantic -Wconversion -Wshadow -Wnon-virtual-dtor -Wcast-align
    -Wdouble-promotion)
  # Not -Wnull-dereference: GCC 12 reports it on plain std::vector element
  # writes at -O3, so it would only train people to ignore warnings.
  if(TRAVKIT_WERROR)
    target_compile_options(travkit_warnings INTERFACE -Werror)
  endif()
elseif(MSVC)
  target_compile_options(travkit_warnings INTERFACE /W4 $<$<BOOL:${TRAVKIT_WERROR}>:/WX>)
endif()
