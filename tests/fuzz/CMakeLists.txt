# Fuzz targets of dampsel's readers (README.md here). Two builds:
# - with DAMPSEL_FUZZ=ON and clang, libFuzzer executables <name>_fuzz with
#   AddressSanitizer and UndefinedBehaviorSanitizer (tools/fuzz.sh);
# - otherwise, <name>_fuzz_replay, which ctest runs over the seed corpus so
#   that every seed and every saved crash input stays a regression test.
set(DAMPSEL_FUZZ_TARGETS acceleration_file curve_file dyno_file job_file rig_record scenarios vehicle_file weight)

foreach(name IN LISTS DAMPSEL_FUZZ_TARGETS)
  if(DAMPSEL_FUZZ)
    add_executable(${name}_fuzz ${name}_fuzz.cpp)
    target_link_options(${name}_fuzz PRIVATE -fsanitize=fuzzer)
    target_link_libraries(${name}_fuzz PRIVATE dampsel_cli)
    list(APPEND fuzzers ${name}_fuzz)
  else()
    add_executable(${name}_fuzz_replay ${name}_fuzz.cpp replay_main.cpp)
    target_link_libraries(${name}_fuzz_replay PRIVATE dampsel_cli)
    add_test(NAME fuzz_replay.${name} COMMAND ${name}_fuzz_replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  endif()
endforeach()
if(DAMPSEL_FUZZ)
  add_custom_target(fuzzers DEPENDS ${fuzzers})
endif()
