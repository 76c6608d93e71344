# One INTERFACE target carries the warning flags, so every target opts in the same way.
add_library(nsc_warnings INTERFACE)
target_compile_options(nsc_warnings INTERFACE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic -Wno-unused-parameter>
  $<$<CXX_COMPILER_ID:GNU>:-Wshadow=local>)
