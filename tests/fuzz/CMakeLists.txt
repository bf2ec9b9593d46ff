# libFuzzer targets for the readers of user files (build with the `fuzz` preset, clang).
# Not part of CI; run them with tests/fuzz/run.sh SECONDS. Every crash found becomes a
# regression test in tests/stimuli/.
foreach(target c3d trc obj)
  add_executable(fuzz_${target} ${target}_fuzz.cpp)
  target_link_libraries(fuzz_${target} PRIVATE facestudy_stimuli_core)
  target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
