# Compiler launcher, warnings and sanitizers shared by every isoskin target.

find_program(ISOSKIN_CCACHE ccache)
if(ISOSKIN_CCACHE)
  set(CMAKE_C_COMPILER_LAUNCHER "${ISOSKIN_CCACHE}")
  set(CMAKE_CXX_COMPILER_LAUNCHER "${ISOSKIN_CCACHE}")
endif()

add_library(isoskin_warnings INTERFACE)
target_compile_options(isoskin_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                                                  -Wnon-virtual-dtor -Wcast-align)
if(ISOSKIN_WERROR)
  target_compile_options(isoskin_warnings INTERFACE -Werror)
endif()

if(ISOSKIN_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
