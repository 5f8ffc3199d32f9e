add_library(mrsc_model STATIC
  Probability.cpp
  Expression.cpp
  Parameters.cpp
  ControllerClass.cpp
  Model.cpp
  StopCondition.cpp
  Files.cpp
  Underflow.cpp)

target_link_libraries(mrsc_model PUBLIC mrsc_headers mrsc_gmp)
