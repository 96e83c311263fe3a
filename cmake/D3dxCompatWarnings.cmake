# d3dx_compat_project_options(target): warnings and sanitizers for our own targets.
# The math is compiled without fast-math and with -ffp-contract=off so that
# float32 results follow native D3DX's order of operations (see docs/math-accuracy.md).
function(d3dx_compat_project_options target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wshadow -Wno-missing-field-initializers
                         -ffp-contract=off -fno-fast-math)
  if(D3DX_COMPAT_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=${D3DX_COMPAT_SANITIZE} -fno-omit-frame-pointer
                           -fno-sanitize-recover=all)
    target_link_options(${target} PRIVATE -fsanitize=${D3DX_COMPAT_SANITIZE})
    get_target_property(_type ${target} TYPE)
    if(_type STREQUAL "STATIC_LIBRARY")
      # A sanitized static library needs the runtime wherever it is linked,
      # including consumers of an installed sanitized build.
      target_link_options(${target} INTERFACE -fsanitize=${D3DX_COMPAT_SANITIZE})
    endif()
  endif()
endfunction()
