# CPU micro-benchmarks of the speed claims (C3, C4, C6, C7, C11): the kernels
# of host/report/cpu_kernels.hpp timed with Google Benchmark. Built only when the
# library is installed (Debian: libbenchmark-dev).
find_package(benchmark QUIET)
if(NOT benchmark_FOUND)
  message(STATUS "cpu_bench: Google Benchmark not found, not built")
  return()
endif()
add_executable(cpu_bench cpu_bench.cpp)
target_link_libraries(cpu_bench PRIVATE hwsim_host benchmark::benchmark)
# The summary names the flags the kernels were compiled with.
string(TOUPPER "${CMAKE_BUILD_TYPE}" HWSIM_BENCH_BUILD_TYPE)
string(STRIP "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${HWSIM_BENCH_BUILD_TYPE}}" HWSIM_BENCH_FLAGS)
target_compile_definitions(cpu_bench PRIVATE "HWSIM_BENCH_FLAGS=\"${HWSIM_BENCH_FLAGS} (${CMAKE_BUILD_TYPE})\"")
