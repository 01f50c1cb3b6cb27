# Design files: schema table, parsing, validation, units (nlohmann-json only).
fracopt_module(design
  SOURCES enums.cpp keys.cpp key_table.cpp rules.cpp parse.cpp cross_rules.cpp describe.cpp variables.cpp
          json_text.cpp
  DEPS nlohmann_json::nlohmann_json)
