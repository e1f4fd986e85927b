/* fuzz_data.c: libFuzzer harness for the measured-data CSV reader.  Run by
 * scripts/fuzz. */
#include <stdint.h>

#include "data.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    wc_data_t *d = NULL;
    if (wc_data_parse("fuzz.csv", (const char *) data, size, &d) == 0)
        wc_data_free(d);
    return 0;
}
