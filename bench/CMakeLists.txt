# Benchmark programs live beside the CLI's `fracopt bench`; each module adds its own here.
foreach(m dem cfd sim optimize)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${m}/CMakeLists.txt)
    add_subdirectory(${m})
  endif()
endforeach()
