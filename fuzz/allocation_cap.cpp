// For the harnesses only: operator new refuses (throws std::bad_alloc) a request over 256 MiB.
// The inputs are at most 1 MB, so such a request comes from a corrupt size read from the file;
// in the programs new throws bad_alloc for the impossible ones (and the loaders turn it into
// an error naming the file), while under ASan any of them would end the process
// ("allocation-size-too-big", or libFuzzer's malloc limit) before a handler runs. Sizes that
// a machine can hold are the import sandbox's memory limit's business in the programs. The blocks
// come from malloc, which ASan still guards with red zones; every form of new and delete is
// replaced so that ASan sees matching pairs.

#include <cstdlib>
#include <new>

namespace {

constexpr std::size_t kCap = std::size_t{256} << 20;

void* allocate(std::size_t n) noexcept {
  return n > kCap ? nullptr : std::malloc(n != 0 ? n : 1);
}

void* allocateAligned(std::size_t n, std::align_val_t a) noexcept {
  const std::size_t align = static_cast<std::size_t>(a);
  return n > kCap ? nullptr : std::aligned_alloc(align, (n + align - 1) / align * align);
}

}  // namespace

void* operator new(std::size_t n) {
  if (void* p = allocate(n)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) {
  if (void* p = allocate(n)) return p;
  throw std::bad_alloc();
}
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  return allocate(n);
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
  return allocate(n);
}
void* operator new(std::size_t n, std::align_val_t a) {
  if (void* p = allocateAligned(n, a)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n, std::align_val_t a) {
  if (void* p = allocateAligned(n, a)) return p;
  throw std::bad_alloc();
}
void* operator new(std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept {
  return allocateAligned(n, a);
}
void* operator new[](std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept {
  return allocateAligned(n, a);
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete[](void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete(void* p, const std::nothrow_t&) noexcept {
  std::free(p);
}
void operator delete[](void* p, const std::nothrow_t&) noexcept {
  std::free(p);
}
void operator delete(void* p, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept {
  std::free(p);
}
