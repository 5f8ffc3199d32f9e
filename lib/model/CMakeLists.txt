add_library(mrsc_model STATIC
  Probability.cpp
  ControllerClass.cpp
  Model.cpp
  StopCondition.cpp
  Files.cpp
  Underflow.cpp)
target_include_directories(mrsc_model PUBLIC ${PROJECT_SOURCE_DIR}/lib)
target_link_libraries(mrsc_model PUBLIC mrsc_gmp)
