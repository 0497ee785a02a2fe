/* ctf_direct.c - decoding the CTF traces rtframe writes itself, without
 * libbabeltrace2 (see rtf_ctf_direct.h for what it accepts and guarantees).
 *
 * Three steps: (1) the metadata of each trace is unpacked (packetized, little-endian)
 * and parsed: type aliases, trace, env, clock, named structs, events and streams;
 * anything outside the subset LTTng-UST writes for rtframe's channel gives
 * RTF__CTF_NOT_MINE. (2) every data stream file is mapped and read packet by packet:
 * packet header (magic, the trace's uuid, stream id), packet context (sizes, begin
 * timestamp, discarded-event counter, sequence number); every size is checked
 * against the file before it is used. (3) a merge over the streams delivers the
 * events in time order: each stream's next event header is decoded (timestamps
 * of 27 or 32 bits extended to 64 as CTF says), the earliest is decoded in full
 * and handed to the sink.
 *
 * Why: libbabeltrace2's graph (messages, reference-counted fields, a muxer) costs
 * several times the decoding itself; a trace of our own provider and channel has a
 * layout known in advance, so this reads it at memory speed. libbabeltrace2 stays
 * the reader for everything else and the reference (tests/test_trace.c checks
 * both give the same records on every trace the tests make).
 */
#include "rtf_ctf_direct.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#define NOT_MINE RTF__CTF_NOT_MINE
#define CORRUPT RTF__CTF_CORRUPT
#define MAX_FIELDS 64
#define MAX_ALIASES 64
#define MAX_STRUCTS 16
#define MAX_STREAM_CLASSES 16
#define MAX_EVENT_ID 4096
#define MD_MAGIC 0x75D11D57u
#define MD_HEADER 37
#define PKT_MAGIC 0xC1FC1FC1u

#if !defined(__BYTE_ORDER__) || __BYTE_ORDER__ != __ORDER_LITTLE_ENDIAN__
#define HOST_LE 0
#else
#define HOST_LE 1
#endif

/* ---- metadata: tokens --------------------------------------------------------- */

struct tok {
	const char *p;
	unsigned len;
};

struct toks {
	struct tok *t;
	size_t n, cap;
};

static int tokenize(const char *s, size_t len, struct toks *out)
{
	const char *e = s + len;
	while (s < e) {
		if (*s == ' ' || *s == '\t' || *s == '\n' || *s == '\r') {
			s++;
			continue;
		}
		if (s + 1 < e && s[0] == '/' && s[1] == '*') {
			const char *c = s + 2;
			while (c + 1 < e && !(c[0] == '*' && c[1] == '/'))
				c++;
			if (c + 1 >= e)
				return NOT_MINE;
			s = c + 2;
			continue;
		}
		if (s + 1 < e && s[0] == '/' && s[1] == '/') {
			while (s < e && *s != '\n')
				s++;
			continue;
		}
		const char *b = s;
		if ((*s >= 'a' && *s <= 'z') || (*s >= 'A' && *s <= 'Z') || *s == '_' ||
		    (*s >= '0' && *s <= '9')) {
			while (s < e && ((*s >= 'a' && *s <= 'z') || (*s >= 'A' && *s <= 'Z') ||
					 *s == '_' || (*s >= '0' && *s <= '9')))
				s++;
		} else if (*s == '"') {
			s++;
			while (s < e && *s != '"' && *s != '\n')
				s += *s == '\\' ? 2 : 1;
			if (s >= e || *s != '"')
				return NOT_MINE;
			s++;
		} else if (s + 1 < e && s[0] == ':' && s[1] == '=') {
			s += 2;
		} else if (s + 2 < e && s[0] == '.' && s[1] == '.' && s[2] == '.') {
			s += 3;
		} else if (strchr("{}[]<>();=:,.-+", *s)) {
			s++;
		} else {
			return NOT_MINE;
		}
		if (out->n == out->cap) {
			size_t c = out->cap ? out->cap * 2 : 1024;
			struct tok *t = realloc(out->t, c * sizeof(*t));
			if (!t)
				return -ENOMEM;
			out->t = t;
			out->cap = c;
		}
		out->t[out->n++] = (struct tok){ b, (unsigned)(s - b) };
	}
	return 0;
}

/* ---- metadata: model ---------------------------------------------------------- */

struct alias {
	char name[64];
	struct rtf__ctf_field f;
};

struct nstruct {
	char name[64];
	size_t b, e;            /* body tokens [b, e) */
	unsigned align;
};

struct evclass {
	char name[128];
	bool named, has_id, has_stream;
	uint64_t id, stream_id;
	unsigned n_fields;
	struct rtf__ctf_field fields[MAX_FIELDS];
	void *handle;           /* the sink's */
	bool classified;
};

struct sclass {
	bool used;
	uint64_t id;
	bool large;             /* event_header_large, else _compact */
	unsigned n_pctx, n_ectx;
	struct rtf__ctf_field pctx[MAX_FIELDS], ectx[MAX_FIELDS];
	int ectx_vpid;          /* index in ectx, -1 none */
	struct evclass **by_id; /* [MAX_EVENT_ID] */
	/* aliases of the event header's integers */
	struct rtf__ctf_field h_id, h_ts, h_xid, h_xts;
};

/* What the streams of one read came to, beyond "decoded": the first corruption
 * found (why), and whether a stream holds something well-formed that the direct
 * reader leaves to libbabeltrace2 (declined: discarded events, lost packets,
 * several streams in one file), which is only acted on once every stream has been
 * read to its end, so that a corruption anywhere is still found first. */
struct verdict {
	char why[400];
	bool declined;
};

struct trace {
	const char *path;
	struct toks tk;
	char *text;
	char seq_len[64];       /* a sequence's length name, while parsing it */
	size_t pos;             /* parser position */
	bool bad;
	struct alias aliases[MAX_ALIASES];
	unsigned n_aliases;
	struct nstruct structs[MAX_STRUCTS];
	unsigned n_structs;
	unsigned char uuid[16];
	bool has_uuid, le, seen_trace;
	unsigned n_hdr;
	struct rtf__ctf_field hdr[MAX_FIELDS];
	int64_t env_vpid;
	uint64_t freq;
	int64_t offset_s, offset;
	int64_t clock_ns;       /* offset of the clock from its origin, ns */
	struct sclass sc[MAX_STREAM_CLASSES];
	struct evclass **ev;
	unsigned n_ev, cap_ev;
	struct verdict *v;      /* shared by the traces of one read */
};

static bool tok_is(const struct trace *t, size_t i, const char *s)
{
	return i < t->tk.n && t->tk.t[i].len == strlen(s) && memcmp(t->tk.t[i].p, s, t->tk.t[i].len) == 0;
}

static bool is(struct trace *t, const char *s)
{
	return tok_is(t, t->pos, s);
}

static bool accept(struct trace *t, const char *s)
{
	if (!is(t, s))
		return false;
	t->pos++;
	return true;
}

static void expect(struct trace *t, const char *s)
{
	if (!accept(t, s))
		t->bad = true;
}

static bool is_ident(const struct tok *k)
{
	return k->len > 0 && ((k->p[0] >= 'a' && k->p[0] <= 'z') || (k->p[0] >= 'A' && k->p[0] <= 'Z') ||
			      k->p[0] == '_');
}

static bool tok_copy(const struct tok *k, char *buf, size_t len)
{
	if (k->len + 1 > len)
		return false;
	memcpy(buf, k->p, k->len);
	buf[k->len] = '\0';
	return true;
}

/* An unsigned or negative decimal/hex number token (with a leading '-' token). */
static bool number(struct trace *t, int64_t *v)
{
	bool neg = accept(t, "-");
	if (t->pos >= t->tk.n)
		return false;
	const struct tok *k = &t->tk.t[t->pos];
	char buf[32];
	if (!tok_copy(k, buf, sizeof(buf)) || buf[0] < '0' || buf[0] > '9')
		return false;
	char *end;
	errno = 0;
	unsigned long long u = strtoull(buf, &end, 0);
	if (*end || errno || u > (unsigned long long)INT64_MAX)
		return false;
	t->pos++;
	*v = neg ? -(int64_t)u : (int64_t)u;
	return true;
}

/* A dotted key ("packet.header") into buf. */
static bool key(struct trace *t, char *buf, size_t len)
{
	size_t used = 0;
	buf[0] = '\0';
	for (;;) {
		if (t->pos >= t->tk.n || !is_ident(&t->tk.t[t->pos]))
			return false;
		const struct tok *k = &t->tk.t[t->pos++];
		if (used + k->len + 2 > len)
			return false;
		memcpy(buf + used, k->p, k->len);
		used += k->len;
		buf[used] = '\0';
		if (!accept(t, "."))
			return true;
		buf[used++] = '.';
	}
}

static const struct alias *find_alias(const struct trace *t, const char *name)
{
	for (unsigned i = 0; i < t->n_aliases; i++)
		if (strcmp(t->aliases[i].name, name) == 0)
			return &t->aliases[i];
	return NULL;
}

/* integer { size = ..; align = ..; signed = ..; encoding/base/map/byte_order } */
static void integer_attrs(struct trace *t, struct rtf__ctf_field *f)
{
	memset(f, 0, sizeof(*f));
	f->kind = RTF__CTF_INT;
	f->align = 8;
	bool has_size = false, has_align = false;
	expect(t, "{");
	while (!t->bad && !accept(t, "}")) {
		char k[64];
		if (!key(t, k, sizeof(k))) {
			t->bad = true;
			return;
		}
		expect(t, "=");
		int64_t v = 0;
		if (strcmp(k, "size") == 0) {
			has_size = number(t, &v) && v >= 1 && v <= 64;
			f->size = (unsigned)v;
		} else if (strcmp(k, "align") == 0) {
			has_align = number(t, &v) && v >= 1 && v <= 4096 && (v & (v - 1)) == 0;
			f->align = (unsigned)v;
		} else if (strcmp(k, "signed") == 0) {
			if (accept(t, "true") || accept(t, "TRUE"))
				f->is_signed = true;
			else if (!accept(t, "false") && !accept(t, "FALSE")) {
				if (!number(t, &v) || (v != 0 && v != 1))
					t->bad = true;
				f->is_signed = v == 1;
			}
		} else if (strcmp(k, "byte_order") == 0) {
			if (!accept(t, "le") && !accept(t, "native"))
				t->bad = true; /* be / network: not ours */
		} else if (strcmp(k, "encoding") == 0 || strcmp(k, "base") == 0 ||
			   strcmp(k, "map") == 0) {
			while (t->pos < t->tk.n && !is(t, ";"))
				t->pos++;
		} else {
			t->bad = true;
		}
		expect(t, ";");
	}
	if (!has_size || !has_align)
		t->bad = true;
}

/* One field declaration of a struct body; false at the closing brace. */
static bool field_decl(struct trace *t, struct rtf__ctf_field *f)
{
	if (accept(t, "}"))
		return false;
	memset(f, 0, sizeof(*f));
	if (accept(t, "integer")) {
		integer_attrs(t, f);
	} else if (accept(t, "string")) {
		f->kind = RTF__CTF_STRING;
		f->size = 8;
		f->align = 8;
		if (accept(t, "{")) {
			while (!t->bad && !accept(t, "}")) {
				char k[64];
				if (!key(t, k, sizeof(k)) || strcmp(k, "encoding") != 0) {
					t->bad = true;
					break;
				}
				expect(t, "=");
				t->pos++;
				expect(t, ";");
			}
		}
	} else {
		/* alias words, then the field name */
		size_t b = t->pos;
		while (t->pos < t->tk.n && is_ident(&t->tk.t[t->pos]))
			t->pos++;
		if (t->pos - b < 2) {
			t->bad = true;
			return false;
		}
		char name[64] = "";
		size_t used = 0;
		for (size_t i = b; i + 1 < t->pos; i++) {
			const struct tok *k = &t->tk.t[i];
			if (used + k->len + 2 > sizeof(name)) {
				t->bad = true;
				return false;
			}
			if (used)
				name[used++] = ' ';
			memcpy(name + used, k->p, k->len);
			used += k->len;
			name[used] = '\0';
		}
		const struct alias *a = find_alias(t, name);
		if (!a) {
			t->bad = true; /* struct, enum, variant, float ...: not ours */
			return false;
		}
		*f = a->f;
		t->pos--;
	}
	if (t->bad || t->pos >= t->tk.n || !is_ident(&t->tk.t[t->pos])) {
		t->bad = true;
		return false;
	}
	const struct tok *nm = &t->tk.t[t->pos++];
	struct tok stripped = *nm;
	if (stripped.len > 1 && stripped.p[0] == '_') {
		stripped.p++;
		stripped.len--;
	}
	if (!tok_copy(&stripped, f->name, sizeof(f->name))) {
		t->bad = true;
		return false;
	}
	f->len_field = -1;
	if (accept(t, "[")) {
		int64_t n;
		if (f->kind != RTF__CTF_INT) {
			t->bad = true; /* arrays of strings */
			return false;
		}
		if (t->pos < t->tk.n && is_ident(&t->tk.t[t->pos])) {
			/* a sequence: the length field's name, resolved by fields_body */
			struct tok ln = t->tk.t[t->pos++];
			if (ln.len > 1 && ln.p[0] == '_')
				ln.p++, ln.len--;
			if (!tok_copy(&ln, t->seq_len, sizeof(t->seq_len))) {
				t->bad = true;
				return false;
			}
			f->kind = RTF__CTF_SEQ;
		} else if (!number(t, &n) || n < 0 || n > 65536) {
			t->bad = true;
			return false;
		} else {
			f->kind = RTF__CTF_ARRAY;
			f->len = (unsigned)n;
		}
		expect(t, "]");
	}
	expect(t, ";");
	/* integers wider than a byte must be byte-aligned and whole bytes (the fast
	 * path); the event headers' bit fields are handled on their own */
	if (f->kind != RTF__CTF_STRING && (f->align % 8 || f->size % 8 || f->size > 64))
		t->bad = true;
	return !t->bad;
}

static int find_field(const struct rtf__ctf_field *fs, unsigned n, const char *name)
{
	for (unsigned i = 0; i < n; i++)
		if (strcmp(fs[i].name, name) == 0)
			return (int)i;
	return -1;
}

static unsigned fields_body(struct trace *t, struct rtf__ctf_field *fs)
{
	unsigned n = 0;
	expect(t, "{");
	struct rtf__ctf_field f;
	while (!t->bad && field_decl(t, &f)) {
		if (n >= MAX_FIELDS) {
			t->bad = true;
			break;
		}
		if (f.kind == RTF__CTF_SEQ) {
			f.len_field = find_field(fs, n, t->seq_len);
			if (f.len_field < 0 || fs[f.len_field].kind != RTF__CTF_INT ||
			    fs[f.len_field].is_signed) {
				t->bad = true;
				break;
			}
		}
		fs[n++] = f;
	}
	return n;
}

/* "struct NAME" in a stream block -> the named struct. */
static const struct nstruct *named_struct(struct trace *t)
{
	expect(t, "struct");
	if (t->bad || t->pos >= t->tk.n)
		return NULL;
	char name[64];
	if (!tok_copy(&t->tk.t[t->pos++], name, sizeof(name)))
		return NULL;
	for (unsigned i = 0; i < t->n_structs; i++)
		if (strcmp(t->structs[i].name, name) == 0)
			return &t->structs[i];
	return NULL;
}

static const char hdr_compact[] =
	"{ enum : uint5_t { compact = 0 ... 30, extended = 31 } id; variant <id> { struct { "
	"uint27_clock_monotonic_t timestamp; } compact; struct { uint32_t id; "
	"uint64_clock_monotonic_t timestamp; } extended; } v; }";
static const char hdr_large[] =
	"{ enum : uint16_t { compact = 0 ... 65534, extended = 65535 } id; variant <id> { struct { "
	"uint32_clock_monotonic_t timestamp; } compact; struct { uint32_t id; "
	"uint64_clock_monotonic_t timestamp; } extended; } v; }";

static bool same_tokens(const struct trace *t, const struct nstruct *s, const char *canon)
{
	struct toks c = { 0 };
	bool same = tokenize(canon, strlen(canon), &c) == 0 && c.n == s->e - s->b;
	for (size_t i = 0; same && i < c.n; i++)
		same = c.t[i].len == t->tk.t[s->b + i].len &&
		       memcmp(c.t[i].p, t->tk.t[s->b + i].p, c.t[i].len) == 0;
	free(c.t);
	return same;
}

static bool alias_int(const struct trace *t, const char *name, unsigned size, struct rtf__ctf_field *f)
{
	const struct alias *a = find_alias(t, name);
	if (!a || a->f.kind != RTF__CTF_INT || a->f.size != size || a->f.is_signed)
		return false;
	*f = a->f;
	return true;
}

static void stream_block(struct trace *t)
{
	struct sclass tmp;
	memset(&tmp, 0, sizeof(tmp));
	tmp.ectx_vpid = -1;
	bool has_id = false, has_hdr = false, has_pctx = false;
	expect(t, "{");
	while (!t->bad && !accept(t, "}")) {
		char k[64];
		if (!key(t, k, sizeof(k))) {
			t->bad = true;
			return;
		}
		if (strcmp(k, "id") == 0) {
			int64_t v;
			expect(t, "=");
			has_id = number(t, &v) && v >= 0;
			tmp.id = (uint64_t)v;
			if (!has_id)
				t->bad = true;
		} else if (strcmp(k, "event.header") == 0 || strcmp(k, "packet.context") == 0) {
			expect(t, ":=");
			const struct nstruct *s = named_struct(t);
			if (!s) {
				t->bad = true;
				return;
			}
			if (k[0] == 'e') {
				has_hdr = true;
				if (strcmp(s->name, "event_header_large") == 0 && same_tokens(t, s, hdr_large) &&
				    s->align == 8 && alias_int(t, "uint16_t", 16, &tmp.h_id) &&
				    alias_int(t, "uint32_clock_monotonic_t", 32, &tmp.h_ts))
					tmp.large = true;
				else if (!(strcmp(s->name, "event_header_compact") == 0 &&
					   same_tokens(t, s, hdr_compact) && s->align == 8 &&
					   alias_int(t, "uint5_t", 5, &tmp.h_id) &&
					   alias_int(t, "uint27_clock_monotonic_t", 27, &tmp.h_ts) &&
					   tmp.h_id.align == 1 && tmp.h_ts.align == 1))
					t->bad = true;
				if (!alias_int(t, "uint32_t", 32, &tmp.h_xid) ||
				    !alias_int(t, "uint64_clock_monotonic_t", 64, &tmp.h_xts))
					t->bad = true;
				if (tmp.large && (tmp.h_id.align % 8 || tmp.h_ts.align % 8))
					t->bad = true;
				if (tmp.h_xid.align % 8 || tmp.h_xts.align % 8)
					t->bad = true;
			} else {
				has_pctx = true;
				size_t save = t->pos;
				t->pos = s->b;
				tmp.n_pctx = fields_body(t, tmp.pctx);
				t->pos = save;
			}
		} else if (strcmp(k, "event.context") == 0) {
			expect(t, ":=");
			expect(t, "struct");
			tmp.n_ectx = fields_body(t, tmp.ectx);
			tmp.ectx_vpid = find_field(tmp.ectx, tmp.n_ectx, "vpid");
			if (tmp.ectx_vpid >= 0 && tmp.ectx[tmp.ectx_vpid].kind != RTF__CTF_INT)
				t->bad = true;
		} else {
			t->bad = true;
		}
		expect(t, ";");
	}
	expect(t, ";");
	if (!has_id || !has_hdr || !has_pctx || tmp.id >= MAX_STREAM_CLASSES || t->sc[tmp.id].used ||
	    find_field(tmp.pctx, tmp.n_pctx, "content_size") < 0 ||
	    find_field(tmp.pctx, tmp.n_pctx, "packet_size") < 0 ||
	    find_field(tmp.pctx, tmp.n_pctx, "timestamp_begin") < 0) {
		t->bad = true;
		return;
	}
	tmp.used = true;
	t->sc[tmp.id] = tmp;
}

static void event_block(struct trace *t)
{
	struct evclass *ev = calloc(1, sizeof(*ev));
	if (!ev) {
		t->bad = true;
		return;
	}
	expect(t, "{");
	bool has_fields = false;
	while (!t->bad && !accept(t, "}")) {
		char k[64];
		if (!key(t, k, sizeof(k))) {
			t->bad = true;
			break;
		}
		if (strcmp(k, "fields") == 0) {
			expect(t, ":=");
			expect(t, "struct");
			ev->n_fields = fields_body(t, ev->fields);
			has_fields = true;
		} else {
			expect(t, "=");
			int64_t v = 0;
			if (strcmp(k, "name") == 0) {
				const struct tok *nm = t->pos < t->tk.n ? &t->tk.t[t->pos++] : NULL;
				if (!nm || nm->len < 2 || nm->p[0] != '"' || nm->len - 2 >= sizeof(ev->name) ||
				    memchr(nm->p + 1, '\\', nm->len - 2))
					t->bad = true;
				else {
					memcpy(ev->name, nm->p + 1, nm->len - 2);
					ev->name[nm->len - 2] = '\0';
					ev->named = true;
				}
			} else if (strcmp(k, "id") == 0) {
				ev->has_id = number(t, &v) && v >= 0 && v < MAX_EVENT_ID;
				ev->id = (uint64_t)v;
				t->bad |= !ev->has_id;
			} else if (strcmp(k, "stream_id") == 0) {
				ev->has_stream = number(t, &v) && v >= 0 && v < MAX_STREAM_CLASSES;
				ev->stream_id = (uint64_t)v;
				t->bad |= !ev->has_stream;
			} else if (strcmp(k, "loglevel") == 0 || strcmp(k, "model.emf.uri") == 0) {
				t->pos++;
			} else {
				t->bad = true; /* an event context, ... */
			}
		}
		expect(t, ";");
	}
	expect(t, ";");
	if (t->bad || !ev->named || !ev->has_id || !has_fields) {
		free(ev);
		t->bad = true;
		return;
	}
	if (t->n_ev == t->cap_ev) {
		unsigned c = t->cap_ev ? t->cap_ev * 2 : 16;
		struct evclass **n = realloc(t->ev, c * sizeof(*n));
		if (!n) {
			free(ev);
			t->bad = true;
			return;
		}
		t->ev = n;
		t->cap_ev = c;
	}
	t->ev[t->n_ev++] = ev;
}

/* trace / env / clock / callsite: simple assignments, plus packet.header. */
static void assign_block(struct trace *t, const char *what)
{
	expect(t, "{");
	while (!t->bad && !accept(t, "}")) {
		char k[64];
		if (!key(t, k, sizeof(k))) {
			t->bad = true;
			return;
		}
		if (strcmp(what, "trace") == 0 && strcmp(k, "packet.header") == 0) {
			expect(t, ":=");
			expect(t, "struct");
			t->n_hdr = fields_body(t, t->hdr);
			expect(t, ";");
			continue;
		}
		expect(t, "=");
		if (t->pos >= t->tk.n) {
			t->bad = true;
			return;
		}
		const struct tok *v = &t->tk.t[t->pos];
		int64_t num = 0;
		bool is_num = false;
		if (v->p[0] == '-' || (v->p[0] >= '0' && v->p[0] <= '9')) {
			is_num = number(t, &num);
			if (!is_num) {
				t->bad = true;
				return;
			}
		} else {
			t->pos++;
		}
		if (strcmp(what, "trace") == 0) {
			if (strcmp(k, "major") == 0)
				t->bad |= !is_num || num != 1;
			else if (strcmp(k, "minor") == 0)
				t->bad |= !is_num || num != 8;
			else if (strcmp(k, "byte_order") == 0)
				t->le = v->len == 2 && memcmp(v->p, "le", 2) == 0;
			else if (strcmp(k, "uuid") == 0) {
				/* "xxxxxxxx-xxxx-xxxx-xxxx-xxxxxxxxxxxx" */
				unsigned n = 0;
				for (unsigned i = 1; v->len == 38 && i + 1 < v->len && n < 32; i++) {
					char c = v->p[i];
					if (c == '-')
						continue;
					int d = c >= '0' && c <= '9' ? c - '0'
						: c >= 'a' && c <= 'f' ? c - 'a' + 10
						: c >= 'A' && c <= 'F' ? c - 'A' + 10
								       : -1;
					if (d < 0)
						break;
					t->uuid[n / 2] = (unsigned char)(n % 2 ? t->uuid[n / 2] | d : d << 4);
					n++;
				}
				t->has_uuid = n == 32;
				t->bad |= !t->has_uuid;
			} else {
				t->bad = true;
			}
		} else if (strcmp(what, "env") == 0) {
			if (strcmp(k, "vpid") == 0 && is_num)
				t->env_vpid = num;
		} else if (strcmp(what, "clock") == 0) {
			if (strcmp(k, "freq") == 0)
				t->freq = is_num && num > 0 ? (uint64_t)num : 0;
			else if (strcmp(k, "offset_s") == 0)
				t->offset_s = num, t->bad |= !is_num;
			else if (strcmp(k, "offset") == 0)
				t->offset = num, t->bad |= !is_num;
		}
		expect(t, ";");
	}
	expect(t, ";");
}

static void parse_metadata(struct trace *t)
{
	unsigned n_clocks = 0;
	t->env_vpid = -1;
	while (!t->bad && t->pos < t->tk.n) {
		if (accept(t, "typealias")) {
			if (t->n_aliases >= MAX_ALIASES || !accept(t, "integer")) {
				t->bad = true;
				return;
			}
			struct alias *a = &t->aliases[t->n_aliases];
			integer_attrs(t, &a->f);
			expect(t, ":=");
			size_t used = 0;
			a->name[0] = '\0';
			while (!t->bad && t->pos < t->tk.n && !is(t, ";")) {
				const struct tok *k = &t->tk.t[t->pos++];
				if (!is_ident(k) || used + k->len + 2 > sizeof(a->name)) {
					t->bad = true;
					return;
				}
				if (used)
					a->name[used++] = ' ';
				memcpy(a->name + used, k->p, k->len);
				used += k->len;
				a->name[used] = '\0';
			}
			expect(t, ";");
			if (find_alias(t, a->name))
				t->bad = true;
			t->n_aliases++;
		} else if (accept(t, "trace")) {
			if (t->seen_trace)
				t->bad = true;
			t->seen_trace = true;
			assign_block(t, "trace");
		} else if (accept(t, "env")) {
			assign_block(t, "env");
		} else if (accept(t, "clock")) {
			n_clocks++;
			assign_block(t, "clock");
		} else if (accept(t, "callsite")) {
			assign_block(t, "callsite");
		} else if (accept(t, "event")) {
			event_block(t);
		} else if (accept(t, "stream")) {
			stream_block(t);
		} else if (accept(t, "struct")) {
			if (t->n_structs >= MAX_STRUCTS || t->pos >= t->tk.n) {
				t->bad = true;
				return;
			}
			struct nstruct *s = &t->structs[t->n_structs++];
			if (!tok_copy(&t->tk.t[t->pos++], s->name, sizeof(s->name)) || !is(t, "{")) {
				t->bad = true;
				return;
			}
			s->b = t->pos;
			int depth = 0;
			do {
				if (is(t, "{"))
					depth++;
				else if (is(t, "}"))
					depth--;
				t->pos++;
			} while (depth > 0 && t->pos < t->tk.n);
			s->e = t->pos;
			s->align = 8;
			if (accept(t, "align")) {
				int64_t v = 0;
				expect(t, "(");
				if (!number(t, &v) || v < 1 || v > 4096)
					t->bad = true;
				s->align = (unsigned)v;
				expect(t, ")");
			}
			expect(t, ";");
		} else {
			t->bad = true;
		}
	}
	/* what the decoder relies on */
	if (t->bad || !t->seen_trace || !t->le || !t->has_uuid || n_clocks != 1 || t->freq != 1000000000u)
		t->bad = true;
	if (!t->bad && (__builtin_mul_overflow(t->offset_s, (int64_t)1000000000, &t->clock_ns) ||
			__builtin_add_overflow(t->clock_ns, t->offset, &t->clock_ns)))
		t->bad = true;
	if (!t->bad && (find_field(t->hdr, t->n_hdr, "magic") != 0 ||
			find_field(t->hdr, t->n_hdr, "uuid") < 0 ||
			find_field(t->hdr, t->n_hdr, "stream_id") < 0))
		t->bad = true;
	for (unsigned i = 0; !t->bad && i < t->n_ev; i++) {
		struct evclass *ev = t->ev[i];
		uint64_t s = ev->has_stream ? ev->stream_id : 0;
		struct sclass *sc = &t->sc[s];
		if (!sc->used) {
			t->bad = true;
			break;
		}
		if (!sc->by_id && !(sc->by_id = calloc(MAX_EVENT_ID, sizeof(*sc->by_id)))) {
			t->bad = true;
			break;
		}
		if (sc->by_id[ev->id]) {
			t->bad = true;
			break;
		}
		sc->by_id[ev->id] = ev;
	}
}

/* Unpack the metadata file (packetized, little-endian) into text. */
static int read_metadata(struct trace *t)
{
	char path[PATH_MAX];
	if (snprintf(path, sizeof(path), "%s/metadata", t->path) >= (int)sizeof(path))
		return NOT_MINE;
	int fd = open(path, O_RDONLY | O_CLOEXEC);
	if (fd < 0)
		return NOT_MINE;
	struct stat st;
	if (fstat(fd, &st) != 0 || st.st_size < MD_HEADER || st.st_size > (64 << 20)) {
		close(fd);
		return NOT_MINE;
	}
	size_t size = (size_t)st.st_size;
	unsigned char *raw = malloc(size);
	t->text = malloc(size + 1);
	size_t got = 0;
	while (raw && t->text && got < size) {
		ssize_t k = read(fd, raw + got, size - got);
		if (k <= 0)
			break;
		got += (size_t)k;
	}
	close(fd);
	if (!raw || !t->text || got != size) {
		free(raw);
		return raw && t->text ? NOT_MINE : -ENOMEM;
	}
	size_t off = 0, tl = 0;
	int rc = 0;
	while (off < size) {
		uint32_t magic, content, packet;
		if (size - off < MD_HEADER) {
			rc = NOT_MINE;
			break;
		}
		memcpy(&magic, raw + off, 4);
		memcpy(&content, raw + off + 24, 4);
		memcpy(&packet, raw + off + 28, 4);
		/* compression / encryption / checksum schemes: byte 32.. must be 0 */
		if (!HOST_LE || magic != MD_MAGIC || packet % 8 || content % 8 || packet / 8 < MD_HEADER ||
		    content > packet || content / 8 < MD_HEADER || packet / 8 > size - off ||
		    raw[off + 32] || raw[off + 33] || raw[off + 34]) {
			rc = NOT_MINE;
			break;
		}
		memcpy(t->text + tl, raw + off + MD_HEADER, content / 8 - MD_HEADER);
		tl += content / 8 - MD_HEADER;
		off += packet / 8;
	}
	free(raw);
	if (rc)
		return rc;
	t->text[tl] = '\0';
	if (memchr(t->text, '\0', tl))
		return NOT_MINE;
	rc = tokenize(t->text, tl, &t->tk);
	if (rc)
		return rc;
	parse_metadata(t);
	return t->bad ? NOT_MINE : 0;
}

/* ---- streams ------------------------------------------------------------------ */

struct cursor {
	struct trace *tr;
	char *path;                     /* of the stream file, for messages */
	const unsigned char *map;
	size_t size;
	size_t pkt;                     /* byte offset of the current packet */
	uint64_t pkt_bits, content_bits;
	uint64_t pos;                   /* bit position in the packet */
	struct sclass *sc;
	bool started;
	uint64_t stream_id, instance, seq;
	bool has_seq;
	uint64_t ts;                    /* clock value, extended to 64 bits */
	int64_t ns;                     /* of the pending event */
	struct evclass *ev;             /* pending event, NULL: stream done */
};

/* Unsigned value of size bits at bit pos of p (little-endian bit order), pos and
 * size already checked against the limit. */
static inline uint64_t get_bits(const unsigned char *p, uint64_t pos, unsigned size)
{
	if ((pos & 7) == 0) {
		const unsigned char *q = p + (pos >> 3);
		switch (size) {
		case 8:
			return q[0];
		case 16: {
			uint16_t v;
			memcpy(&v, q, 2);
			return v;
		}
		case 32: {
			uint32_t v;
			memcpy(&v, q, 4);
			return v;
		}
		case 64: {
			uint64_t v;
			memcpy(&v, q, 8);
			return v;
		}
		default:
			break;
		}
	}
	uint64_t v = 0;
	for (unsigned i = 0; i < size; i++) {
		uint64_t b = pos + i;
		v |= (uint64_t)((p[b >> 3] >> (b & 7)) & 1) << i;
	}
	return v;
}

static inline int64_t sign_extend(uint64_t v, unsigned size)
{
	if (size < 64 && (v >> (size - 1)) & 1)
		v |= ~(uint64_t)0 << size;
	return (int64_t)v;
}

static inline bool align_to(uint64_t *pos, unsigned align, uint64_t limit)
{
	uint64_t a = (*pos + align - 1) & ~(uint64_t)(align - 1);
	if (a > limit)
		return false;
	*pos = a;
	return true;
}

/* Decode fields fs[0..n) at *pos of packet p (bits up to limit) into v. */
static bool decode_fields(const unsigned char *p, uint64_t *pos, uint64_t limit,
			  const struct rtf__ctf_field *fs, unsigned n, struct rtf__ctf_value *v)
{
	for (unsigned i = 0; i < n; i++) {
		const struct rtf__ctf_field *f = &fs[i];
		if (!align_to(pos, f->align, limit))
			return false;
		switch (f->kind) {
		case RTF__CTF_INT:
			if (limit - *pos < f->size)
				return false;
			{
				uint64_t u = get_bits(p, *pos, f->size);
				v[i].i = f->is_signed ? sign_extend(u, f->size) : (int64_t)u;
			}
			v[i].s = NULL;
			v[i].arr = NULL;
			v[i].n = 0;
			*pos += f->size;
			break;
		case RTF__CTF_ARRAY:
		case RTF__CTF_SEQ: {
			uint64_t n = f->kind == RTF__CTF_ARRAY ? f->len : (uint64_t)v[f->len_field].i;
			if ((limit - *pos) / f->size < n)
				return false;
			v[i].i = 0;
			v[i].s = NULL;
			v[i].arr = p + (*pos >> 3);
			v[i].n = n;
			v[i].elem = f->size / 8;
			*pos += (uint64_t)f->size * n;
			break;
		}
		case RTF__CTF_STRING: {
			const unsigned char *s = p + (*pos >> 3);
			const unsigned char *z = memchr(s, '\0', (size_t)((limit - *pos) >> 3));
			if (!z)
				return false;
			v[i].i = 0;
			v[i].s = (const char *)s;
			v[i].arr = NULL;
			v[i].n = 0;
			*pos += (uint64_t)(z - s + 1) * 8;
			break;
		}
		}
	}
	return true;
}

/* A corruption of the stream at c's packet: the first one is kept in the verdict. */
static int corrupt(struct cursor *c, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

static int corrupt(struct cursor *c, const char *fmt, ...)
{
	struct verdict *v = c->tr->v;
	if (!v->why[0]) {
		int n = snprintf(v->why, sizeof(v->why), "%s: packet at byte %zu: ", c->path,
				 c->pkt);
		if (n > 0 && (size_t)n < sizeof(v->why)) {
			va_list ap;
			va_start(ap, fmt);
			vsnprintf(v->why + n, sizeof(v->why) - (size_t)n, fmt, ap);
			va_end(ap);
		}
	}
	return CORRUPT;
}

/* Open the packet at c->pkt: 0, CORRUPT (framing that no CTF reader can decode:
 * the verdict says what) or NOT_MINE (a header shape this reader does not know). */
static int open_packet(struct cursor *c)
{
	const unsigned char *p = c->map + c->pkt;
	size_t avail = c->size - c->pkt;
	if (avail > (SIZE_MAX >> 4))
		return NOT_MINE;
	uint64_t limit = (uint64_t)avail * 8, pos = 0;
	struct trace *t = c->tr;
	struct rtf__ctf_value hv[MAX_FIELDS], cv[MAX_FIELDS];
	if (!decode_fields(p, &pos, limit, t->hdr, t->n_hdr, hv))
		return corrupt(c, "the file ends inside the packet header (%zu bytes left)", avail);
	int im = find_field(t->hdr, t->n_hdr, "magic"), iu = find_field(t->hdr, t->n_hdr, "uuid"),
	    is = find_field(t->hdr, t->n_hdr, "stream_id"),
	    ii = find_field(t->hdr, t->n_hdr, "stream_instance_id");
	if ((uint64_t)hv[im].i != PKT_MAGIC)
		return corrupt(c, "bad packet magic 0x%08llx (want 0x%08x)",
			       (unsigned long long)(uint64_t)hv[im].i, PKT_MAGIC);
	/* the uuid array: 16 bytes; find its position again */
	{
		uint64_t q = 0;
		for (int k = 0; k < iu; k++) {
			align_to(&q, t->hdr[k].align, limit);
			q += t->hdr[k].kind == RTF__CTF_ARRAY ? (uint64_t)t->hdr[k].size * t->hdr[k].len
							       : t->hdr[k].size;
		}
		align_to(&q, t->hdr[iu].align, limit);
		if (t->hdr[iu].kind != RTF__CTF_ARRAY || t->hdr[iu].size != 8 || t->hdr[iu].len != 16)
			return NOT_MINE;
		if (memcmp(p + (q >> 3), t->uuid, 16) != 0)
			return corrupt(c, "its trace uuid is not the metadata's");
	}
	uint64_t sid = (uint64_t)hv[is].i, inst = ii >= 0 ? (uint64_t)hv[ii].i : 0;
	if (sid >= MAX_STREAM_CLASSES || !t->sc[sid].used)
		return corrupt(c, "stream id %llu is not in the metadata", (unsigned long long)sid);
	if (c->started && (sid != c->stream_id || inst != c->instance))
		c->tr->v->declined = true; /* several streams in one file */
	struct sclass *sc = &t->sc[sid];
	if (!decode_fields(p, &pos, limit, sc->pctx, sc->n_pctx, cv))
		return corrupt(c, "the file ends inside the packet context");
	uint64_t content = (uint64_t)cv[find_field(sc->pctx, sc->n_pctx, "content_size")].i;
	uint64_t psize = (uint64_t)cv[find_field(sc->pctx, sc->n_pctx, "packet_size")].i;
	int id = find_field(sc->pctx, sc->n_pctx, "events_discarded");
	int iq = find_field(sc->pctx, sc->n_pctx, "packet_seq_num");
	if (psize % 8 || psize == 0)
		return corrupt(c, "packet size %llu bits is %s", (unsigned long long)psize,
			       psize ? "not a whole number of bytes" : "zero");
	if (psize > limit)
		return corrupt(c, "packet size %llu bytes runs past the end of the file (%zu "
			       "bytes left)", (unsigned long long)(psize / 8), avail);
	if (content > psize || pos > content)
		return corrupt(c, "content size %llu bits is %s (%llu bits)",
			       (unsigned long long)content,
			       content > psize ? "larger than the packet" : "smaller than its header",
			       (unsigned long long)(content > psize ? psize : pos));
	/* discarded events and lost packets are well-formed: the reference reader
	 * counts them (declined, once every stream is checked) */
	if (id >= 0 && cv[id].i != 0)
		c->tr->v->declined = true;
	if (iq >= 0) {
		uint64_t seq = (uint64_t)cv[iq].i;
		if (c->started ? !c->has_seq || seq != c->seq + 1 : seq != 0)
			c->tr->v->declined = true;
		c->seq = seq;
		c->has_seq = true;
	} else if (c->started && c->has_seq) {
		c->tr->v->declined = true;
	}
	c->ts = (uint64_t)cv[find_field(sc->pctx, sc->n_pctx, "timestamp_begin")].i;
	c->started = true;
	c->stream_id = sid;
	c->instance = inst;
	c->sc = sc;
	c->pkt_bits = psize;
	c->content_bits = content;
	c->pos = pos;
	return 0;
}

static inline void update_ts(uint64_t *ts, uint64_t v, unsigned bits)
{
	if (bits >= 64) {
		*ts = v;
		return;
	}
	uint64_t mask = ((uint64_t)1 << bits) - 1;
	if (v < (*ts & mask))
		*ts += (uint64_t)1 << bits;
	*ts = (*ts & ~mask) | v;
}

static int header_past(struct cursor *c)
{
	return corrupt(c, "the event header at byte %llu runs past the "
		       "packet's content", (unsigned long long)(c->pkt + c->pos / 8));
}

/* Decode the next event's header (c->ev, c->ns); c->ev = NULL at the end of the
 * stream. 0, or as open_packet(). */
static int next_header(struct cursor *c)
{
	for (;;) {
		if (c->pos >= c->content_bits) {
			c->pkt += (size_t)(c->pkt_bits / 8);
			if (c->pkt >= c->size) {
				c->ev = NULL;
				return 0;
			}
			int rc = open_packet(c);
			if (rc)
				return rc;
			continue;
		}
		const unsigned char *p = c->map + c->pkt;
		uint64_t lim = c->content_bits, pos = c->pos, id, v;
		struct sclass *sc = c->sc;
		if (!align_to(&pos, 8, lim))
			return header_past(c);
		if (sc->large) {
			if (!align_to(&pos, sc->h_id.align, lim) || lim - pos < 16)
				return header_past(c);
			id = get_bits(p, pos, 16);
			pos += 16;
			if (id == 65535) {
				if (!align_to(&pos, sc->h_xid.align, lim) || lim - pos < 32)
					return header_past(c);
				id = get_bits(p, pos, 32);
				pos += 32;
				if (!align_to(&pos, sc->h_xts.align, lim) || lim - pos < 64)
					return header_past(c);
				v = get_bits(p, pos, 64);
				pos += 64;
				update_ts(&c->ts, v, 64);
			} else {
				if (!align_to(&pos, sc->h_ts.align, lim) || lim - pos < 32)
					return header_past(c);
				v = get_bits(p, pos, 32);
				pos += 32;
				update_ts(&c->ts, v, 32);
			}
		} else {
			if (lim - pos < 32)
				return header_past(c);
			uint64_t w = get_bits(p, pos, 32);
			id = w & 31;
			if (id == 31) {
				pos += 5;
				if (!align_to(&pos, sc->h_xid.align, lim) || lim - pos < 32)
					return header_past(c);
				id = get_bits(p, pos, 32);
				pos += 32;
				if (!align_to(&pos, sc->h_xts.align, lim) || lim - pos < 64)
					return header_past(c);
				v = get_bits(p, pos, 64);
				pos += 64;
				update_ts(&c->ts, v, 64);
			} else {
				pos += 32;
				update_ts(&c->ts, w >> 5, 27);
			}
		}
		if (id >= MAX_EVENT_ID || !sc->by_id || !sc->by_id[id])
			return corrupt(c, "event id %llu (header at byte %llu) is not in the metadata",
				       (unsigned long long)id, (unsigned long long)(c->pkt + c->pos / 8));
		c->ev = sc->by_id[id];
		c->pos = pos;
		if (c->ts > (uint64_t)INT64_MAX || __builtin_add_overflow(c->tr->clock_ns, (int64_t)c->ts, &c->ns))
			return corrupt(c, "the timestamp of the event at byte %llu is out of range",
				       (unsigned long long)(c->pkt + c->pos / 8));
		return 0;
	}
}

static void free_trace(struct trace *t)
{
	free(t->tk.t);
	free(t->text);
	for (unsigned i = 0; i < t->n_ev; i++)
		free(t->ev[i]);
	free(t->ev);
	for (unsigned i = 0; i < MAX_STREAM_CLASSES; i++)
		free(t->sc[i].by_id);
}

static int cmp_name(const void *a, const void *b)
{
	return strcmp(*(char *const *)a, *(char *const *)b);
}

/* Map the data stream files of trace t (regular files but metadata and hidden
 * ones, in name order, as libbabeltrace2 takes them; empty ones skipped). */
static int add_streams(struct trace *t, struct cursor **cs, unsigned *n, unsigned *cap)
{
	DIR *d = opendir(t->path);
	if (!d)
		return NOT_MINE;
	char **names = NULL;
	unsigned nn = 0, cn = 0;
	struct dirent *e;
	int rc = 0;
	while ((e = readdir(d))) {
		if (e->d_name[0] == '.' || strcmp(e->d_name, "metadata") == 0)
			continue;
		if (nn == cn) {
			cn = cn ? cn * 2 : 16;
			char **q = realloc(names, cn * sizeof(*q));
			if (!q) {
				rc = -ENOMEM;
				break;
			}
			names = q;
		}
		if (!(names[nn] = strdup(e->d_name))) {
			rc = -ENOMEM;
			break;
		}
		nn++;
	}
	closedir(d);
	if (nn)
		qsort(names, nn, sizeof(*names), cmp_name);
	for (unsigned i = 0; rc == 0 && i < nn; i++) {
		char path[PATH_MAX];
		struct stat st;
		if (snprintf(path, sizeof(path), "%s/%s", t->path, names[i]) >= (int)sizeof(path) ||
		    lstat(path, &st) != 0) {
			rc = NOT_MINE;
			break;
		}
		if (!S_ISREG(st.st_mode)) {
			if (S_ISDIR(st.st_mode))
				continue; /* index/ */
			rc = NOT_MINE;
			break;
		}
		if (st.st_size == 0)
			continue;
		int fd = open(path, O_RDONLY | O_CLOEXEC);
		if (fd < 0) {
			rc = NOT_MINE;
			break;
		}
		void *m = mmap(NULL, (size_t)st.st_size, PROT_READ, MAP_PRIVATE, fd, 0);
		close(fd);
		if (m == MAP_FAILED) {
			rc = NOT_MINE;
			break;
		}
		madvise(m, (size_t)st.st_size, MADV_SEQUENTIAL | MADV_WILLNEED);
		if (*n == *cap) {
			unsigned c = *cap ? *cap * 2 : 16;
			struct cursor *q = realloc(*cs, c * sizeof(*q));
			if (!q) {
				munmap(m, (size_t)st.st_size);
				rc = -ENOMEM;
				break;
			}
			*cs = q;
			*cap = c;
		}
		struct cursor *c = &(*cs)[(*n)++];
		memset(c, 0, sizeof(*c));
		c->tr = t;
		c->map = m;
		c->size = (size_t)st.st_size;
		if (!(c->path = strdup(path))) {
			rc = -ENOMEM;
			break;
		}
		if ((rc = open_packet(c)) == 0)
			rc = next_header(c);
	}
	for (unsigned i = 0; i < nn; i++)
		free(names[i]);
	free(names);
	return rc;
}

int rtf__ctf_direct_read(const char *const *paths, unsigned n, const struct rtf__ctf_sink *sink,
			 char *why, size_t why_len)
{
	if (!HOST_LE || n == 0)
		return NOT_MINE;
	struct trace *tr = calloc(n, sizeof(*tr));
	if (!tr)
		return -ENOMEM;
	struct cursor *cs = NULL;
	unsigned ncs = 0, capcs = 0;
	struct verdict v = { .why = "", .declined = false };
	int rc = 0;
	for (unsigned i = 0; rc == 0 && i < n; i++) {
		tr[i].path = paths[i];
		tr[i].v = &v;
		rc = read_metadata(&tr[i]);
	}
	for (unsigned i = 0; rc == 0 && i < n; i++)
		rc = add_streams(&tr[i], &cs, &ncs, &capcs);
	if (rc == 0 && ncs == 0)
		rc = NOT_MINE; /* no data streams: the reference reader says so */
	struct rtf__ctf_value vals[MAX_FIELDS], ctx[MAX_FIELDS];
	while (rc == 0) {
		/* the earliest pending event (ties: stream order) */
		struct cursor *c = NULL;
		for (unsigned i = 0; i < ncs; i++)
			if (cs[i].ev && (!c || cs[i].ns < c->ns))
				c = &cs[i];
		if (!c)
			break;
		struct evclass *ev = c->ev;
		const unsigned char *p = c->map + c->pkt;
		const uint64_t at = c->pos;
		if (!decode_fields(p, &c->pos, c->content_bits, c->sc->ectx, c->sc->n_ectx, ctx) ||
		    !decode_fields(p, &c->pos, c->content_bits, ev->fields, ev->n_fields, vals)) {
			rc = corrupt(c, "event %s at byte %llu runs past the packet's content",
				     ev->name, (unsigned long long)(c->pkt + at / 8));
			break;
		}
		int64_t vpid = c->sc->ectx_vpid >= 0 ? ctx[c->sc->ectx_vpid].i : c->tr->env_vpid;
		if (!ev->classified) {
			struct rtf__ctf_class cl = { ev->name, ev->n_fields, ev->fields };
			int err = 0;
			ev->handle = sink->on_class(sink->data, &cl, &err);
			ev->classified = true;
			if (!ev->handle) {
				rc = err < 0 ? err : -EINVAL;
				break;
			}
		}
		if ((rc = sink->on_event(sink->data, ev->handle, vpid, vals)) != 0)
			break;
		rc = next_header(c);
	}
	if (rc == CORRUPT && why)
		snprintf(why, why_len, "%s", v.why);
	else if (rc == 0 && v.declined)
		rc = NOT_MINE; /* every stream well-formed: the reference reader takes it */
	for (unsigned i = 0; i < ncs; i++) {
		munmap((void *)cs[i].map, cs[i].size);
		free(cs[i].path);
	}
	free(cs);
	for (unsigned i = 0; i < n; i++)
		free_trace(&tr[i]);
	free(tr);
	return rc;
}
