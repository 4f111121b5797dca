# pairlab_warnings(target): the project's warning set, errors in CI (PAIRLAB_WERROR).
function(pairlab_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  if(PAIRLAB_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
