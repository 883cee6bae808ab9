# randcuts_add_plugin(NAME SOURCES...): a shared module loadable with
# `randcuts --plugin lib<NAME>.so` or from $RANDCUTS_PLUGIN_PATH. It links the
# shared randcuts library, so plugin and program share the registry types.
function(randcuts_add_plugin name)
  add_library(${name} MODULE ${ARGN})
  target_link_libraries(${name} PRIVATE randcuts::randcuts)
  target_compile_features(${name} PRIVATE cxx_std_20)
  # Only the two entry points need to be visible.
  set_target_properties(${name} PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
endfunction()
