// For the importer harness only: Assimp 5.2 calls Assimp::aiAssertViolation through its PLT,
// so a definition in the executable takes its place. Here it throws (Assimp's ReadFile turns
// exceptions into a failed import) so that fuzzing goes on past Assimp's own known assertions
// and spends its time on isoskin's code. The programs themselves never do this: there an
// assertion aborts the import worker (import_sandbox.h), which reports it.

#include <string>

#include "assimp_assert_hook.h"

namespace Assimp {

[[noreturn]] void aiAssertViolation(const char* failedExpression, const char* file, int line) {
  throw isoskin::fuzz::AssimpAssertion(std::string("ai_assert failure in ") + file + "(" +
                                       std::to_string(line) + "): " + failedExpression);
}

}  // namespace Assimp
