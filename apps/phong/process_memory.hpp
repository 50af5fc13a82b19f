// How the command line's own process allocates: set once, first thing in main.
#pragma once

namespace phong::cli {

// On Linux with glibc: every thread allocates from the main heap, which grows in 64 MiB steps,
// and the first step after start-up asks for transparent huge pages (a render of up to 4K at 1
// sample fits in it; later steps are ordinary pages). A render is one short process, and on a
// virtual machine the first touch of each 4 KiB page is what it spent most of its cold time on
// (about 12 us a page on this project's VM: docs/performance.md, "End to end"). Elsewhere it
// does nothing.
void use_huge_page_heap();

}  // namespace phong::cli
