# libFuzzer targets (HWSIM_FUZZ=ON, clang): each reader of hostile text under
# AddressSanitizer and UndefinedBehaviorSanitizer, the whole project built
# with coverage (-fsanitize=fuzzer-no-link, set at the top). scripts/fuzz.sh
# builds them into build-fuzz and runs each for a given time on its seeds.
set(HWSIM_FUZZ_TARGETS scene obj microprogram values step)
add_library(hwsim_fuzz_bodies STATIC targets.cpp)
target_link_libraries(hwsim_fuzz_bodies PUBLIC hwsim_host)
target_include_directories(hwsim_fuzz_bodies PUBLIC ${CMAKE_SOURCE_DIR})
add_custom_target(fuzz_targets)
foreach(t ${HWSIM_FUZZ_TARGETS})
  set(body ${t})
  if(t STREQUAL "step")
    set(body step_session)
  endif()
  add_executable(fuzz_${t} fuzz_entry.cpp)
  target_compile_definitions(fuzz_${t} PRIVATE HWSIM_FUZZ_BODY=${body})
  target_link_libraries(fuzz_${t} PRIVATE hwsim_fuzz_bodies)
  target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
  add_dependencies(fuzz_targets fuzz_${t})
endforeach()
