# HDF5 results files, XDMF sidecars, summary JSON, the evaluation table. Several sources from
# different issues share this module; every .cpp here joins it.
file(GLOB io_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
fracopt_module(io SOURCES ${io_sources}
  DEPS fracopt_sim fracopt_field HDF5::HDF5 nlohmann_json::nlohmann_json)
