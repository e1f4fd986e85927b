/* model_load.c: load wcfit models from YAML (libyaml document API).  This
 * and yaml_nodes.c, which reads its nodes, are the only files that see
 * libyaml types; model.c edits what it loads.
 *
 * Schema (every key optional unless stated):
 *   include:     FILE or [FILE, ...]      relative to this file's directory
 *   ground:      {amplitude: METRES}      ground displacement amplitude y0
 *   masses:      [{name: N, m: KG}, ...]  name and m required
 *   links:       [{name: N, between: [A, B], k: N/m, c: N*s/m,
 *                  input: front|rear}, ...]
 *                B may be "ground"; name and between required, k and c
 *                default to 0 but one of them must be given; input (links
 *                to ground only, default front) marks the rear wheels, whose
 *                input can be delayed by wheelbase / speed; contact, stop
 *                and radius: see model_contact.c
 *   observables: {NAME: {num: A, den: B}} ratio Y_A / Y_B, den defaults to
 *                ground
 *   description: free text
 * Positions come from the nodes' start_mark (0-based, printed +1). */
#include "model.h"

#include "csv.h"

#include "file.h"

#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <yaml.h>

#include "yaml_internal.h"
#include "model_internal.h"

/* The two ends of a link or observable as written, until resolved. */
typedef struct {
    char *name[2];   /* owned; an observable's den may be NULL */
    wc_pos_t pos[2];
    double k1, c1;   /* a link's Maxwell branch (zener, maxwell) */
} ends_t;

/* Loader state shared across included files. */
typedef struct {
    wc_model_t *model;
    ends_t *link_ends;   /* one per model link */
    ends_t *obs_ends;    /* one per model observable */
    size_t cap_mass, cap_link, cap_link_ends, cap_obs, cap_obs_ends;
    int ground_seen;
    wc_pos_t ground_pos;
    int depth;
    char *drive; wc_pos_t drive_pos; /* the top file's "drive: MASS" (or NULL) */
    int group;           /* the current file's group, or -1 */
    /* every file loaded (by device and inode), where it was included
       (line 0: the top file), and the chain of files being loaded */
    struct {
        wc_file_id_t id;
        wc_pos_t where;
    } loaded[WC_MODEL_MAX_FILES];
    size_t n_loaded;
    size_t chain[WC_MODEL_MAX_INCLUDE + 2]; /* indices into loaded */
    size_t n_chain;
} loader_t;

typedef wci_yaml_doc_t doc_t;

static int load_buffer(loader_t *L, const char *name, const char *text,
                       size_t len);
static int parse_buffer(loader_t *L, doc_t *d, const char *text, size_t len);

static int grow(void **ptr, size_t *cap, size_t need, size_t size)
{
    if (need <= *cap)
        return WC_OK;
    size_t n = *cap ? *cap : 8;
    while (n < need)
        n *= 2;
    void *p = realloc(*ptr, n * size);
    if (!p)
        return wc_error(WC_EFAIL, "out of memory");
    *ptr = p;
    *cap = n;
    return WC_OK;
}

/* Index of group name (created if new), from node (a scalar). */
static int group_of(loader_t *L, const doc_t *d, const yaml_node_t *node,
                    int *out)
{
    wc_model_t *M = L->model;
    char *name = NULL;
    int status = wci_yaml_name(d, node, "group name", &name);
    if (status)
        return status;
    for (size_t g = 0; g < M->n_group; g++)
        if (strcmp(M->groups[g].name, name) == 0) {
            free(name);
            *out = (int) g;
            return WC_OK;
        }
    wc_group_t *gr = wc_realloc_n(M->groups, (M->n_group + 1), 1, sizeof *gr);
    if (!gr) {
        free(name);
        return wc_error(WC_EFAIL, "out of memory");
    }
    M->groups = gr;
    memset(&gr[M->n_group], 0, sizeof *gr);
    gr[M->n_group].name = name;
    *out = (int) M->n_group++;
    return WC_OK;
}

static int load_masses(loader_t *L, const doc_t *d, const yaml_node_t *seq)
{
    static const char *const keys[] = {"name", "m", "group", NULL};
    wc_model_t *M = L->model;
    yaml_node_item_t *it;
    int status = wci_yaml_expect(d, seq, YAML_SEQUENCE_NODE, "masses");
    if (status)
        return status;
    for (it = seq->data.sequence.items.start;
         it < seq->data.sequence.items.top; it++) {
        yaml_node_t *node = yaml_document_get_node(d->doc, *it);
        wc_pos_t pos = wci_yaml_pos(d, node);
        if ((status = wci_yaml_expect(d, node, YAML_MAPPING_NODE, "a mass")) ||
            (status = wci_yaml_check_keys(d, node, keys, "mass")))
            return status;
        yaml_node_t *nn = wci_yaml_get(d, node, "name"), *mn = wci_yaml_get(d, node, "m");
        if (!nn)
            return wc_error_at(WC_EINPUT, &pos, "mass has no 'name'");
        if (!mn)
            return wc_error_at(WC_EINPUT, &pos, "mass has no 'm'");
        if (M->n_mass >= WC_MODEL_MAX_MASSES)
            return wc_error_at(WC_EINPUT, &pos, "more than %d masses",
                               WC_MODEL_MAX_MASSES);
        status = grow((void **) &M->mass, &L->cap_mass, M->n_mass + 1,
                      sizeof *M->mass);
        if (status)
            return status;
        wc_mass_t *m = &M->mass[M->n_mass];
        memset(m, 0, sizeof *m);
        m->pos = pos;
        m->group = L->group;
        yaml_node_t *gn = wci_yaml_get(d, node, "group");
        if (gn && (status = group_of(L, d, gn, &m->group)))
            return status;
        if ((status = wci_yaml_name(d, nn, "mass name", &m->name)))
            return status;
        M->n_mass++; /* owned by the model from here on */
        wc_pos_t np = wci_yaml_pos(d, nn);
        if (strcmp(m->name, "ground") == 0)
            return wc_error_at(WC_EINPUT, &np,
                               "'ground' is reserved and cannot name a mass");
        for (size_t i = 0; i + 1 < M->n_mass; i++)
            if (strcmp(M->mass[i].name, m->name) == 0)
                return wc_error_at(WC_EINPUT, &np,
                                   "duplicate mass name '%s' (first defined "
                                   "at %s:%lu:%lu)",
                                   m->name, M->mass[i].pos.file,
                                   M->mass[i].pos.line, M->mass[i].pos.col);
        if ((status = wci_yaml_number(d, mn, "m", &m->m)))
            return status;
        wc_pos_t mp = wci_yaml_pos(d, mn);
        if ((status = wc_model_check_domain(WC_PARAM_MASS, &mp, "m", m->m)))
            return status;
        m->m_path = m->m;
    }
    return WC_OK;
}

static int load_links(loader_t *L, const doc_t *d, const yaml_node_t *seq)
{
    static const char *const keys[] = {"name", "between", "k", "c", "input",
                                       "group", "model", "k1", "c1", "alpha",
                                       "contact", "stop", "radius", NULL};
    /* each link model's parameters (wc_link_models): those it needs, those
       it takes (k and c of a kelvin link: at least one, the other 0) */
    const char *const *pnames = wc_link_params;
    wc_model_t *M = L->model;
    yaml_node_item_t *it;
    int status = wci_yaml_expect(d, seq, YAML_SEQUENCE_NODE, "links");
    if (status)
        return status;
    for (it = seq->data.sequence.items.start;
         it < seq->data.sequence.items.top; it++) {
        yaml_node_t *node = yaml_document_get_node(d->doc, *it);
        wc_pos_t pos = wci_yaml_pos(d, node);
        if ((status = wci_yaml_expect(d, node, YAML_MAPPING_NODE, "a link")) ||
            (status = wci_yaml_check_keys(d, node, keys, "link")))
            return status;
        yaml_node_t *nn = wci_yaml_get(d, node, "name"), *bn = wci_yaml_get(d, node, "between");
        yaml_node_t *kn = wci_yaml_get(d, node, "k"), *cn = wci_yaml_get(d, node, "c");
        if (!nn)
            return wc_error_at(WC_EINPUT, &pos, "link has no 'name'");
        if (!bn)
            return wc_error_at(WC_EINPUT, &pos, "link has no 'between'");
        yaml_node_t *mdn = wci_yaml_get(d, node, "model");
        size_t mi = 0;
        if (mdn) {
            wc_pos_t mp = wci_yaml_pos(d, mdn);
            if ((status = wci_yaml_expect(d, mdn, YAML_SCALAR_NODE, "model")))
                return status;
            while (wc_link_models[mi].name && strcmp(wci_yaml_scalar(mdn), wc_link_models[mi].name) != 0)
                mi++;
            if (!wc_link_models[mi].name)
                return wc_error_at(WC_EINPUT, &mp,
                                   "unknown link model '%.64s' (expected kelvin, "
                                   "zener, maxwell or fractional)",
                                   wci_yaml_scalar(mdn));
        }
        const wc_link_model_info_t *info = &wc_link_models[mi];
        yaml_node_t *pn[WC_LINK_NPARAMS] = {kn, cn};
        for (int q = 2; q < WC_LINK_NPARAMS; q++)
            pn[q] = wci_yaml_get(d, node, pnames[q]);
        char params[80];
        wc_link_params_text(info->allowed, "", "", params, sizeof params);
        for (int q = 0; q < WC_LINK_NPARAMS; q++) {
            if (pn[q] && !(info->allowed & (1u << q))) {
                wc_pos_t qp = wci_yaml_pos(d, pn[q]);
                return wc_error_at(WC_EINPUT, &qp,
                                   "a %s link has no parameter '%s' (its "
                                   "parameters: %s)",
                                   info->name, pnames[q], params);
            }
            if (!pn[q] && (info->required & (1u << q)))
                return wc_error_at(WC_EINPUT, &pos,
                                   "a %s link needs '%s' (its parameters: %s)",
                                   info->name, pnames[q], params);
        }
        if (!kn && !cn && mi == WC_LINK_KELVIN)
            return wc_error_at(WC_EINPUT, &pos, "link has neither 'k' nor 'c'");
        if (M->n_link >= WC_MODEL_MAX_LINKS)
            return wc_error_at(WC_EINPUT, &pos, "more than %d links",
                               WC_MODEL_MAX_LINKS);
        if ((status = grow((void **) &M->link, &L->cap_link, M->n_link + 1,
                           sizeof *M->link)) ||
            (status = grow((void **) &L->link_ends, &L->cap_link_ends,
                           M->n_link + 1, sizeof *L->link_ends)))
            return status;
        size_t j = M->n_link;
        wc_link_t *l = &M->link[j];
        ends_t *ends = &L->link_ends[j];
        memset(l, 0, sizeof *l);
        memset(ends, 0, sizeof *ends);
        l->pos = pos;
        l->model = (wc_link_model_t) mi;
        l->branch = WC_NONE;
        l->parent = WC_NONE;
        l->alpha = 1;
        if (pn[4]) {
            wc_pos_t qp = wci_yaml_pos(d, pn[4]);
            if ((status = wci_yaml_number(d, pn[4], "alpha", &l->alpha)))
                return status;
            if (!(l->alpha > 0 && l->alpha <= 1))
                return wc_error_at(WC_EINPUT, &qp, "alpha must be within (0, 1] (the order "
                                   "of a springpot between a spring, 0, and a dashpot, 1), "
                                   "got %s", WC_G(l->alpha));
        }
        for (int q = 2; q < 4; q++)
            if (pn[q]) {
                wc_pos_t qp = wci_yaml_pos(d, pn[q]);
                double *v = q == 2 ? &ends->k1 : &ends->c1;
                if ((status = wci_yaml_number(d, pn[q], pnames[q], v)))
                    return status;
                /* a branch with k1 or c1 = 0 carries no force, and its node
                   would be singular (or, c1 = 0, have no dynamics) */
                if (!(*v > 0) || *v > WC_MODEL_MAX_KC)
                    return wc_error_at(WC_EINPUT, &qp, "%s must be within 0..%g "
                                       "(> 0), got %s", pnames[q], WC_MODEL_MAX_KC, WC_G(*v));
            }
        l->group = L->group;
        yaml_node_t *gn = wci_yaml_get(d, node, "group");
        if (gn && (status = group_of(L, d, gn, &l->group)))
            return status;
        if ((status = wci_yaml_name(d, nn, "link name", &l->name)))
            return status;
        M->n_link++;
        wc_pos_t np = wci_yaml_pos(d, nn);
        for (size_t i = 0; i < j; i++)
            if (strcmp(M->link[i].name, l->name) == 0)
                return wc_error_at(WC_EINPUT, &np,
                                   "duplicate link name '%s' (first defined "
                                   "at %s:%lu:%lu)",
                                   l->name, M->link[i].pos.file,
                                   M->link[i].pos.line, M->link[i].pos.col);
        if ((status = wci_yaml_expect(d, bn, YAML_SEQUENCE_NODE, "between")))
            return status;
        if (bn->data.sequence.items.top - bn->data.sequence.items.start != 2) {
            wc_pos_t bp = wci_yaml_pos(d, bn);
            return wc_error_at(WC_EINPUT, &bp,
                               "between must list exactly two ends");
        }
        for (int e = 0; e < 2; e++) {
            yaml_node_t *en =
                yaml_document_get_node(d->doc, bn->data.sequence.items.start[e]);
            if ((status = wci_yaml_expect(d, en, YAML_SCALAR_NODE, "a link end")))
                return status;
            ends->name[e] = strdup(wci_yaml_scalar(en));
            if (!ends->name[e])
                return wc_error(WC_EFAIL, "out of memory");
            ends->pos[e] = wci_yaml_pos(d, en);
        }
        if (kn) {
            wc_pos_t kp = wci_yaml_pos(d, kn);
            if ((status = wci_yaml_number(d, kn, "k", &l->k)) ||
                (status = wc_model_check_domain(WC_PARAM_K, &kp, "k", l->k)))
                return status;
        }
        if (cn) {
            wc_pos_t cp = wci_yaml_pos(d, cn);
            if ((status = wci_yaml_number(d, cn, "c", &l->c)) ||
                (status = wc_model_check_domain(WC_PARAM_C, &cp, "c", l->c)))
                return status;
        }
        if ((status = wci_model_load_contact(d, node, l)))
            return status;
    }
    return WC_OK;
}

static int load_observables(loader_t *L, const doc_t *d,
                            const yaml_node_t *map)
{
    static const char *const keys[] = {"num", "den", NULL};
    wc_model_t *M = L->model;
    yaml_node_pair_t *p;
    int status = wci_yaml_expect(d, map, YAML_MAPPING_NODE, "observables");
    if (status)
        return status;
    for (p = map->data.mapping.pairs.start; p < map->data.mapping.pairs.top;
         p++) {
        yaml_node_t *kn = yaml_document_get_node(d->doc, p->key);
        yaml_node_t *vn = yaml_document_get_node(d->doc, p->value);
        wc_pos_t pos = wci_yaml_pos(d, kn);
        if ((status = wci_yaml_expect(d, vn, YAML_MAPPING_NODE, "an observable")) ||
            (status = wci_yaml_check_keys(d, vn, keys, "observable")))
            return status;
        yaml_node_t *num = wci_yaml_get(d, vn, "num"), *den = wci_yaml_get(d, vn, "den");
        if (!num)
            return wc_error_at(WC_EINPUT, &pos, "observable has no 'num'");
        if ((status = grow((void **) &M->obs, &L->cap_obs, M->n_obs + 1,
                           sizeof *M->obs)) ||
            (status = grow((void **) &L->obs_ends, &L->cap_obs_ends,
                           M->n_obs + 1, sizeof *L->obs_ends)))
            return status;
        size_t j = M->n_obs;
        wc_observable_t *o = &M->obs[j];
        ends_t *oe = &L->obs_ends[j];
        memset(o, 0, sizeof *o);
        memset(oe, 0, sizeof *oe);
        o->pos = pos;
        if ((status = wci_yaml_name(d, kn, "observable name", &o->name)))
            return status;
        M->n_obs++;
        for (size_t i = 0; i < j; i++)
            if (strcmp(M->obs[i].name, o->name) == 0)
                return wc_error_at(WC_EINPUT, &pos,
                                   "duplicate observable name '%s'", o->name);
        yaml_node_t *en[2] = {num, den};
        for (int e = 0; e < 2; e++) {
            if (!en[e])
                continue;
            if ((status = wci_yaml_expect(d, en[e], YAML_SCALAR_NODE,
                                      e ? "den" : "num")))
                return status;
            oe->name[e] = strdup(wci_yaml_scalar(en[e]));
            if (!oe->name[e])
                return wc_error(WC_EFAIL, "out of memory");
            oe->pos[e] = wci_yaml_pos(d, en[e]);
        }
    }
    return WC_OK;
}

static int load_ground(loader_t *L, const doc_t *d, const yaml_node_t *map)
{
    static const char *const keys[] = {"amplitude", NULL};
    int status;
    wc_pos_t pos = wci_yaml_pos(d, map);
    if ((status = wci_yaml_expect(d, map, YAML_MAPPING_NODE, "ground")) ||
        (status = wci_yaml_check_keys(d, map, keys, "ground")))
        return status;
    if (L->ground_seen)
        return wc_error_at(WC_EINPUT, &pos,
                           "ground defined twice (first at %s:%lu:%lu)",
                           L->ground_pos.file, L->ground_pos.line,
                           L->ground_pos.col);
    L->ground_seen = 1;
    L->ground_pos = pos;
    yaml_node_t *an = wci_yaml_get(d, map, "amplitude");
    if (an) {
        wc_pos_t ap = wci_yaml_pos(d, an);
        if ((status = wci_yaml_number(d, an, "amplitude", &L->model->y0)))
            return status;
        if (L->model->y0 == 0)
            return wc_error_at(WC_EINPUT, &ap, "amplitude must not be 0");
    }
    return WC_OK;
}

/* Records file id (included at where) as loaded; a file on the chain is a
 * cycle, a file loaded before is included twice: both are input errors. */
static int enter_file(loader_t *L, wc_file_id_t id, const wc_pos_t *where,
                      const char *name)
{
    for (size_t i = 0; i < L->n_loaded; i++) {
        if (L->loaded[i].id.dev != id.dev || L->loaded[i].id.ino != id.ino)
            continue;
        for (size_t c = 0; c < L->n_chain; c++)
            if (L->chain[c] == i) { /* a cycle: name its chain */
                char chain[768] = "";
                size_t len = 0;
                for (size_t k = c; k < L->n_chain && len < sizeof chain; k++)
                    len += (size_t) snprintf(chain + len, sizeof chain - len,
                                             "%s -> ",
                                             L->model->files[L->chain[k]]);
                if (len < sizeof chain)
                    snprintf(chain + len, sizeof chain - len, "%s", name);
                return wc_error_at(WC_EINPUT, where, "include cycle: %s", chain);
            }
        const wc_pos_t *w = &L->loaded[i].where;
        if (w->line == 0)
            return wc_error_at(WC_EINPUT, where,
                               "'%s' is the model file itself (a file is "
                               "included once)",
                               name);
        return wc_error_at(WC_EINPUT, where,
                           "'%s' is already included at %s:%lu:%lu (a file is "
                           "included once)",
                           name, w->file, w->line, w->col);
    }
    if (L->n_loaded == WC_MODEL_MAX_FILES)
        return wc_error_at(WC_EINPUT, where, "more than %d model files",
                           WC_MODEL_MAX_FILES);
    L->loaded[L->n_loaded].id = id;
    L->loaded[L->n_loaded].where = *where;
    L->n_loaded++;
    return WC_OK;
}

static int load_include(loader_t *L, const doc_t *d, const yaml_node_t *node)
{
    const yaml_node_item_t *it, *end;
    yaml_node_item_t one;
    int status = WC_OK;
    if (node->type == YAML_SCALAR_NODE) {
        one = (yaml_node_item_t) (node - d->doc->nodes.start + 1);
        it = &one;
        end = &one + 1;
    } else if (node->type == YAML_SEQUENCE_NODE) {
        it = node->data.sequence.items.start;
        end = node->data.sequence.items.top;
    } else {
        return wci_yaml_expect(d, node, YAML_SEQUENCE_NODE, "include");
    }
    for (; it < end; it++) {
        yaml_node_t *fn = yaml_document_get_node(d->doc, *it);
        wc_pos_t fp = wci_yaml_pos(d, fn);
        char *buf = NULL, *path;
        size_t len = 0;
        wc_file_id_t id;
        if ((status = wci_yaml_expect(d, fn, YAML_SCALAR_NODE, "an include")))
            return status;
        if (L->depth >= WC_MODEL_MAX_INCLUDE)
            return wc_error_at(WC_EINPUT, &fp, "includes nested deeper than %d",
                               WC_MODEL_MAX_INCLUDE);
        path = wc_file_join(d->file, wci_yaml_scalar(fn));
        if (!path)
            return wc_error(WC_EFAIL, "out of memory");
        status = wc_file_read_id(path, WC_MODEL_MAX_BYTES, &buf, &len, &id);
        if (status) {
            char where[512];
            snprintf(where, sizeof where, "%s:%lu:%lu: include", fp.file,
                     fp.line, fp.col);
            free(path);
            return wc_error_prefix(status, where);
        }
        if (!(status = enter_file(L, id, &fp, path))) {
            L->depth++;
            status = load_buffer(L, path, buf, len);
            L->depth--;
        }
        free(path);
        free(buf);
        if (status)
            return status;
    }
    return WC_OK;
}

static int load_document(loader_t *L, const doc_t *d)
{
    static const char *const keys[] = {"description", "include", "ground",
                                       "masses",      "links",   "observables",
                                       "group",       "drive",   NULL};
    yaml_node_t *root = yaml_document_get_root_node(d->doc);
    yaml_node_t *n;
    int status;
    if (!root) {
        wc_pos_t pos = {d->file, 0, 0};
        return wc_error_at(WC_EINPUT, &pos, "empty model file");
    }
    if ((status = wci_yaml_expect(d, root, YAML_MAPPING_NODE, "a model")) ||
        (status = wci_yaml_check_keys(d, root, keys, "model")))
        return status;
    if ((n = wci_yaml_get(d, root, "description")) &&
        (status = wci_yaml_expect(d, n, YAML_SCALAR_NODE, "description")))
        return status;
    if ((n = wci_yaml_get(d, root, "include")) && (status = load_include(L, d, n)))
        return status;
    L->group = -1; /* this file's own group, set after its includes */
    if ((n = wci_yaml_get(d, root, "group")) && (status = group_of(L, d, n, &L->group)))
        return status;
    if ((n = wci_yaml_get(d, root, "drive")) && (L->drive_pos = wci_yaml_pos(d, n), 1) &&
        (status = L->depth ? wc_error_at(WC_EINPUT, &L->drive_pos, "drive: only the model "
                                         "file itself (not an include) names the driven mass")
                           : wci_yaml_name(d, n, "drive", &L->drive)))
        return status;
    if ((n = wci_yaml_get(d, root, "ground")) && (status = load_ground(L, d, n)))
        return status;
    if ((n = wci_yaml_get(d, root, "masses")) && (status = load_masses(L, d, n)))
        return status;
    if ((n = wci_yaml_get(d, root, "links")) && (status = load_links(L, d, n)))
        return status;
    if ((n = wci_yaml_get(d, root, "observables")) &&
        (status = load_observables(L, d, n)))
        return status;
    return WC_OK;
}

/* Adds a copy of name to model->files and returns it (NULL: no memory). */
static const char *intern_file(wc_model_t *M, const char *name)
{
    char **f = wc_realloc_n(M->files, (M->n_files + 1), 1, sizeof *f);
    if (!f)
        return NULL;
    M->files = f;
    f[M->n_files] = strdup(name);
    if (!f[M->n_files])
        return NULL;
    return f[M->n_files++];
}

static int load_buffer(loader_t *L, const char *name, const char *text,
                       size_t len)
{
    doc_t d;
    int status;
    d.file = intern_file(L->model, name);
    if (!d.file)
        return wc_error(WC_EFAIL, "out of memory");
    /* the file just entered (the last loaded) is on the chain while its
       includes load; a string without an identity has none */
    size_t saved_chain = L->n_chain;
    if (L->n_loaded > 0 && L->n_chain < sizeof L->chain / sizeof L->chain[0])
        L->chain[L->n_chain++] = L->n_loaded - 1;
    status = parse_buffer(L, &d, text, len);
    L->n_chain = saved_chain;
    return status;
}

static int parse_buffer(loader_t *L, doc_t *dp, const char *text, size_t len)
{
    yaml_parser_t parser;
    yaml_document_t doc, extra;
    doc_t d = *dp;
    int status;
    if (memchr(text, '\0', len)) {
        wc_pos_t pos = {d.file, 0, 0};
        return wc_error_at(WC_EINPUT, &pos, "binary data (NUL byte) in file");
    }
    if (!yaml_parser_initialize(&parser))
        return wc_error(WC_EFAIL, "out of memory");
    yaml_parser_set_input_string(&parser, (const unsigned char *) text, len);
    if (!yaml_parser_load(&parser, &doc)) {
        wc_pos_t pos = wci_yaml_parser_pos(&parser, d.file, text, len);
        if (parser.context)
            status = wc_error_at(WC_EINPUT, &pos, "%s %s",
                                 parser.problem ? parser.problem : "syntax error",
                                 parser.context);
        else
            status = wc_error_at(WC_EINPUT, &pos, "%s",
                                 parser.problem ? parser.problem : "syntax error");
        yaml_parser_delete(&parser);
        return status;
    }
    d.doc = &doc;
    status = load_document(L, &d);
    if (!status) {
        /* A second document in the stream is a mistake, not ignored. */
        if (!yaml_parser_load(&parser, &extra)) {
            wc_pos_t pos = wci_yaml_parser_pos(&parser, d.file, text, len);
            status = wc_error_at(WC_EINPUT, &pos, "%s",
                                 parser.problem ? parser.problem : "syntax error");
        } else {
            yaml_node_t *r = yaml_document_get_root_node(&extra);
            if (r) {
                doc_t d2 = {&extra, d.file};
                wc_pos_t pos = wci_yaml_pos(&d2, r);
                status = wc_error_at(WC_EINPUT, &pos,
                                     "more than one YAML document in file");
            }
            yaml_document_delete(&extra);
        }
    }
    yaml_document_delete(&doc);
    yaml_parser_delete(&parser);
    return status;
}

/* Appends each zener or maxwell link's branch as two internal links (see
 * wc_link_t): spring k1 from its first end to internal node n_mass + t,
 * damper c1 from there to its second end. */
static int add_branches(loader_t *L)
{
    wc_model_t *M = L->model;
    size_t nb = 0;
    for (size_t j = 0; j < M->n_link; j++)
        nb += M->link[j].model == WC_LINK_ZENER || M->link[j].model == WC_LINK_MAXWELL;
    M->n_branch = 0;
    M->n_link_all = M->n_link;
    M->n_dof = M->n_mass;
    if (!nb)
        return WC_OK;
    wc_link_t *t = wc_realloc_n(M->link, (M->n_link + 2 * nb), 1, sizeof *t);
    if (!t)
        return wc_error(WC_EFAIL, "out of memory");
    M->link = t;
    for (size_t j = 0; j < M->n_link; j++) {
        wc_link_t *l = &M->link[j];
        if (l->model != WC_LINK_ZENER && l->model != WC_LINK_MAXWELL)
            continue;
        size_t s = M->n_link_all, node = M->n_mass + M->n_branch;
        for (int e = 0; e < 2; e++) {
            wc_link_t *q = &M->link[s + (size_t) e];
            memset(q, 0, sizeof *q);
            q->pos = l->pos;
            q->group = l->group;
            q->model = WC_LINK_KELVIN;
            q->branch = WC_NONE;
            q->parent = j;
            q->a = e == 0 ? l->a : node;
            q->b = e == 0 ? node : l->b;
            q->rear = e == 1 && l->rear;
            q->k_path = q->k = e == 0 ? L->link_ends[j].k1 : 0;
            q->c_path = q->c = e == 1 ? L->link_ends[j].c1 : 0;
            if (!(q->name = strdup(l->name)))
                return wc_error(WC_EFAIL, "out of memory");
            M->n_link_all++; /* owns its name from here */
        }
        l->branch = s;
        M->n_branch++;
    }
    M->n_dof = M->n_mass + M->n_branch;
    return WC_OK;
}

static int resolve(loader_t *L)
{
    wc_model_t *M = L->model;
    for (size_t j = 0; j < M->n_link; j++) {
        const ends_t *le = &L->link_ends[j];
        size_t ends[2];
        for (int e = 0; e < 2; e++) {
            ends[e] = wc_model_find_mass(M, le->name[e]);
            if (ends[e] == WC_NONE)
                return wc_error_at(WC_EINPUT, &le->pos[e],
                                   "link '%s' joins unknown mass '%.64s'",
                                   M->link[j].name, le->name[e]);
        }
        if (ends[0] == ends[1])
            return wc_error_at(WC_EINPUT, &le->pos[1],
                               "link '%s' joins '%s' to itself",
                               M->link[j].name, le->name[0]);
        if (ends[0] == WC_GROUND) { /* keep ground as the second end */
            ends[0] = ends[1];
            ends[1] = WC_GROUND;
        }
        if (M->link[j].rear && ends[1] != WC_GROUND)
            return wc_error_at(WC_EINPUT, &M->link[j].pos,
                               "link '%s': input: rear is for links to ground",
                               M->link[j].name);
        if (M->link[j].radius > 0 && ends[1] != WC_GROUND)
            return wc_error_at(WC_EINPUT, &M->link[j].pos,
                               "link '%s': radius is for a wheel's link to ground",
                               M->link[j].name);
        M->link[j].a = ends[0];
        M->link[j].b = ends[1];
    }
    for (size_t j = 0; j < M->n_obs; j++) {
        wc_observable_t *o = &M->obs[j];
        const ends_t *oe = &L->obs_ends[j];
        for (int e = 0; e < 2; e++) {
            const char *nm = oe->name[e];
            size_t idx = nm ? wc_model_find_mass(M, nm) : WC_GROUND;
            if (idx == WC_NONE || (e == 0 && idx == WC_GROUND))
                return wc_error_at(WC_EINPUT, &oe->pos[e],
                                   "observable '%s' refers to unknown mass "
                                   "'%.64s'",
                                   o->name, nm);
            if (e == 0)
                o->num = idx;
            else
                o->den = idx;
        }
        if (wc_model_find_mass(M, o->name) != WC_NONE)
            return wc_error_at(WC_EINPUT, &o->pos,
                               "observable '%s' has the name of a mass",
                               o->name);
    }
    if (M->n_mass == 0) {
        wc_pos_t pos = {M->files[0], 0, 0};
        return wc_error_at(WC_EINPUT, &pos, "model has no masses");
    }
    for (size_t j = 0; j < M->n_link; j++) {
        M->link[j].k_path = M->link[j].k;
        M->link[j].c_path = M->link[j].c;
    }
    int status = add_branches(L);
    if (status)
        return status;
    wc_model_derive(M);
    for (size_t g = 0; g < M->n_group; g++)
        if (!(M->groups[g].body_mass > 0)) {
            wc_pos_t pos = {M->files[0], 0, 0};
            return wc_error_at(WC_EINPUT, &pos, "group '%s' has no masses",
                               M->groups[g].name);
        }
    /* a shaker's model reaches the ground by its driven mass: checked driven */
    return L->drive ? WC_OK : wc_model_check(M);
}

static void loader_free(loader_t *L)
{
    for (size_t j = 0; L->link_ends && j < L->model->n_link; j++)
        free(L->link_ends[j].name[0]), free(L->link_ends[j].name[1]);
    for (size_t j = 0; L->obs_ends && j < L->model->n_obs; j++)
        free(L->obs_ends[j].name[0]), free(L->obs_ends[j].name[1]);
    free(L->link_ends);
    free(L->obs_ends);
}

/* Loads text (the file name, with identity id when it is a file). */
static int load(const char *name, const char *text, size_t len,
                const wc_file_id_t *id, wc_model_t **out)
{
    loader_t *L = calloc(1, sizeof *L);
    int status;
    *out = NULL;
    if (!L || !(L->model = calloc(1, sizeof *L->model))) {
        free(L);
        return wc_error(WC_EFAIL, "out of memory");
    }
    L->model->y0 = 1.0;
    L->group = -1;
    wc_pos_t top = {name, 0, 0};
    status = id ? enter_file(L, *id, &top, name) : WC_OK;
    if (!status)
        status = load_buffer(L, name, text, len);
    if (!status)
        status = resolve(L);
    loader_free(L);
    if (!status && L->drive) /* the driven model is the model */
        status = wci_model_drive_named(&L->model, L->drive, &L->drive_pos);
    free(L->drive);
    if (status) {
        wc_model_free(L->model);
        free(L);
        return status;
    }
    *out = L->model;
    free(L);
    return WC_OK;
}

int wc_model_load_string(const char *name, const char *text, size_t len,
                         wc_model_t **out)
{
    return load(name, text, len, NULL, out);
}

int wc_model_load(const char *path, wc_model_t **out)
{
    char *buf = NULL;
    size_t len = 0;
    wc_file_id_t id;
    int status;
    *out = NULL;
    if ((status = wc_file_read_id(path, WC_MODEL_MAX_BYTES, &buf, &len, &id)))
        return status;
    status = load(path, buf, len, &id, out);
    free(buf);
    return status;
}

