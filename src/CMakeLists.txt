# Modules in dependency order: each may use only those listed before it.
set(FRACOPT_MODULES design physics dem cfd metrics field sim io optimize report)
foreach(m IN LISTS FRACOPT_MODULES)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${m}/CMakeLists.txt)
    add_subdirectory(${m})
  endif()
endforeach()
add_subdirectory(cli)
