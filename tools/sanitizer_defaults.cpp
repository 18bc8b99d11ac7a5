// Default options for the AddressSanitizer/UndefinedBehaviorSanitizer build
// (-DLOOPSCOPE_SANITIZE=ON), compiled into every executable of that build so a test,
// the loopscope binary a CLI test starts, or a program run by hand all behave alike
// without anyone setting ASAN_OPTIONS. Options given in the environment still win.

extern "C" {

// Any report is a failure: UBSan stops at the first finding, with a stack.
const char* __ubsan_default_options() { return "halt_on_error=1:print_stacktrace=1"; }

// intercept_tls_get_addr=0: up to LLVM 16 (Debian 12 has clang 14) the runtime's
// __tls_get_addr interceptor takes a dynamic TLS block whose address is 16 past a page
// boundary for one with glibc 2.19's header and records a bogus range read in front of
// it; LeakSanitizer's tracer then dies scanning that range at exit ("Tracer caught signal
// 11"), failing a test that had passed (google/sanitizers#1322). Since glibc 2.25 the
// malloc'd DTLS of dlopened libraries (Mesa's, the render module's) lands there by chance,
// so it struck a GL test now and then in CI, each time another. The cost: pointers held
// only in dynamic TLS are not scanned; our thread-locals are gone before the check runs
// (every thread is joined, and the main thread's are destroyed first in exit()).
const char* __asan_default_options() {
  return "detect_leaks=1:strict_string_checks=1:check_initialization_order=1:"
         "detect_stack_use_after_return=1:intercept_tls_get_addr=0";
}

// Leaks that are not ours and that we cannot free: Mesa's OSMesa keeps per-thread
// state allocated in OSMesaMakeCurrent (and llvmpipe's JIT its code) until exit.
// Anything else leaking fails the run.
const char* __lsan_default_suppressions() {
  return "leak:OSMesaMakeCurrent\n"
         "leak:libOSMesa.so\n"
         "leak:libgallium\n"
         "leak:libLLVM\n";
}

}  // extern "C"
