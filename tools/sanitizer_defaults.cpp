// Default options for the AddressSanitizer/UndefinedBehaviorSanitizer build
// (-DLOOPSCOPE_SANITIZE=ON), compiled into every executable of that build so a test,
// the loopscope binary a CLI test starts, or a program run by hand all behave alike
// without anyone setting ASAN_OPTIONS. Options given in the environment still win.

extern "C" {

// Any report is a failure: UBSan stops at the first finding, with a stack.
const char* __ubsan_default_options() { return "halt_on_error=1:print_stacktrace=1"; }

const char* __asan_default_options() {
  return "detect_leaks=1:strict_string_checks=1:check_initialization_order=1:"
         "detect_stack_use_after_return=1";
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
