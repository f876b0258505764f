# wolfpack_warnings(<target>): the project's warning policy, for its own tests, examples and benchmarks.
function(wolfpack_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Werror)
endfunction()
