/* json_mini.h - a strict, minimal JSON reader for tests (header-only, static).
 *
 * Parses a whole document (RFC 8259 subset: no \u escapes beyond ASCII) into a tree,
 * so tests can check that output is well-formed JSON and look keys up with their
 * types. Not for production use (an allocation failure aborts the test). A tree
 * from jm_parse is released with jm_free; a failed parse frees what it built and
 * leaves an empty value, so a case leaks nothing either way (LeakSanitizer checks
 * each case).
 */
#ifndef JSON_MINI_H
#define JSON_MINI_H

#include <ctype.h>
#include <stdbool.h>
#include <stdlib.h>
#include <string.h>

enum jm_type { JM_NULL, JM_BOOL, JM_NUM, JM_STR, JM_ARR, JM_OBJ };

struct jm {
	enum jm_type t;
	bool b;
	double num;
	bool is_int;          /* a number written without fraction or exponent */
	char *str;
	struct jm *items;     /* array items or object values */
	char **keys;          /* object keys */
	size_t n;
};

static const char *jm_value(const char *p, struct jm *v);

/* Free a parsed tree (not v itself) and leave v an empty JM_NULL. */
static void jm_free(struct jm *v)
{
	if (!v)
		return;
	for (size_t i = 0; i < v->n; i++) {
		jm_free(&v->items[i]);
		if (v->keys)
			free(v->keys[i]);
	}
	free(v->items);
	free(v->keys);
	free(v->str);
	memset(v, 0, sizeof(*v));
}

static void *jm_realloc(void *p, size_t size)
{
	void *q = realloc(p, size);
	if (!q)
		abort();
	return q;
}

static const char *jm_ws(const char *p)
{
	while (*p == ' ' || *p == '\t' || *p == '\n' || *p == '\r')
		p++;
	return p;
}

static const char *jm_string(const char *p, char **out)
{
	if (*p != '"')
		return NULL;
	p++;
	size_t cap = 16, n = 0;
	char *s = jm_realloc(NULL, cap);
	while (*p && *p != '"') {
		char c = *p++;
		if ((unsigned char)c < 0x20)
			goto bad;
		if (c == '\\') {
			char e = *p++;
			switch (e) {
			case '"': c = '"'; break;
			case '\\': c = '\\'; break;
			case '/': c = '/'; break;
			case 'b': c = '\b'; break;
			case 'f': c = '\f'; break;
			case 'n': c = '\n'; break;
			case 'r': c = '\r'; break;
			case 't': c = '\t'; break;
			case 'u': {
				unsigned x = 0;
				for (int i = 0; i < 4; i++) {
					if (!isxdigit((unsigned char)p[i]))
						goto bad;
					x = x * 16 + (unsigned)(isdigit((unsigned char)p[i])
									? p[i] - '0'
									: (tolower((unsigned char)p[i]) - 'a' + 10));
				}
				p += 4;
				c = x < 0x80 ? (char)x : '?';
				break;
			}
			default:
				goto bad;
			}
		}
		if (n + 2 > cap)
			s = jm_realloc(s, cap *= 2);
		s[n++] = c;
	}
	if (*p != '"')
		goto bad;
	s[n] = '\0';
	*out = s;
	return p + 1;
bad:
	free(s);
	return NULL;
}

static const char *jm_number(const char *p, struct jm *v)
{
	const char *s = p;
	if (*p == '-')
		p++;
	if (*p == '0')
		p++;
	else if (isdigit((unsigned char)*p))
		while (isdigit((unsigned char)*p))
			p++;
	else
		return NULL;
	v->is_int = true;
	if (*p == '.') {
		v->is_int = false;
		p++;
		if (!isdigit((unsigned char)*p))
			return NULL;
		while (isdigit((unsigned char)*p))
			p++;
	}
	if (*p == 'e' || *p == 'E') {
		v->is_int = false;
		p++;
		if (*p == '+' || *p == '-')
			p++;
		if (!isdigit((unsigned char)*p))
			return NULL;
		while (isdigit((unsigned char)*p))
			p++;
	}
	v->t = JM_NUM;
	v->num = strtod(s, NULL);
	return p;
}

static const char *jm_value(const char *p, struct jm *v)
{
	memset(v, 0, sizeof(*v));
	p = jm_ws(p);
	if (*p == '{' || *p == '[') {
		bool obj = *p == '{';
		char close = obj ? '}' : ']';
		v->t = obj ? JM_OBJ : JM_ARR;
		p = jm_ws(p + 1);
		if (*p == close)
			return p + 1;
		for (;;) {
			v->items = jm_realloc(v->items, (v->n + 1) * sizeof(*v->items));
			memset(&v->items[v->n], 0, sizeof(*v->items));
			if (obj) {
				v->keys = jm_realloc(v->keys, (v->n + 1) * sizeof(*v->keys));
				v->keys[v->n] = NULL;
				p = jm_string(jm_ws(p), &v->keys[v->n]);
				if (!p)
					goto bad;
				p = jm_ws(p);
				if (*p++ != ':')
					goto bad;
			}
			p = jm_value(p, &v->items[v->n]); /* frees its own part on failure */
			if (!p)
				goto bad;
			v->n++;
			p = jm_ws(p);
			if (*p == ',') {
				p++;
				continue;
			}
			if (*p == close)
				return p + 1;
			jm_free(v);
			return NULL;
		}
bad:
		if (obj)
			free(v->keys[v->n]); /* a key whose value did not parse (NULL if none) */
		jm_free(v);
		return NULL;
	}
	if (*p == '"') {
		v->t = JM_STR;
		return jm_string(p, &v->str);
	}
	if (strncmp(p, "true", 4) == 0) {
		v->t = JM_BOOL;
		v->b = true;
		return p + 4;
	}
	if (strncmp(p, "false", 5) == 0) {
		v->t = JM_BOOL;
		return p + 5;
	}
	if (strncmp(p, "null", 4) == 0) {
		v->t = JM_NULL;
		return p + 4;
	}
	return jm_number(p, v);
}

/* Parse a whole document; false when it is not exactly one JSON value (and then v
 * holds nothing to free). */
static bool jm_parse(const char *text, struct jm *v)
{
	const char *p = jm_value(text, v);
	if (p && *jm_ws(p) == '\0')
		return true;
	jm_free(v);
	return false;
}

static struct jm *jm_get(struct jm *obj, const char *key)
{
	if (!obj || obj->t != JM_OBJ)
		return NULL;
	for (size_t i = 0; i < obj->n; i++)
		if (strcmp(obj->keys[i], key) == 0)
			return &obj->items[i];
	return NULL;
}

#endif
