#pragma once
// Giving freed memory back to the system. glibc keeps what a thread frees in that thread's
// arena; the bake's and the import's worker threads free hundreds of MB each time a model or its
// fields are replaced, and without this the inspector's resident size climbs by 100 to 150 MB
// over 30 models although nothing is leaked (gui.churn measures it).

namespace isoskin::ui {

/// glibc: malloc_trim(0), which returns the free pages of every arena (a few ms). Elsewhere:
/// nothing. Called on the UI thread after a model or its fields are replaced.
void returnFreedMemory();

}  // namespace isoskin::ui
