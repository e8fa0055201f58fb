// A shared library with thread-local storage, for dtls_probe: loaded with dlopen, as Mesa
// is, its TLS block is dynamic (malloc'd on first use through __tls_get_addr).
#include <cstdint>

/// 24 bytes: glibc allocates the block with malloc(24), in the same size class as the probe's
/// own malloc(24) calls, so the probe can move it along a page.
thread_local std::uint64_t flyer_dtls_value[3] = {1, 2, 3};

extern "C" void* flyer_dtls_address();
extern "C" void* flyer_dtls_address() {
  return &flyer_dtls_value[0];
}
