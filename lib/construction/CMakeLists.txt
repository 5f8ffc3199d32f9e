# lib/construction: the construction-domain front end (Section 5.1): layout -> mrsc model.
add_library(mrsc_construction STATIC
  Grid.cpp
  Vocabulary.cpp
  Sites.cpp
  Layout.cpp
  LayoutReader.cpp
  ModelBuilder.cpp
  Show.cpp
  ShowSvg.cpp
  ModelFile.cpp)
target_link_libraries(mrsc_construction PUBLIC mrsc_model mrsc_parse PRIVATE yaml-cpp)
