// tcmalloc's memory from the system in transparent huge pages, for the programs linked
// with it (CMakeLists.txt: hydromech_use_tcmalloc).
//
// Touching fresh memory is the largest single cost of loading a big netlist: every 4 KiB
// page faults once, and on a virtual machine a fault costs several microseconds (2.4 ms
// per MB measured on the CI machine; the 1e5-node chain touches about 180 MB, half of it
// while loading). Linux backs a region marked MADV_HUGEPAGE with 2 MiB pages where it can
// (transparent_hugepage "madvise", Debian's default), one fault per 2 MiB. tcmalloc asks
// its system allocator for spans of about a megabyte; this one hands them out of 2 MiB
// aligned regions of kRegion bytes so that the kernel can use huge pages for them.
// Memory tcmalloc releases (MADV_DONTNEED on whole pages) stays valid as before.
//
// The kernel decides: with transparent huge pages "never" the regions are ordinary
// memory; when mmap fails, tcmalloc's own allocator (sbrk, mmap) serves the request.
#include <gperftools/malloc_extension.h>
#include <sys/mman.h>

#include <cstddef>
#include <cstdint>

namespace {

constexpr std::size_t kHuge = std::size_t{2} << 20;   // a transparent huge page
constexpr std::size_t kRegion = std::size_t{64} << 20;  // reserved at a time (address space only)

std::size_t RoundUp(std::size_t n, std::size_t to) { return (n + to - 1) / to * to; }

class HugePageAllocator : public SysAllocator {
 public:
  explicit HugePageAllocator(SysAllocator* fallback) : fallback_(fallback) {}

  // Called by tcmalloc with its page-heap lock held: no locking of its own.
  void* Alloc(std::size_t size, std::size_t* actual_size, std::size_t alignment) override {
    if (alignment > kHuge || size == 0) return Fallback(size, actual_size, alignment);
    size = RoundUp(size, alignment < 4096 ? 4096 : alignment);
    std::uintptr_t start = RoundUp(next_, alignment);
    if (next_ == 0 || start + size > end_) {
      if (!Reserve(size)) return Fallback(size, actual_size, alignment);
      start = next_;
    }
    next_ = start + size;
    if (actual_size != nullptr) *actual_size = size;
    return reinterpret_cast<void*>(start);
  }

 private:
  // A new region of at least `size` bytes, 2 MiB aligned, marked for huge pages.
  bool Reserve(std::size_t size) {
    const std::size_t length = RoundUp(size > kRegion ? size : kRegion, kHuge);
    void* p = mmap(nullptr, length + kHuge, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE,
                   -1, 0);
    if (p == MAP_FAILED) return false;
    const std::uintptr_t raw = reinterpret_cast<std::uintptr_t>(p);
    const std::uintptr_t aligned = RoundUp(raw, kHuge);
    if (aligned > raw) munmap(p, aligned - raw);  // the unaligned head and tail go back
    const std::uintptr_t tail = raw + length + kHuge - (aligned + length);
    if (tail > 0) munmap(reinterpret_cast<void*>(aligned + length), tail);
    madvise(reinterpret_cast<void*>(aligned), length, MADV_HUGEPAGE);  // advice: failure is harmless
    next_ = aligned;
    end_ = aligned + length;
    return true;
  }
  void* Fallback(std::size_t size, std::size_t* actual_size, std::size_t alignment) {
    return fallback_ == nullptr ? nullptr : fallback_->Alloc(size, actual_size, alignment);
  }

  SysAllocator* fallback_;
  std::uintptr_t next_ = 0, end_ = 0;
};

// Installed before main(); tcmalloc has served only static initialisers' allocations so far.
struct Install {
  Install() {
    MallocExtension* extension = MallocExtension::instance();
    static HugePageAllocator allocator(extension->GetSystemAllocator());
    extension->SetSystemAllocator(&allocator);
  }
} install;

}  // namespace
