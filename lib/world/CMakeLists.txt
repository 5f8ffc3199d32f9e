# lib/world: the world functions O and P behind one interface, one file pair per kind of world.
add_library(mrsc_world STATIC
  WorldFunctions.cpp
  TaskGraphWorld.cpp
  PopulationWorld.cpp
  FreeRunning.cpp)
target_link_libraries(mrsc_world PUBLIC mrsc_model)
