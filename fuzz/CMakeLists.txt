# libFuzzer harnesses, one per entry point that takes outside data (docs/reliability.md).
# Built by `make fuzz` in build/fuzz with clang, the whole tree compiled with
# -fsanitize=fuzzer-no-link,address,undefined (the Makefile sets the flags); each harness links
# libFuzzer's main. Seed corpora: fuzz/corpus/<harness>/.
set(TREAD_FUZZ_HARNESSES path_builders trajectory profiles per_tick)
foreach(harness IN LISTS TREAD_FUZZ_HARNESSES)
  add_executable(fuzz_${harness} ${harness}.cpp)
  target_link_libraries(fuzz_${harness} PRIVATE tread)
  target_link_options(fuzz_${harness} PRIVATE -fsanitize=fuzzer)
endforeach()
