# cellbreak_warnings(target): the project's warning set, applied to our own targets
# only (third-party headers come in as SYSTEM includes through their imported targets).
function(cellbreak_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
endfunction()
