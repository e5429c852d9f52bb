// isoskin-import: reads one model (and its animation files) for isoskin-cli and isoskin in a
// process of its own, under limits, and hands the rig back (isoskin/rig/import_sandbox.h); reads
// baked fields the same way (isoskin/fields/field_io.h, loadFieldsIsolated).

#include "isoskin/fields/field_io.h"
#include "isoskin/rig/import_sandbox.h"

#if defined(__SANITIZE_ADDRESS__)
// In the asan preset: a segfault or abort in the importer is a finding of the sandbox, not of
// the sanitizer, so the worker dies of the signal as in a normal build and the caller reports
// it the same way.
extern "C" const char* __asan_default_options() {
  return "handle_segv=0:handle_sigbus=0:handle_abort=0";
}
#endif

int main(int argc, char** argv) {
  return isoskin::importWorkerMain(argc, argv, {{"--fields", isoskin::fieldsWorkerTask}});
}
