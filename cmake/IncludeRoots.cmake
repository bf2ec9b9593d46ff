# Layers that the build enforces. facestudy_include_root(TARGET DIR...) gives TARGET an
# include root of its own: a folder under the build tree holding links to only DIR... of
# the source (paths from the project root, such as analysis or runner/web). Sources name
# headers from the project root ("runner/web/web_study.h"), so a target sees the headers
# of its own folders and of the targets it links, and an #include of anything else fails
# to compile. Tests and benchmarks may include anything (they use the project root).
function(facestudy_include_root target)
  set(root ${PROJECT_BINARY_DIR}/include_roots/${target})
  foreach(dir IN LISTS ARGN)
    if(NOT IS_DIRECTORY ${PROJECT_SOURCE_DIR}/${dir})
      message(FATAL_ERROR "facestudy_include_root(${target}): no folder ${dir}")
    endif()
    get_filename_component(parent ${root}/${dir} DIRECTORY)
    file(MAKE_DIRECTORY ${parent})
    if(NOT EXISTS ${root}/${dir})
      file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${dir} ${root}/${dir} SYMBOLIC)
    endif()
  endforeach()
  target_include_directories(${target} PUBLIC ${root})
endfunction()
