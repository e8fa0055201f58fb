# Sourced by tools/test.sh and tools/fuzz.sh: the sanitizers' run-time options, written once.
# A report aborts the process, so it fails the test or counts as the fuzzer's crash; the
# suppressions beside this file are for what is not ours.
# intercept_tls_get_addr=0: clang 14's interceptor misreads a dlopen'd library's thread-local
# block at page offset 16, and the leak check's tracer segfaults after a test has passed
# (Mesa's and LLVM's blocks land where the heap puts them; tests/sanitizer/dynamic_tls.sh).
# The blocks are still scanned, as heap reachable from each thread's DTV.
supp="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1:intercept_tls_get_addr=0"
export LSAN_OPTIONS="suppressions=$supp/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:suppressions=$supp/ubsan.supp"
export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:suppressions=$supp/tsan.supp"
unset supp
