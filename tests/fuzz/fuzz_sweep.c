/* fuzz_sweep.c: libFuzzer harness for the sweep file reader (what merge and
 * sweep --resume read), and the identity comparison.  Run by scripts/fuzz. */
#include <stdint.h>

#include "sweepfile.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    wc_sweepfile_t f;
    if (wc_sweepfile_parse("fuzz.csv", (const char *) data, size, &f) == 0) {
        wc_sweepfile_same("a", f.identity, "b", f.identity);
        wc_sweepfile_clear(&f);
    }
    return 0;
}
