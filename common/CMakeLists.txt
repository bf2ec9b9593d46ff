# facestudy_common: the few conventions every module shares (user-input errors,
# atomic file output, progress reporting). Depends on nothing but the standard library.
add_library(facestudy_common
  facestudy/common/atomic_output.cpp
  facestudy/common/progress.cpp)
target_include_directories(facestudy_common PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/generated)
target_link_libraries(facestudy_common PRIVATE facestudy_warnings)
