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

# libFuzzer harnesses (fuzz/): every target gets the sanitizers and coverage, the harnesses link
# libFuzzer's main (-fsanitize=fuzzer, in fuzz/CMakeLists.txt).
if(ISOSKIN_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "ISOSKIN_FUZZ needs clang (the fuzz preset uses clang++-14)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined
                      -fsanitize-ignorelist=${PROJECT_SOURCE_DIR}/packaging/sanitizers/ubsan_ignorelist.txt)
  add_link_options(-fsanitize=address,undefined)
endif()
