# Model <-> field similarity and oilfield units.
fracopt_module(field SOURCES similarity.cpp DEPS fracopt_design)
