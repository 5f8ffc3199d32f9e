# One include root for every public header: #include "mrsc/model/Model.hpp", "mrsc/verifier/chain/...",
# "mrsc/synth/...", in the build tree and once installed, so that mrsc's headers cannot collide with a
# consumer's own model/ or parse/. The sources stay in the layer folders (lib/, verifier/, synth/); the
# build tree's include/mrsc/ holds one symbolic link per folder, the install copies the headers there.
set(MRSC_HEADER_ROOT ${PROJECT_BINARY_DIR}/include)
file(MAKE_DIRECTORY ${MRSC_HEADER_ROOT}/mrsc)
set(MRSC_HEADER_DIRS
  model lib/model  parse lib/parse  world lib/world  montecarlo lib/montecarlo
  construction lib/construction  util lib/util  verifier verifier  synth synth  api api)
set(_pairs ${MRSC_HEADER_DIRS})
while(_pairs)
  list(POP_FRONT _pairs _name _dir)
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${_dir} ${MRSC_HEADER_ROOT}/mrsc/${_name} SYMBOLIC)
endwhile()
# The one umbrella header sits at the root: #include "mrsc/mrsc.hpp" (the facade, api/).
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/api/mrsc.hpp ${MRSC_HEADER_ROOT}/mrsc/mrsc.hpp SYMBOLIC)

# mrsc_headers: what every mrsc library links to find the headers of the others.
add_library(mrsc_headers INTERFACE)
target_include_directories(mrsc_headers INTERFACE
  $<BUILD_INTERFACE:${MRSC_HEADER_ROOT}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
