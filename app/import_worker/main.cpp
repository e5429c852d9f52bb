// isoskin-import: reads one model (and its animation files) for isoskin-cli and isoskin in a
// process of its own, under limits, and hands the rig back (isoskin/rig/import_sandbox.h).

#include "isoskin/rig/import_sandbox.h"

int main(int argc, char** argv) {
  return isoskin::importWorkerMain(argc, argv);
}
