// dtls_probe N LIBRARY: makes N allocations of 24 bytes, then loads LIBRARY with dlopen and
// touches its thread-local block, and prints that block's offset in its page. Exits 0, 1 if the
// library cannot be loaded, 2 for bad arguments. tests/sanitizer/dynamic_tls.sh runs it for N = 0,
// 1, ... under tools/sanitizers/options.sh: the leak check at exit must survive a
// block at page offset 16, where clang 14's __tls_get_addr interceptor misreads it (a tracer
// segfault).
#include <dlfcn.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: dtls_probe N LIBRARY\n");
    return 2;
  }
  // Kept until exit and reachable (an array has no destructor to run before the leak check), so
  // the leak check has nothing to report.
  static void* kept[1024];
  const long n = std::strtol(argv[1], nullptr, 10);
  if (n < 0 || n > 1024) {
    std::fprintf(stderr, "dtls_probe: N is 0 to 1024, not %s\n", argv[1]);
    return 2;
  }
  for (long i = 0; i < n; ++i) kept[i] = std::malloc(24);
  void* library = dlopen(argv[2], RTLD_NOW);
  if (library == nullptr) {
    std::fprintf(stderr, "dtls_probe: %s\n", dlerror());
    return 1;
  }
  auto address = reinterpret_cast<void* (*)()>(dlsym(library, "flyer_dtls_address"));
  if (address == nullptr) {
    std::fprintf(stderr, "dtls_probe: %s\n", dlerror());
    return 1;
  }
  std::printf("%ju\n",
              static_cast<std::uintmax_t>(reinterpret_cast<std::uintptr_t>(address()) % 4096));
  std::fflush(stdout);  // before the leak check at exit, which may abort
  return 0;
}
