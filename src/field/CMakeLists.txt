# Model <-> field similarity and oilfield units.
fracopt_module(field SOURCES similarity.cpp softening_clock.cpp stage_design.cpp DEPS fracopt_design)
