/* Test-only stand-in for Windows' bcryptprimitives.dll, which Wine 8.0 (Debian 12) lacks: Rust's
 * standard library (1.78 and later) imports ProcessPrng from it, which Windows 10 and later
 * provide. Built by scripts/build_fmus.sh next to the win64 test driver (out/driver/), where
 * Windows' DLL search finds it before the system directory; never shipped in an FMU. */
#include <windows.h>
#include <bcrypt.h>

__declspec(dllexport) BOOL WINAPI ProcessPrng(PBYTE data, SIZE_T len) {
    while (len > 0) {
        ULONG chunk = len > 0x40000000 ? 0x40000000 : (ULONG)len;
        if (BCryptGenRandom(NULL, data, chunk, BCRYPT_USE_SYSTEM_PREFERRED_RNG) != 0)
            return FALSE;
        data += chunk;
        len -= chunk;
    }
    return TRUE;
}
