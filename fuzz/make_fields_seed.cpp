// Writes the fields fuzzer's seed: the built-in arm's fields baked coarsely (resolution 8), so
// the seed is small and still holds every grid and metadata kind loadFields reads.

#include <cstdio>

#include "isoskin/base/params.h"
#include "isoskin/fields/field_io.h"
#include "isoskin/fields/fit_and_bake.h"
#include "isoskin/rig/default_rig.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_fields_seed OUT.vdb\n");
    return 2;
  }
  isoskin::ImplicitSkinningParams params;
  params.field.resolution = 8;
  isoskin::saveFields(argv[1], isoskin::fitAndBakeFields(isoskin::makeArmRig(), params));
  return 0;
}
