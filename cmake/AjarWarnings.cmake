# ajar_set_warnings(<target>): the project's warning set, errors under AJAR_STRICT.
function(ajar_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
                                           -Wold-style-cast -Wcast-align -Woverloaded-virtual)
  if(AJAR_STRICT)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
