# Common compile settings for every fracopt target.
add_library(fracopt_options INTERFACE)
target_compile_options(fracopt_options INTERFACE -Wall -Wextra -Wpedantic)
target_compile_definitions(fracopt_options INTERFACE JSON_DIAGNOSTICS=1
                           FRACOPT_VERSION="${PROJECT_VERSION}")
target_include_directories(fracopt_options INTERFACE ${PROJECT_SOURCE_DIR}/include)
# GCC 12 false positives: -Warray-bounds inside std::map as nlohmann-json (JSON_DIAGNOSTICS) uses
# it, and -Wmaybe-uninitialized inside Eigen's AVX-512 kernels under -march=native (GCC bugs
# 104475 / 105593 family). Both fire in library headers, never in our code; clang stays clean.
# This is the one place they are silenced: no source repeats them as a pragma.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(fracopt_options INTERFACE -Wno-array-bounds -Wno-maybe-uninitialized)
endif()
if(FRACOPT_NATIVE)
  target_compile_options(fracopt_options INTERFACE -march=native)
endif()
if(FRACOPT_FUZZ)
  target_compile_options(fracopt_options INTERFACE -fsanitize=fuzzer-no-link,address,undefined
                         -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(fracopt_options INTERFACE -fsanitize=address,undefined)
elseif(FRACOPT_SANITIZE)
  target_compile_options(fracopt_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer)
  target_link_options(fracopt_options INTERFACE -fsanitize=address,undefined)
endif()

# fracopt_module(NAME SOURCES a.cpp b.cpp DEPS fracopt_x Eigen3::Eigen ...)
# One static library per module folder: fracopt_<NAME>.
function(fracopt_module name)
  cmake_parse_arguments(M "" "" "SOURCES;DEPS" ${ARGN})
  add_library(fracopt_${name} STATIC ${M_SOURCES})
  target_link_libraries(fracopt_${name} PUBLIC fracopt_options ${M_DEPS})
endfunction()

# fracopt_test(NAME SOURCES a_test.cpp DEPS fracopt_x [LABELS mpi])
function(fracopt_test name)
  cmake_parse_arguments(T "" "" "SOURCES;DEPS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE fracopt_options ${T_DEPS} GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE FRACOPT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             FRACOPT_BINARY_DIR="${PROJECT_BINARY_DIR}")
  if(T_LABELS)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 LABELS "${T_LABELS}")
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
  endif()
endfunction()
