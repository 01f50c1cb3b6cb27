# libFuzzer targets (FRACOPT_FUZZ, the `fuzz` preset, docs/robustness.md). Every library they
# link is compiled with -fsanitize=fuzzer-no-link (coverage) plus ASan and UBSan. The readers are
# built from their sources alone: a reader needs none of the simulation modules, so a fuzz build
# compiles a tenth of the project.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "FRACOPT_FUZZ needs clang++ (libFuzzer); use the fuzz preset")
endif()
set(io_dir ${PROJECT_SOURCE_DIR}/src/io)
add_library(fracopt_fuzz_readers STATIC
  ${io_dir}/summary.cpp ${io_dir}/atomic_file.cpp ${io_dir}/journal_file.cpp
  ${io_dir}/evaluation_record.cpp ${io_dir}/evaluation_table.cpp ${io_dir}/hdf5_util.cpp
  ${io_dir}/results_reader.cpp ${io_dir}/optimize_results_reader.cpp
  ${io_dir}/checkpoint_file.cpp ${io_dir}/global_heap_check.cpp ${io_dir}/hdf5_file.cpp)
target_link_libraries(fracopt_fuzz_readers PUBLIC fracopt_options fracopt_design HDF5::HDF5
                      nlohmann_json::nlohmann_json)

foreach(target IN ITEMS design summary journal results checkpoint)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE fracopt_options fracopt_design fracopt_fuzz_readers)
  target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
