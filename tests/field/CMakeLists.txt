fracopt_test(field_units_test SOURCES units_test.cpp DEPS fracopt_field)
fracopt_test(field_similarity_test SOURCES similarity_test.cpp DEPS fracopt_field)
