#pragma once
// For programs that read one large mesh, work on it and exit (fourveo-cli, the benchmarks):
// keep memory that the readers free for their next allocation instead of handing it back to the
// system. A reader's temporaries (the weld's cells, the face matching's stars) are freed and
// allocated again phase after phase; with glibc's defaults each large one is unmapped and the next
// is faulted in and zeroed afresh, which is 9% of reading a 130 MB tesserxel file here. The studio
// does not call this: a program that runs for hours should give back what a closed scene held.

namespace fourveo {

/// Raises glibc's mmap and trim thresholds (a no-op with other C libraries). Call once, at start.
void keepFreedMemoryForReuse();

} // namespace fourveo
