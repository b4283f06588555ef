# Warnings for Pneuma's own targets (not for the dependencies' headers).
function(pneuma_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
    -Wno-missing-field-initializers)  # designated initialisers leave defaults on purpose
endfunction()
