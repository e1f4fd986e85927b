/* fuzz_recording.c: libFuzzer harness for the recording readers, run by
 * scripts/fuzz.  The first byte picks the path: the CSV reader as it is
 * (its header finder, preamble, quotes and units included), the CSV reader
 * with the options a user gives (--units g, --rate, --skip N), or the
 * sound path (the bytes as a file that wc_recording_open reads: a WAV,
 * FLAC, ... by its magic, through libsndfile, else CSV). */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

#include "error.h"
#include "recording.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    wc_recording_t *r = NULL;
    if (size < 2)
        return 0;
    unsigned mode = data[0] % 3, arg = data[1];
    const char *text = (const char *) data + 2;
    size_t len = size - 2;
    if (mode == 0) {
        if (wc_recording_parse("fuzz.csv", text, len, NULL, WC_REC_SHA256, &r) == 0)
            wc_recording_free(r);
    } else if (mode == 1) {
        static const char *const units[] = {NULL, "g", "mm/s^2", "m", "V"};
        wc_rec_opts_t o = {NULL, 0, 0, units[arg % 5], arg & 8 ? 100 + arg : 0, arg % 4,
                           (arg & 16) != 0};
        if (wc_recording_parse("fuzz.csv", text, len, &o, 0, &r) == 0)
            wc_recording_free(r);
    } else {
        static char path[64];
        if (!path[0])
            snprintf(path, sizeof path, "/tmp/wcfit-fuzz-rec-%ld", (long) getpid());
        FILE *fp = fopen(path, "wb");
        if (!fp)
            return 0;
        fwrite(text, 1, len, fp);
        fclose(fp);
        const char *names[] = {"frame", "seat"};
        wc_rec_opts_t o = {arg & 1 ? names : NULL, arg & 1 ? 2 : 0, arg & 2 ? 9.81 : 0, NULL,
                           0, 0, 0};
        if (wc_recording_open(path, &o, WC_REC_SHA256, &r) == 0)
            wc_recording_free(r);
        wc_error_clear();
    }
    return 0;
}
