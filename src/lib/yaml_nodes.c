/* yaml_nodes.c: reading libyaml document nodes for the model loader
 * (model_load.c): positions (start_mark, 0-based, printed +1), types,
 * numbers, names and the keys of a mapping, each with the loader's
 * "FILE:LINE:COL: message" errors. */
#include "yaml_internal.h"

#include <ctype.h>
#include <stdlib.h>
#include <string.h>

#include "csv.h"
#include "error.h"

wc_pos_t wci_yaml_pos(const wci_yaml_doc_t *d, const yaml_node_t *node)
{
    wc_pos_t p;
    p.file = d->file;
    p.line = (unsigned long) node->start_mark.line + 1;
    p.col = (unsigned long) node->start_mark.column + 1;
    return p;
}

const char *wci_yaml_scalar(const yaml_node_t *node)
{
    return (const char *) node->data.scalar.value;
}

static const char *node_kind(const yaml_node_t *node)
{
    switch (node->type) {
    case YAML_SCALAR_NODE:
        return "a scalar";
    case YAML_SEQUENCE_NODE:
        return "a list";
    case YAML_MAPPING_NODE:
        return "a mapping";
    default:
        return "nothing";
    }
}

int wci_yaml_expect(const wci_yaml_doc_t *d, const yaml_node_t *node,
                       yaml_node_type_t type, const char *what)
{
    if (node->type == type)
        return WC_OK;
    wc_pos_t p = wci_yaml_pos(d, node);
    const char *want = type == YAML_SCALAR_NODE     ? "a scalar"
                       : type == YAML_SEQUENCE_NODE ? "a list"
                                                    : "a mapping";
    return wc_error_at(WC_EINPUT, &p, "%s must be %s, got %s", what, want,
                       node_kind(node));
}


int wci_yaml_number(const wci_yaml_doc_t *d, const yaml_node_t *node,
                       const char *what, double *value)
{
    int status = wci_yaml_expect(d, node, YAML_SCALAR_NODE, what);
    if (status)
        return status;
    if (wc_parse_double(wci_yaml_scalar(node), value)) {
        wc_pos_t p = wci_yaml_pos(d, node);
        return wc_error_at(WC_EINPUT, &p,
                           "%s must be a finite number, got '%.64s'", what,
                           wci_yaml_scalar(node));
    }
    return WC_OK;
}

static int valid_name(const char *s)
{
    if (!(isalpha((unsigned char) *s) || *s == '_'))
        return 0;
    for (s++; *s; s++)
        if (!(isalnum((unsigned char) *s) || *s == '_' || *s == '-'))
            return 0;
    return 1;
}

int wci_yaml_name(const wci_yaml_doc_t *d, const yaml_node_t *node,
                     const char *what, char **out)
{
    int status = wci_yaml_expect(d, node, YAML_SCALAR_NODE, what);
    if (status)
        return status;
    const char *s = wci_yaml_scalar(node);
    if (!valid_name(s) || strlen(s) > 64) {
        wc_pos_t p = wci_yaml_pos(d, node);
        return wc_error_at(WC_EINPUT, &p,
                           "invalid %s '%.64s' (use up to 64 letters, digits, "
                           "'_' or '-', starting with a letter or '_')",
                           what, s);
    }
    *out = strdup(s);
    return *out ? WC_OK : wc_error(WC_EFAIL, "out of memory");
}

/* Checks a mapping for duplicate and unknown keys; keys[] is NULL-ended. */
int wci_yaml_check_keys(const wci_yaml_doc_t *d, const yaml_node_t *map,
                      const char *const *keys, const char *what)
{
    yaml_node_pair_t *p, *q;
    for (p = map->data.mapping.pairs.start; p < map->data.mapping.pairs.top;
         p++) {
        yaml_node_t *k = yaml_document_get_node(d->doc, p->key);
        int status = wci_yaml_expect(d, k, YAML_SCALAR_NODE, "a key");
        if (status)
            return status;
        size_t i;
        for (i = 0; keys[i]; i++)
            if (strcmp(keys[i], wci_yaml_scalar(k)) == 0)
                break;
        if (!keys[i]) {
            char list[256] = "";
            for (i = 0; keys[i]; i++) {
                if (i)
                    strncat(list, ", ", sizeof list - strlen(list) - 1);
                strncat(list, keys[i], sizeof list - strlen(list) - 1);
            }
            wc_pos_t pos = wci_yaml_pos(d, k);
            return wc_error_at(WC_EINPUT, &pos,
                               "unknown key '%.64s' in %s (expected %s)",
                               wci_yaml_scalar(k), what, list);
        }
        for (q = map->data.mapping.pairs.start; q < p; q++) {
            yaml_node_t *k2 = yaml_document_get_node(d->doc, q->key);
            if (strcmp(wci_yaml_scalar(k2), wci_yaml_scalar(k)) == 0) {
                wc_pos_t pos = wci_yaml_pos(d, k);
                return wc_error_at(WC_EINPUT, &pos,
                                   "duplicate key '%.64s' in %s", wci_yaml_scalar(k),
                                   what);
            }
        }
    }
    return WC_OK;
}

/* Value node of key in map, or NULL. */
yaml_node_t *wci_yaml_get(const wci_yaml_doc_t *d, const yaml_node_t *map,
                        const char *key)
{
    yaml_node_pair_t *p;
    for (p = map->data.mapping.pairs.start; p < map->data.mapping.pairs.top;
         p++) {
        yaml_node_t *k = yaml_document_get_node(d->doc, p->key);
        if (k->type == YAML_SCALAR_NODE && strcmp(wci_yaml_scalar(k), key) == 0)
            return yaml_document_get_node(d->doc, p->value);
    }
    return NULL;
}

/* Where the parser failed: libyaml's reader errors (bad UTF-8, control
 * characters) give a byte offset, not a mark: count lines and characters
 * up to it. */
wc_pos_t wci_yaml_parser_pos(const yaml_parser_t *parser, const char *file,
                             const char *text, size_t len)
{
    wc_pos_t pos = {file, (unsigned long) parser->problem_mark.line + 1,
                    (unsigned long) parser->problem_mark.column + 1};
    if (parser->error == YAML_READER_ERROR) {
        size_t off = parser->problem_offset < len ? parser->problem_offset : len;
        pos.line = pos.col = 1;
        for (size_t i = 0; i < off; i++) {
            unsigned char ch = (unsigned char) text[i];
            if (ch == '\n') {
                pos.line++;
                pos.col = 1;
            } else if ((ch & 0xC0) != 0x80) { /* not a continuation byte */
                pos.col++;
            }
        }
    }
    return pos;
}
