/* model_contact.c: a link's keys about its contact in a model file (time
 * responses with contact that can be lost; see transient.h):
 *   input: front|rear               a link to ground's wheels (rear: delayed
 *                                   by wheelbase / speed)
 *   contact: unilateral|bilateral   unilateral: pushes, never pulls (kelvin,
 *                                   k > 0; default bilateral)
 *   stop: {gap: M, k: N/m, c: N s/m}  a second spring beyond gap m of
 *                                   compression from the static state
 *   radius: M                       the wheel's radius (links to ground) */
#include <string.h>

#include "csv.h"
#include "yaml_internal.h"

/* A link's keys input, contact, stop and radius (the radius is checked
 * against its ends in model_load.c's resolve). */
int wci_model_load_contact(const wci_yaml_doc_t *d, const yaml_node_t *node, wc_link_t *l)
{
    int status;
    yaml_node_t *cn = wci_yaml_get(d, node, "contact");
    if (cn) {
        wc_pos_t p = wci_yaml_pos(d, cn);
        if ((status = wci_yaml_expect(d, cn, YAML_SCALAR_NODE, "contact")))
            return status;
        if (strcmp(wci_yaml_scalar(cn), "unilateral") == 0)
            l->unilateral = 1;
        else if (strcmp(wci_yaml_scalar(cn), "bilateral") != 0)
            return wc_error_at(WC_EINPUT, &p, "contact must be unilateral or bilateral, "
                               "got '%.64s'", wci_yaml_scalar(cn));
        if (l->unilateral && l->model != WC_LINK_KELVIN)
            return wc_error_at(WC_EINPUT, &p, "a unilateral contact must be a kelvin link "
                               "(k, c): a %s link's branch keeps a force after it leaves",
                               wc_link_models[l->model].name);
        if (l->unilateral && !(l->k > 0))
            return wc_error_at(WC_EINPUT, &p, "a unilateral contact needs k > 0 (it carries "
                               "its static load on its spring)");
    }
    yaml_node_t *sn = wci_yaml_get(d, node, "stop");
    if (sn) {
        static const char *const skeys[] = {"gap", "k", "c", NULL};
        wc_pos_t p = wci_yaml_pos(d, sn);
        if ((status = wci_yaml_expect(d, sn, YAML_MAPPING_NODE, "stop")) ||
            (status = wci_yaml_check_keys(d, sn, skeys, "stop")))
            return status;
        yaml_node_t *gn = wci_yaml_get(d, sn, "gap"), *kn = wci_yaml_get(d, sn, "k");
        yaml_node_t *dn = wci_yaml_get(d, sn, "c");
        if (!gn || !kn)
            return wc_error_at(WC_EINPUT, &p, "a stop needs gap (m) and k (N/m)");
        wc_pos_t gp = wci_yaml_pos(d, gn), kp = wci_yaml_pos(d, kn);
        if ((status = wci_yaml_number(d, gn, "gap", &l->stop_gap)))
            return status;
        if (!(l->stop_gap >= 0 && l->stop_gap <= 10))
            return wc_error_at(WC_EINPUT, &gp, "a stop's gap must be within 0..10 m, got %s",
                               WC_G(l->stop_gap));
        if ((status = wci_yaml_number(d, kn, "k", &l->stop_k)))
            return status;
        if (!(l->stop_k > 0 && l->stop_k <= WC_MODEL_MAX_KC))
            return wc_error_at(WC_EINPUT, &kp, "a stop's k must be within 0..%g N/m (> 0), "
                               "got %s", WC_MODEL_MAX_KC, WC_G(l->stop_k));
        if (dn) {
            wc_pos_t dp = wci_yaml_pos(d, dn);
            if ((status = wci_yaml_number(d, dn, "c", &l->stop_c)))
                return status;
            if (!(l->stop_c >= 0 && l->stop_c <= WC_MODEL_MAX_KC))
                return wc_error_at(WC_EINPUT, &dp, "a stop's c must be within 0..%g N s/m, "
                                   "got %s", WC_MODEL_MAX_KC, WC_G(l->stop_c));
        }
        if (l->model == WC_LINK_FRACTIONAL)
            return wc_error_at(WC_EINPUT, &p, "a stop is for kelvin, zener and maxwell "
                               "links (time responses take no fractional link)");
    }
    yaml_node_t *in = wci_yaml_get(d, node, "input");
    if (in) {
        wc_pos_t ip = wci_yaml_pos(d, in);
        if ((status = wci_yaml_expect(d, in, YAML_SCALAR_NODE, "input")))
            return status;
        if (strcmp(wci_yaml_scalar(in), "rear") == 0)
            l->rear = 1;
        else if (strcmp(wci_yaml_scalar(in), "front") != 0)
            return wc_error_at(WC_EINPUT, &ip, "input must be front or rear, got '%.64s'",
                               wci_yaml_scalar(in));
    }
    yaml_node_t *rn = wci_yaml_get(d, node, "radius");
    if (rn) {
        wc_pos_t p = wci_yaml_pos(d, rn);
        if ((status = wci_yaml_number(d, rn, "radius", &l->radius)))
            return status;
        if (!(l->radius > 0 && l->radius <= 1))
            return wc_error_at(WC_EINPUT, &p, "a wheel's radius must be within 0..1 m "
                               "(> 0), got %s", WC_G(l->radius));
    }
    return WC_OK;
}
