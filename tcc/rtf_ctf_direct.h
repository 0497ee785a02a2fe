/* rtf_ctf_direct.h - a direct CTF 1.8 packet reader for the traces rtframe writes
 * itself (internal to tcc: trace_reader.c is its only user).
 *
 * rtf__ctf_direct_read() decodes the CTF traces at paths[0..n) without
 * libbabeltrace2, when every one of them has the shape LTTng-UST gives rtframe's own
 * channel: little-endian packetized metadata, the usual packet header and packet
 * context, the compact or large event header, an event context and event payloads
 * made of byte-aligned integers (8 to 64 bits), integer arrays and sequences, and
 * strings, a 1 GHz clock, no discarded events and no lost packets. Events are
 * delivered to the sink in time order across all streams of all the traces (ties in
 * stream order), with the same field names libbabeltrace2 gives (a leading '_' of
 * the metadata dropped).
 *
 * Guarantees: it returns RTF__CTF_NOT_MINE, having delivered nothing the caller
 * must keep, whenever the metadata, or a well-formed stream, is not what it knows
 * to decode exactly (other providers or layouts, discarded events, lost packets,
 * several streams in one file, metadata it cannot parse, truncated or not): the
 * caller then reads with libbabeltrace2, the reference, whose verdict stands.
 * Once the metadata is its own, a stream whose framing no CTF reader can decode
 * (a packet's magic, uuid or stream id not the metadata's, sizes past the file or
 * the packet, an event id the metadata lacks, an event that runs past its packet's
 * content) gives RTF__CTF_CORRUPT, with the first such place in why ("FILE: packet
 * at byte N: what"): libbabeltrace2 2.0 refuses those too, but spins for minutes on
 * some of them, so it is not asked. Every stream is read to its end before a
 * decline is acted on, so a corruption anywhere is found first. Everything read
 * from a file is bounds-checked before it is used; files are mapped read-only.
 * 0 means every event of every stream was delivered; a negative value is the sink's
 * own error (or -ENOMEM), returned as is.
 */
#ifndef RTF_CTF_DIRECT_H
#define RTF_CTF_DIRECT_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#define RTF__CTF_NOT_MINE 1
#define RTF__CTF_CORRUPT 2

enum rtf__ctf_kind { RTF__CTF_INT, RTF__CTF_STRING, RTF__CTF_ARRAY, RTF__CTF_SEQ };

struct rtf__ctf_field {
	char name[64];          /* without the metadata's leading '_' */
	enum rtf__ctf_kind kind;
	bool is_signed;
	unsigned size, align;   /* bits (of one element for arrays) */
	unsigned len;           /* elements of an array */
	int len_field;          /* a sequence's length: index of an earlier field */
};

/* What the sink is told about an event class before its first event. */
struct rtf__ctf_class {
	const char *name;
	unsigned n_fields;
	const struct rtf__ctf_field *fields;
};

/* One decoded value per payload field. */
struct rtf__ctf_value {
	int64_t i;              /* integers */
	const char *s;          /* strings: NUL-terminated, inside the mapped file */
	const unsigned char *arr; /* arrays and sequences of integers: n elements of */
	uint64_t n;             /* elem bytes each, little-endian, inside the file */
	unsigned elem;
};

struct rtf__ctf_sink {
	void *data;
	/* once per event class, before its first event: returns the sink's handle for
	 * it, or NULL with *err set (<0) to stop */
	void *(*on_class)(void *data, const struct rtf__ctf_class *c, int *err);
	/* every event: vpid from the vpid context, else the trace's env vpid, else -1 */
	int (*on_event)(void *data, void *cls, int64_t vpid, const struct rtf__ctf_value *v);
};

int rtf__ctf_direct_read(const char *const *paths, unsigned n, const struct rtf__ctf_sink *sink,
			 char *why, size_t why_len);

/* rtf_trace_read_ex() with the reader chosen (for the tests that compare them):
 * AUTO is what rtf_trace_read_ex() does (direct when it takes the trace, else
 * libbabeltrace2), BT2 only libbabeltrace2, DIRECT only the direct reader
 * (RTF__CTF_NOT_MINE when it does not take the trace); pick as in
 * rtf_trace_read_pick (NULL: the only run). */
enum { RTF__TRACE_AUTO, RTF__TRACE_BT2, RTF__TRACE_DIRECT };
struct rtf_recset;
struct rtf_trace_info;
struct rtf_trace_pick;
struct rtf_diag;
int rtf__trace_read_how(const char *dir, int how, struct rtf_recset *rs,
			struct rtf_trace_info *info, const struct rtf_trace_pick *pick,
			struct rtf_diag *diag);

#endif
