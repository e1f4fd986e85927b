/* sha256.h: SHA-256 (FIPS 180-4), for the identity of a resolved model in
 * sweep files.
 *
 * Threads: a context is one thread's; wc_sha256_buffer is pure. */
#ifndef WC_SHA256_H
#define WC_SHA256_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
    uint32_t h[8];       /* chaining state */
    uint64_t bytes;      /* message length so far, bytes */
    unsigned char buf[64]; /* partial block */
    size_t nbuf;         /* bytes in buf */
} wc_sha256_t;

void wc_sha256_init(wc_sha256_t *s);
void wc_sha256_update(wc_sha256_t *s, const void *data, size_t len);
/* Finishes and writes the digest as 64 lowercase hex digits and a NUL. */
void wc_sha256_hex(wc_sha256_t *s, char hex[65]);

/* The digest of data[len] in one call, as wc_sha256_hex writes it. */
void wc_sha256_buffer(const void *data, size_t len, char hex[65]);

#ifdef __cplusplus
}
#endif

#endif
