# Generates a C++ source holding every shipped scene (scenes/*.toml) so
# `hwsim render NAME` works from any directory. Run by the build with
# -DOUT=<generated .cpp> -DFILES=<the .toml files>.
separate_arguments(FILES)
list(SORT FILES)
set(body "// Generated from scenes/*.toml by scenes/embed.cmake. Do not edit.\n#include \"host/render/scene.hpp\"\nnamespace hwsim::render::detail {\nnamespace {\nconst EmbeddedScene scenes[] = {\n")
foreach(f ${FILES})
  get_filename_component(name ${f} NAME_WE)
  file(READ ${f} text)
  string(FIND "${text}" ")HWSIM_SCENE\"" clash)
  if(NOT clash EQUAL -1)
    message(FATAL_ERROR "${f} contains the raw-string delimiter )HWSIM_SCENE\"")
  endif()
  string(APPEND body "  {\"${name}\", R\"HWSIM_SCENE(${text})HWSIM_SCENE\"},\n")
endforeach()
string(APPEND body "};\n} // namespace\nstd::span<const EmbeddedScene> embedded_scenes() { return scenes; }\n} // namespace hwsim::render::detail\n")
file(WRITE ${OUT}.new "${body}")
execute_process(COMMAND ${CMAKE_COMMAND} -E copy_if_different ${OUT}.new ${OUT})
