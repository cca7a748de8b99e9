/* SPDX-License-Identifier: GPL-3.0-or-later */
/* encoding.h — content codings of buckled's answers (issue 13, item 5):
 * Accept-Encoding negotiation (RFC 9110 §12.5.3, with q-values) and gzip
 * (zlib, RFC 1952).
 *
 * Thread safety: pure functions. */
#ifndef BUCKLE_SERVER_ENCODING_H
#define BUCKLE_SERVER_ENCODING_H

#include <stddef.h>

enum bks_coding {
    BKS_IDENTITY,    /* send the bytes as they are                        */
    BKS_GZIP,        /* gzip preferred (identity acceptable too)          */
    BKS_GZIP_ONLY,   /* gzip, identity refused ("identity;q=0")           */
    BKS_UNACCEPTABLE /* neither is acceptable: 406                        */
};

/* Bodies shorter than this are sent uncompressed unless identity is
 * refused (BKS_GZIP_ONLY): gzip's 18-byte frame outweighs what it saves. */
#define BKS_GZIP_MIN 256

/* The coding for an Accept-Encoding field value (NULL: the field is
 * absent, anything goes): gzip when its q-value is positive and at least
 * that of identity, identity when acceptable (it is unless "identity;q=0",
 * or "*;q=0" without an identity entry), else gzip if acceptable
 * (BKS_GZIP_ONLY), else BKS_UNACCEPTABLE.  Unknown codings (br, zstd) are
 * ignored; "x-gzip" is gzip; a malformed q-value drops its element. */
enum bks_coding bks_coding_negotiate(const char *accept_encoding);

/* buf[0, len) gzip-compressed (malloc'd; *out_len), or NULL. */
char *bks_gzip(const char *buf, size_t len, size_t *out_len);

#endif
