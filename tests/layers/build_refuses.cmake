# The build refuses a forbidden include: a file compiled with the include roots that
# facestudy_analysis exports (INCLUDES, a ;-list) finds analysis' own headers, and cannot
# find the runner's or the stimuli's. Run by ctest as layers.build_refuses.
#   cmake -DCXX=g++ -DINCLUDES="a;b" -DWORK=dir -P build_refuses.cmake
set(flags)
foreach(dir IN LISTS INCLUDES)
  list(APPEND flags -I${dir})
endforeach()
file(MAKE_DIRECTORY ${WORK})
function(compile name header expect_ok)
  file(WRITE ${WORK}/${name}.cpp "#include \"${header}\"\nint main() { return 0; }\n")
  execute_process(COMMAND ${CXX} -std=c++17 -fsyntax-only ${flags} ${WORK}/${name}.cpp
                  RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(expect_ok AND NOT rc EQUAL 0)
    message(FATAL_ERROR "analysis cannot include its own ${header}:\n${err}")
  elseif(NOT expect_ok AND rc EQUAL 0)
    message(FATAL_ERROR "analysis can include ${header}: the layer is not enforced")
  elseif(NOT expect_ok AND NOT err MATCHES "No such file")
    message(FATAL_ERROR "including ${header} failed for another reason:\n${err}")
  endif()
  message(STATUS "${header}: ${expect_ok}")
endfunction()
compile(own analysis/stats/tests.h TRUE)
compile(runner runner/store/study_store.h FALSE)
compile(stimuli stimuli/solve/decompose.h FALSE)
compile(media media/probe.h FALSE)
message(STATUS "layers: analysis sees its own headers and common's, not runner/, stimuli/ or media/")
