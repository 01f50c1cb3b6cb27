# Pure force laws and closures. Most are inline (they sit in the DEM and CFD inner loops); any .cpp
# here joins the library.
file(GLOB physics_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(physics_sources)
  fracopt_module(physics SOURCES ${physics_sources})
else()
  add_library(fracopt_physics INTERFACE)
  target_link_libraries(fracopt_physics INTERFACE fracopt_options)
endif()
