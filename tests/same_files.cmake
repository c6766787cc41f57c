# Byte comparison of output files, shared by the command-line script tests (cmake -P).
# expect_same_files(<folder a> <folder b> <relative file>...) fails at the first file that differs or is missing.
function(expect_same_files a b)
  foreach(f ${ARGN})
    execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${a}/${f} ${b}/${f} RESULT_VARIABLE d)
    if(NOT d EQUAL 0)
      message(FATAL_ERROR "${a}/${f} and ${b}/${f} differ (or one is missing)")
    endif()
  endforeach()
endfunction()
