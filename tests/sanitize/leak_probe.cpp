// Leaks one allocation on purpose. Built only in the sanitizer build, where the test
// `sanitize.LeakCheckReportsALeak` (tests/CMakeLists.txt) expects LeakSanitizer to report
// it: the leak check must stay on under the default options of tools/sanitizer_defaults.cpp,
// or the suite's "no leaks" would mean nothing.
#include <cstdio>
#include <cstdlib>

namespace {
void* volatile kept = nullptr;

[[gnu::noinline]] void allocate_and_forget_probe_block() {
  kept = std::malloc(4242);
  kept = nullptr;
}
}  // namespace

int main() {
  allocate_and_forget_probe_block();
  std::puts("leak probe: one block of 4242 bytes left unfreed");
  return 0;
}
