# One test executable per *_test.cpp in this folder (contact laws, adhesion, softening, drag, ...).
file(GLOB physics_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(src IN LISTS physics_tests)
  get_filename_component(name ${src} NAME_WE)
  fracopt_test(physics_${name} SOURCES ${src} DEPS fracopt_physics)
endforeach()
