# Warnings on for our own targets only (Debian's headers are included as SYSTEM).
# GCC's -Wshadow=local has no clang spelling; clang gets -Wshadow instead.
# GCC 12's -Wrestrict misfires inside libstdc++'s std::string at -O2 (GCC bug 105329:
# "accessing 9223372036854775810 or more bytes" from plain string concatenation), so it
# is off for GCC 12 only.
function(rtgi_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wno-missing-field-initializers
    $<$<CXX_COMPILER_ID:GNU>:-Wshadow=local> $<$<CXX_COMPILER_ID:Clang>:-Wshadow>
    $<$<AND:$<CXX_COMPILER_ID:GNU>,$<VERSION_LESS:$<CXX_COMPILER_VERSION>,13>>:-Wno-restrict>)
endfunction()
