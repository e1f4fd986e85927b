/* yaml_internal.h: the model loader's reading of libyaml document nodes
 * (yaml_nodes.c; internal: only model_load.c and model_contact.c see
 * libyaml types). */
#ifndef WC_YAML_INTERNAL_H
#define WC_YAML_INTERNAL_H

#include <yaml.h>

#include "model.h"

/* A loaded YAML document and its file's display name. */
typedef struct {
    yaml_document_t *doc;
    const char *file; /* display name, owned by model->files */
} wci_yaml_doc_t;

/* node's position (1-based line and column) in d's file. */
wc_pos_t wci_yaml_pos(const wci_yaml_doc_t *d, const yaml_node_t *node);

/* A scalar node's text. */
const char *wci_yaml_scalar(const yaml_node_t *node);

/* WC_OK if node is of type, else WC_EINPUT "WHAT must be a scalar|list|
 * mapping, got ...". */
int wci_yaml_expect(const wci_yaml_doc_t *d, const yaml_node_t *node,
                    yaml_node_type_t type, const char *what);

/* A scalar's finite number into *value; else WC_EINPUT. */
int wci_yaml_number(const wci_yaml_doc_t *d, const yaml_node_t *node,
                    const char *what, double *value);

/* A scalar's name (up to 64 letters, digits, '_' or '-', starting with a
 * letter or '_') into a new string *out (the caller frees it); else
 * WC_EINPUT, or WC_EFAIL (no memory). */
int wci_yaml_name(const wci_yaml_doc_t *d, const yaml_node_t *node,
                  const char *what, char **out);

/* WC_OK if map has no duplicate key and none outside keys[] (NULL-ended),
 * else WC_EINPUT naming it and the expected ones. */
int wci_yaml_check_keys(const wci_yaml_doc_t *d, const yaml_node_t *map,
                        const char *const *keys, const char *what);

/* The value node of key in map, or NULL. */
yaml_node_t *wci_yaml_get(const wci_yaml_doc_t *d, const yaml_node_t *map,
                          const char *key);

/* Where parser's error is in file (text, len bytes: a reader error's
 * byte offset counted into a line and a column of characters). */
wc_pos_t wci_yaml_parser_pos(const yaml_parser_t *parser, const char *file,
                             const char *text, size_t len);

/* A link's keys input, contact, stop and radius (model_contact.c) into l, whose
 * model and k are read already.  WC_OK or WC_EINPUT. */
int wci_model_load_contact(const wci_yaml_doc_t *d, const yaml_node_t *node, wc_link_t *l);

#endif
