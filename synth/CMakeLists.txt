# placeholder until implemented
add_library(mrsc_synth INTERFACE)
target_link_libraries(mrsc_synth INTERFACE mrsc_model)
