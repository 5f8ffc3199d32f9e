# tests/lib: one subdirectory per area of lib/.
add_subdirectory(model)
add_subdirectory(util)
add_subdirectory(parse)
add_subdirectory(world)
add_subdirectory(montecarlo)
add_subdirectory(construction)
