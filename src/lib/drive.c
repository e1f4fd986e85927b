/* drive.c: a model with one mass's motion prescribed (see drive.h). */
#include "drive.h"

#include <stdlib.h>
#include <string.h>

#include "error.h"
#include "file.h"
#include "model_internal.h"

/* Union-find over degrees of freedom, path halving. */
static size_t root(size_t *up, size_t i)
{
    while (up[i] != i)
        i = up[i] = up[up[i]];
    return i;
}

/* The other end of link l from d's side: its end that is not d. */
static size_t moved(size_t e, size_t d)
{
    return e == d ? WC_GROUND : e;
}

int wc_model_drive(const wc_model_t *src, size_t d, wc_model_t **out)
{
    *out = NULL;
    if (d == WC_GROUND)
        return wc_model_copy(src, out);
    if (d >= src->n_mass)
        return wc_error(WC_EINPUT, "the driven mass is not a mass of the model");
    size_t nd = src->n_dof;
    size_t *up = wc_malloc_n(nd, 1, sizeof *up), *newi = wc_malloc_n(nd, 1, sizeof *newi);
    unsigned char *grounded = calloc(nd ? nd : 1, 1);
    wc_model_t *c = NULL;
    int status = WC_OK;
    if (!up || !newi || !grounded) {
        status = wc_error(WC_EFAIL, "out of memory");
        goto cleanup;
    }
    /* components of the degrees of freedom once d is removed, and which of
       them reach the true ground */
    for (size_t i = 0; i < nd; i++)
        up[i] = i;
    for (size_t j = 0; j < src->n_link_all; j++) {
        const wc_link_t *l = &src->link[j];
        if (l->a != d && l->b != d && l->b != WC_GROUND)
            up[root(up, l->a)] = root(up, l->b);
    }
    for (size_t j = 0; j < src->n_link_all; j++) {
        const wc_link_t *l = &src->link[j];
        if (l->b == WC_GROUND && l->a != d)
            grounded[root(up, l->a)] = 1;
    }
    /* the kept masses, then the kept branches' nodes, renumbered */
    size_t nm = 0, nb = 0, nl = 0;
    for (size_t i = 0; i < src->n_mass; i++)
        newi[i] = i != d && !grounded[root(up, i)] ? nm++ : WC_NONE;
    if (nm == 0) {
        status = wc_error(WC_EINPUT, "driving '%s' leaves no mass free of the ground: "
                          "every other mass is also tied to ground", src->mass[d].name);
        goto cleanup;
    }
    /* a link is kept when its free end (the end that is not d) is kept */
#define KEPT(l) (moved((l)->a, d) != WC_GROUND ? newi[(l)->a] != WC_NONE                 \
                                             : (l)->b != WC_GROUND && newi[(l)->b] != WC_NONE)
    for (size_t j = 0; j < src->n_link; j++) {
        const wc_link_t *l = &src->link[j];
        if (!KEPT(l))
            continue;
        nl++;
        if (l->branch != WC_NONE)
            newi[src->n_mass + (l->branch - src->n_link) / 2] = nm + nb++;
    }
    if ((status = wc_model_copy(src, &c)))
        goto cleanup;
    free(c->driven);
    if (!(c->driven = strdup(src->mass[d].name))) {
        status = wc_error(WC_EFAIL, "out of memory");
        goto cleanup;
    }
    /* compact in place: masses, links (own, then the branches' two), obs */
    wc_mass_t *mass = c->mass;
    size_t k = 0;
    for (size_t i = 0; i < src->n_mass; i++) {
        if (newi[i] == WC_NONE) {
            free(mass[i].name);
            continue;
        }
        mass[k] = mass[i];
        mass[k].m_path = mass[k].m; /* the values src uses */
        k++;
    }
    wc_link_t *links = wc_malloc_n(nl + 2 * nb, 1, sizeof *links);
    if (!links) {
        for (size_t j = 0; j < c->n_link_all; j++)
            free(c->link[j].name);
        c->n_link_all = c->n_link = 0;
        c->n_mass = k;
        status = wc_error(WC_EFAIL, "out of memory");
        goto cleanup;
    }
    size_t own = 0, internal = nl;
    for (size_t j = 0; j < src->n_link; j++) {
        wc_link_t *l = &c->link[j];
        if (!KEPT(&src->link[j])) {
            free(l->name);
            if (l->branch != WC_NONE) {
                free(c->link[l->branch].name);
                free(c->link[l->branch + 1].name);
            }
            continue;
        }
        wc_link_t q = *l;
        /* the free end first, d's end to ground */
        size_t a = moved(l->a, d), b = moved(l->b, d);
        if (a == WC_GROUND) {
            a = b;
            b = WC_GROUND;
        }
        q.a = newi[a];
        q.b = b == WC_GROUND ? WC_GROUND : newi[b];
        if (l->a == d || l->b == d)
            q.rear = 0; /* d's motion is the input, not the rear track */
        q.k_path = q.k;
        q.c_path = q.c;
        q.parent = WC_NONE;
        if (l->branch != WC_NONE) {
            size_t node = newi[src->n_mass + (l->branch - src->n_link) / 2];
            wc_link_t sp = c->link[l->branch], dm = c->link[l->branch + 1];
            sp.a = q.a;      /* spring k1 from the free end to the node, */
            sp.b = node;
            dm.a = node;     /* damper c1 from the node to the other end */
            dm.b = q.b;
            sp.rear = 0;
            dm.rear = q.b == WC_GROUND && q.rear;
            sp.parent = dm.parent = own;
            sp.k_path = sp.k;
            sp.c_path = sp.c;
            dm.k_path = dm.k;
            dm.c_path = dm.c;
            q.branch = internal;
            links[internal++] = sp;
            links[internal++] = dm;
        }
        links[own++] = q;
    }
#undef KEPT
    free(c->link);
    c->link = links;
    c->n_mass = k;
    c->n_link = own;
    c->n_link_all = internal;
    c->n_branch = nb;
    c->n_dof = nm + nb;
    size_t no = 0;
    for (size_t j = 0; j < c->n_obs; j++) {
        wc_observable_t o = c->obs[j];
        size_t den = moved(o.den, d);
        if (newi[o.num] == WC_NONE || (den != WC_GROUND && newi[den] == WC_NONE)) {
            free(o.name);
            continue;
        }
        o.num = newi[o.num];
        o.den = den == WC_GROUND ? WC_GROUND : newi[den];
        c->obs[no++] = o;
    }
    c->n_obs = no;
    for (size_t g = 0; g < c->n_group; g++)
        c->groups[g].body_mass_set = 0;
    wc_model_derive(c);
    if ((status = wc_model_check(c)))
        goto cleanup;
    *out = c;
    c = NULL;
cleanup:
    wc_model_free(c);
    free(up);
    free(newi);
    free(grounded);
    return status;
}

int wc_model_drive_mass(const wc_model_t *src, const char *mass, wc_model_t **out)
{
    size_t d = mass ? wc_model_find_mass(src, mass) : WC_NONE;
    *out = NULL;
    if (d == WC_NONE || d == WC_GROUND)
        return wc_error(WC_EINPUT, "no mass '%.64s' in the model", mass ? mass : "");
    return wc_model_drive(src, d, out);
}

int wci_model_drive_named(wc_model_t **m, const char *mass, const wc_pos_t *pos)
{
    wc_model_t *driven = NULL;
    int status = wc_model_drive_mass(*m, mass, &driven);
    if (status) {
        char msg[1024];
        snprintf(msg, sizeof msg, "%s", wc_error_message());
        status = wc_error_at(status, pos, "drive: %s", msg);
    }
    wc_model_free(*m);
    *m = driven;
    return status;
}
