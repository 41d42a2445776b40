# libFuzzer targets (docs/reliability.md). Configured by scripts/fuzz.sh with clang and
# -fsanitize=fuzzer-no-link,address,undefined for the whole tree; the targets add the fuzzer's main.
foreach(t fuzz_model fuzz_units fuzz_table)
  add_executable(${t} ${t}.cpp)
  target_link_libraries(${t} PRIVATE rotorsim tinyxml2::tinyxml2)
  target_include_directories(${t} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_options(${t} PRIVATE -fsanitize=fuzzer)
  target_link_options(${t} PRIVATE -fsanitize=fuzzer)
endforeach()
