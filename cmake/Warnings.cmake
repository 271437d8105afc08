# Warnings on for our own targets only (Debian's headers are included as SYSTEM).
function(rtgi_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow=local
    -Wno-missing-field-initializers)
endfunction()
