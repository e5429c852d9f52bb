# Installs the Khronos glTF-Validator (npm package gltf-validator) into the build tree, once.
#   -DNPM=path -DDIR=folder
# Prints SKIPPED (and passes) when npm is absent or cannot reach the registry, so the tests
# that need the validator skip with that reason.
cmake_minimum_required(VERSION 3.22)
if(EXISTS "${DIR}/node_modules/gltf-validator/package.json")
  message("gltf-validator already installed in ${DIR}")
  return()
endif()
if(NOT NPM)
  message("SKIPPED: npm not found (packaging/install-deps.sh installs nodejs and npm)")
  return()
endif()
file(MAKE_DIRECTORY "${DIR}")
execute_process(COMMAND ${NPM} install --no-audit --no-fund --prefix "${DIR}" gltf-validator
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 300)
if(NOT rc EQUAL 0)
  message("SKIPPED: npm could not install gltf-validator (no registry?): ${err}")
  return()
endif()
message("installed gltf-validator into ${DIR}")
