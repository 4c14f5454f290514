#include "nns/heap_reuse.hpp"

// <malloc.h> first: it is what defines __GLIBC__ (through <features.h>) for the test below.
#if __has_include(<malloc.h>)
#include <malloc.h>
#endif

namespace lnslab {

void keep_freed_memory_for_reuse() {
#if defined(__GLIBC__) && defined(M_MMAP_MAX)
    // No mmap for large blocks; -1: never trim the heap's top (mallopt(3)).
    mallopt(M_MMAP_MAX, 0);
    mallopt(M_TRIM_THRESHOLD, -1);
#endif
}

}  // namespace lnslab
