// asan_throwing_new: the global operator new and delete of the sanitizer
// builds of the programs that test children with a memory bound
// (scenes/isolated_call.h): test_scenes and the mesh fuzz harness. Under
// AddressSanitizer a throwing operator new that the system refuses memory
// does not throw std::bad_alloc: it reports "allocator is out of memory" and
// ends the process (LLVM 14, asan_new_delete.cpp), where libstdc++'s throws;
// a mesh read that meets its bound relies on the throw. These replacements
// allocate with malloc (still ASan's, which with allocator_may_return_null=1
// returns null) and throw as the standard says. What is lost, in these
// programs only: ASan's check that new pairs with delete, not with free.
// The aligned forms stay ASan's.
#include <cstdlib>
#include <new>

namespace {

void* allocate(std::size_t size) {
  while (true) {
    if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
    const std::new_handler handler = std::get_new_handler();
    if (handler == nullptr) throw std::bad_alloc();
    handler();
  }
}

}  // namespace

void* operator new(std::size_t size) { return allocate(size); }
void* operator new[](std::size_t size) { return allocate(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept { return std::malloc(size == 0 ? 1 : size); }
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept { return std::malloc(size == 0 ? 1 : size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
