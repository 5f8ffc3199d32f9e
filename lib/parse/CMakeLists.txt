add_library(mrsc_parse STATIC
  YamlNodes.cpp
  RuleText.cpp
  ModelReader.cpp
  PopulationReader.cpp
  ModelValidate.cpp
  ParameterValidate.cpp
  ModelWriter.cpp)
target_link_libraries(mrsc_parse PUBLIC mrsc_model yaml-cpp)
