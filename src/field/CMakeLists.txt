# Model <-> field similarity and oilfield units.
fracopt_module(field SOURCES similarity.cpp stage_design.cpp DEPS fracopt_design)
