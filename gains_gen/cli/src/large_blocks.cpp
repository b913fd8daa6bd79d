// Global operator new/delete of the gains_gen executable: blocks of at least
// kLargeBlock bytes (the solver's kernel surfaces and tables, megabytes at
// N = 1000) are 2 MiB aligned and marked for transparent huge pages
// (madvise MADV_HUGEPAGE; a no-op where the kernel does not offer them), so the
// first touch of a 8 MB table costs 4 page faults instead of 2048. Everything
// else goes to malloc; all blocks are released with free(). Not built into
// sanitizer builds (their allocator must see every block as is).
#include <sys/mman.h>

#include <cstddef>
#include <cstdlib>
#include <new>

#if !defined(__SANITIZE_ADDRESS__) && !defined(__SANITIZE_THREAD__)

namespace {

constexpr std::size_t kHugePage = std::size_t{2} << 20;
constexpr std::size_t kLargeBlock = std::size_t{1} << 20;

void* allocate(std::size_t bytes) {
    if (bytes == 0) bytes = 1;
    if (bytes >= kLargeBlock) {
        const std::size_t rounded = (bytes + kHugePage - 1) / kHugePage * kHugePage;
        if (void* block = std::aligned_alloc(kHugePage, rounded)) {
            madvise(block, rounded, MADV_HUGEPAGE);
            return block;
        }
    } else if (void* block = std::malloc(bytes)) {
        return block;
    }
    throw std::bad_alloc();
}

}  // namespace

void* operator new(std::size_t bytes) { return allocate(bytes); }
void* operator new[](std::size_t bytes) { return allocate(bytes); }
void operator delete(void* block) noexcept { std::free(block); }
void operator delete[](void* block) noexcept { std::free(block); }
void operator delete(void* block, std::size_t) noexcept { std::free(block); }
void operator delete[](void* block, std::size_t) noexcept { std::free(block); }

#endif
