/* fuzz_recording.c: libFuzzer harness for the CSV recording reader.  Run
 * by scripts/fuzz. */
#include <stdint.h>

#include "recording.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    wc_recording_t *r = NULL;
    if (wc_recording_parse("fuzz.csv", (const char *) data, size, NULL, WC_REC_SHA256, &r) == 0)
        wc_recording_free(r);
    return 0;
}
