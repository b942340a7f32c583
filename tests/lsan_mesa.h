// LeakSanitizer (the asan preset) reads this hook: Mesa's OSMesaMakeCurrent
// allocates a framebuffer record per context (~300 bytes) that
// OSMesaDestroyContext never frees. Not ours to fix; everything else is
// still checked. Include it in exactly one file of each test executable
// that draws (the hook is one definition per program).
#pragma once

extern "C" const char* __lsan_default_suppressions() { return "leak:libOSMesa.so\n"; }
