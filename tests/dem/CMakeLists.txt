foreach(name contact_dynamics adhesion_dynamics adhesive_step store_and_flow sleeping checkpoint
             sleeping_erosion)
  fracopt_test(dem_${name} SOURCES ${name}_test.cpp DEPS fracopt_dem)
endforeach()
