# Warning and code-generation options shared by every ramo target.
add_library(ramo_options INTERFACE)
add_library(ramo::options ALIAS ramo_options)
target_compile_options(ramo_options INTERFACE
  -Wall -Wextra -Wshadow -Wconversion -Wsign-conversion -Wnon-virtual-dtor -Wold-style-cast
  -Wcast-align -Wunused -Woverloaded-virtual -Wpedantic -Wdouble-promotion
  $<$<BOOL:${RAMO_WERROR}>:-Werror>
  # GCC 12 reports false -Wrestrict positives inside libstdc++'s std::string (GCC bug 105651).
  $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>
  $<$<BOOL:${RAMO_MARCH}>:-march=${RAMO_MARCH}>)
if(RAMO_ALLOC_CHECK)
  target_compile_definitions(ramo_options INTERFACE EIGEN_RUNTIME_NO_MALLOC RAMO_ALLOC_CHECK=1)
endif()

# The real-time core: no exceptions, no RTTI (STYLE.md).
add_library(ramo_rt_options INTERFACE)
add_library(ramo::rt_options ALIAS ramo_rt_options)
target_compile_options(ramo_rt_options INTERFACE -fno-exceptions -fno-rtti)
