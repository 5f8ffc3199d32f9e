# lib/: the formalism (model, parser, Monte Carlo, the construction front end). Depends on nothing above.
add_subdirectory(util)
add_subdirectory(model)
add_subdirectory(world)
add_subdirectory(parse)
add_subdirectory(montecarlo)
add_subdirectory(construction)
