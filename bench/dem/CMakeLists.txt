# dem_stability: the dt / t_c sweep behind reports/stability/ (scripts: reports/stability/plot.gp).
add_executable(dem_stability stability.cpp)
target_link_libraries(dem_stability PRIVATE fracopt_options fracopt_dem)
