/* check_model.c: YAML loading, composition, paths and input errors. */
#include <check.h>
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "error.h"
#include "file.h"
#include "frf.h"
#include "grid.h"
#include "model.h"
#include "peaks.h"
#include "series.h"
#include "suites.h"
#include "testutil.h"

static const char *const foam_masses[] = {
    "head",   "back", "torso", "thorax",     "diaphragm", "abdomen",
    "pelvis", "seat", "frame", "front_tire", "rear_tire"};
static const double foam_m[] = {5.5,  6.94, 33.33, 1.38, 0.46, 6.02,
                                27.7, 1.5,  15,    1.0,  1.6};

START_TEST(test_foam_composes)
{
    wc_model_t *m = tu_foam;
    ck_assert_uint_eq(m->n_mass, 11);
    ck_assert_uint_eq(m->n_link, 13);
    for (size_t i = 0; i < 11; i++) {
        ck_assert_str_eq(m->mass[i].name, foam_masses[i]);
        ck_assert_double_eq(m->mass[i].m, foam_m[i]);
    }
    ck_assert_uint_eq(m->n_obs, 1);
    ck_assert_str_eq(m->obs[0].name, "seat_transmissibility");
    ck_assert_uint_eq(m->obs[0].num, wc_model_find_mass(m, "seat"));
    ck_assert_uint_eq(m->obs[0].den, wc_model_find_mass(m, "frame"));
    ck_assert_double_eq(m->y0, 0.005);
    /* positions point into the included files */
    ck_assert_ptr_nonnull(strstr(m->mass[0].pos.file, "occupant/patil.yaml"));
    ck_assert_ptr_nonnull(strstr(m->mass[7].pos.file, "wheelchair/manual.yaml"));
    /* the accessors callers read the model by */
    ck_assert_uint_eq(wc_model_n_masses(m), m->n_mass);
    ck_assert_uint_eq(wc_model_n_links(m), m->n_link);
    ck_assert_uint_eq(wc_model_n_observables(m), m->n_obs);
    ck_assert_uint_eq(wc_model_n_dof(m), m->n_dof);
    for (size_t i = 0; i < m->n_mass; i++)
        ck_assert_ptr_eq(wc_model_mass(m, i), &m->mass[i]);
    for (size_t i = 0; i < m->n_link; i++)
        ck_assert_ptr_eq(wc_model_link(m, i), &m->link[i]);
    ck_assert_ptr_eq(wc_model_observable(m, 0), &m->obs[0]);
    ck_assert_ptr_null(wc_model_mass(m, m->n_mass));
    ck_assert_ptr_null(wc_model_link(m, m->n_link));
    ck_assert_ptr_null(wc_model_observable(m, m->n_obs));
    /* a zener link's internal spring and damper are not the model's links */
    wc_model_t *z = tu_model_file("params/foam_zener.yaml");
    ck_assert_uint_eq(wc_model_n_links(z), z->n_link);
    ck_assert_uint_gt(z->n_link_all, z->n_link);
    ck_assert_uint_eq(wc_model_n_dof(z), z->n_mass + z->n_branch);
    ck_assert_ptr_null(wc_model_link(z, z->n_link));
    wc_model_free(z);
}
END_TEST

START_TEST(test_paths)
{
    wc_model_t *m = tu_foam;
    double *v;
    ck_assert_int_eq(wc_model_param(m, "cushion.k", &v), WC_OK);
    ck_assert_double_eq(*v, 183200);
    ck_assert_int_eq(wc_model_param(m, "cushion.c", &v), WC_OK);
    ck_assert_double_eq(*v, 1689);
    ck_assert_int_eq(wc_model_param(m, "pelvis.m", &v), WC_OK);
    ck_assert_double_eq(*v, 27.7);
    ck_assert_int_eq(wc_model_param(m, "pelvis_seat.k", &v), WC_OK);
    ck_assert_double_eq(*v, 25500);
    ck_assert_int_eq(wc_model_param(m, "ground.amplitude", &v), WC_OK);
    ck_assert_double_eq(*v, 0.005);
    ck_assert_int_eq(wc_model_param(m, "cushion.m", &v), WC_EINPUT);
    ck_assert_int_eq(wc_model_param(m, "pelvis.k", &v), WC_EINPUT);
    ck_assert_int_eq(wc_model_param(m, "nothing.k", &v), WC_EINPUT);
    ck_assert_int_eq(wc_model_param(m, "cushion", &v), WC_EINPUT);
    ck_assert_int_eq(wc_model_param(m, ".k", &v), WC_EINPUT);

    ck_assert_int_eq(wc_model_assign(m, "cushion.k=2e5"), WC_OK);
    ck_assert_int_eq(wc_model_param(m, "cushion.k", &v), WC_OK);
    ck_assert_double_eq(*v, 2e5);
    ck_assert_int_eq(wc_model_assign(m, "head.m=6"), WC_OK);
    ck_assert_double_eq(m->mass[0].m, 6);
}
END_TEST


/* Link models: LINK.k1, LINK.c1 are the branch's internal spring and
 * damper; the paths a model has not are errors naming those it has; the
 * branch scales with its group's tissue; written and read back, and
 * copied, a model keeps its link models. */
START_TEST(test_link_model_paths)
{
    wc_model_t *m = tu_model_file("params/foam_zener.yaml");
    double *v;
    size_t ci = 0;
    while (strcmp(m->link[ci].name, "cushion") != 0)
        ci++;
    ck_assert_int_eq(m->link[ci].model, WC_LINK_ZENER);
    ck_assert_uint_eq(m->n_branch, 1);
    ck_assert_uint_eq(m->n_link_all, m->n_link + 2);
    ck_assert_uint_eq(m->n_dof, m->n_mass + 1);
    const wc_link_t *sp = &m->link[m->link[ci].branch], *dp = sp + 1;
    ck_assert_uint_eq(sp->a, m->link[ci].a);
    ck_assert_uint_eq(sp->b, m->n_mass);
    ck_assert_uint_eq(dp->a, m->n_mass);
    ck_assert_uint_eq(dp->b, m->link[ci].b);
    ck_assert_uint_eq(sp->parent, ci);
    ck_assert_int_eq(wc_model_param(m, "cushion.k1", &v), WC_OK);
    ck_assert_double_eq(*v, 60000);
    ck_assert_ptr_eq(v, &sp->k_path);
    ck_assert_int_eq(wc_model_param(m, "cushion.c1", &v), WC_OK);
    ck_assert_double_eq(*v, 3000);
    ck_assert_ptr_eq(v, &dp->c_path);
    ck_assert_int_eq(wc_model_param(m, "cushion.k", &v), WC_OK);
    ck_assert_double_eq(*v, 150000);
    ck_assert_int_eq(wc_model_param(m, "cushion.c", &v), WC_EINPUT);
    ck_assert_str_eq(wc_error_message(), "'cushion.c': cushion is a zener link, whose paths are "
                                         "cushion.k, .k1 and .c1");
    ck_assert_int_eq(wc_model_param(m, "pelvis_seat.k1", &v), WC_EINPUT);
    ck_assert_ptr_nonnull(strstr(wc_error_message(), "pelvis_seat is a kelvin link"));
    ck_assert_int_eq(wc_model_assign(m, "cushion.c1=0"), WC_EINPUT);
    ck_assert_ptr_nonnull(strstr(wc_error_message(), "cushion.c1 must be > 0"));
    ck_assert_int_eq(wc_model_assign(m, "cushion.k1=7e4"), WC_OK);
    ck_assert_double_eq(sp->k, 7e4);
    /* the occupant's tissue scaled with its body mass: a branch of an
       occupant link scales too */
    wc_model_free(m);
    m = tu_model("masses: [{name: a, m: 2, group: g}, {name: b, m: 3, group: g}]\n"
                 "links: [{name: s, between: [a, ground], k: 100},\n"
                 "        {name: t, between: [a, b], model: zener, k: 50, k1: 40, c1: 8, group: g}]\n");
    ck_assert_int_eq(wc_model_assign(m, "g.scale_tissue=1"), WC_OK);
    ck_assert_int_eq(wc_model_assign(m, "g.body_mass=10"), WC_OK);
    ck_assert_double_eq_tol(m->link[m->link[1].branch].k, 80, 1e-12);
    ck_assert_double_eq_tol(m->link[m->link[1].branch + 1].c, 16, 1e-12);
    ck_assert_double_eq_tol(m->link[1].k, 100, 1e-12);
    /* written and read back; copied */
    char *text = NULL;
    size_t len = 0;
    FILE *fp = open_memstream(&text, &len);
    ck_assert_int_eq(wc_model_write(m, fp, NULL), WC_OK);
    fclose(fp);
    ck_assert_ptr_nonnull(strstr(text, "{name: t, between: [a, b], model: zener, k: 100, k1: 80, c1: 16, group: g}"));
    wc_model_t *r = NULL, *c = NULL;
    ck_assert_int_eq(wc_model_load_string("written.yaml", text, len, &r), WC_OK);
    ck_assert_int_eq(wc_model_copy(m, &c), WC_OK);
    wc_model_t *both[2] = {r, c};
    for (int k = 0; k < 2; k++) {
        ck_assert_uint_eq(both[k]->n_dof, 3);
        ck_assert_uint_eq(both[k]->n_link_all, 4);
        ck_assert_double_eq_tol(both[k]->link[both[k]->link[1].branch].k, 80, 1e-12);
        ck_assert_double_eq_tol(both[k]->link[both[k]->link[1].branch + 1].c, 16, 1e-12);
        ck_assert_int_eq(both[k]->link[1].model, WC_LINK_ZENER);
    }
    free(text);
    wc_model_free(r);
    wc_model_free(c);
    /* saved to a file: the same text, read back; no temporary left; a
       file this process read is refused */
    char dir[] = "/tmp/wcfit-save-XXXXXX", path[64];
    ck_assert_ptr_nonnull(mkdtemp(dir));
    snprintf(path, sizeof path, "%s/m.yaml", dir);
    ck_assert_int_eq(wc_model_save(m, path, "a comment"), WC_OK);
    ck_assert_int_eq(wc_model_load(path, &r), WC_OK);
    ck_assert_double_eq_tol(r->link[r->link[1].branch].k, 80, 1e-12);
    ck_assert_int_eq(wc_model_save(m, path, NULL), WC_EINPUT); /* now an input */
    ck_assert_ptr_nonnull(strstr(wc_error_message(), "input"));
    FILE *in = fopen(path, "r");
    char line[64] = "";
    ck_assert_ptr_nonnull(fgets(line, sizeof line, in));
    fclose(in);
    ck_assert_str_eq(line, "# a comment\n");
    wc_model_free(r);
    snprintf(path, sizeof path, "%s/no/such.yaml", dir);
    ck_assert_int_eq(wc_model_save(m, path, NULL), WC_EINPUT);
    snprintf(path, sizeof path, "%s/m.yaml", dir);
    unlink(path);
    ck_assert_int_eq(rmdir(dir), 0); /* nothing else was left there */
    wc_model_free(m);
}
END_TEST

START_TEST(test_assign_errors)
{
    wc_model_t *m = tu_foam;
    struct {
        const char *arg, *msg;
    } cases[] = {
        {"foo.k=1", "foo.k=1: unknown path 'foo.k'"},
        {"cushion.k=abc", "cushion.k=abc: value 'abc' is not a finite"},
        {"cushion.k=", "cushion.k=: value '' is not a finite"},
        {"cushion.k=nan", "not a finite number"},
        {"cushion.k=1e999", "not a finite number"},
        {"cushion.k=-1", "cushion.k=-1: cushion.k must be >= 0, got -1"},
        {"cushion.c=-0.5", "cushion.c must be >= 0"},
        {"head.m=0", "head.m=0: head.m must be > 0, got 0"},
        {"ground.amplitude=0", "must not be 0"},
        {"cushion.k", "cushion.k: expected PATH=VALUE"},
        {"=5", "expected PATH=VALUE"},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        ck_assert_int_eq(wc_model_assign(m, cases[i].arg), WC_EINPUT);
        ck_assert_msg(strstr(wc_error_message(), cases[i].msg),
                      "for %s: got '%s'", cases[i].arg, wc_error_message());
    }
    /* values are unchanged by failed assignments */
    double *v;
    ck_assert_int_eq(wc_model_param(m, "cushion.k", &v), WC_OK);
    ck_assert_double_eq(*v, 183200);
    /* cutting every stiffness path to ground makes K singular */
    ck_assert_int_eq(wc_model_assign(m, "front_tire_ground.k=0"), WC_OK);
    ck_assert_int_eq(wc_model_assign(m, "rear_tire_ground.k=0"), WC_EINPUT);
    ck_assert_msg(strstr(wc_error_message(), "has no path of links with k > 0 "
                                             "to ground"),
                  "got '%s'", wc_error_message());
}
END_TEST

/* Each bad model: the start of the expected message after "bad.yaml:". */
static const struct {
    const char *yaml, *msg;
} bad[] = {
    {"masses: [{name: a, m: 1}\n", "bad.yaml:2:1: did not find expected"},
    {"", "bad.yaml: empty model file"},
    {"- 1\n", "bad.yaml:1:1: a model must be a mapping, got a list"},
    {"masses: [{name: a, m: 1}]\nlinkz: []\n",
     "bad.yaml:2:1: unknown key 'linkz' in model"},
    {"masses: [{name: a, m: 1, q: 2}]\n",
     "bad.yaml:1:26: unknown key 'q' in mass"},
    {"masses: [{m: 1}]\n", "bad.yaml:1:10: mass has no 'name'"},
    {"masses: [{name: a}]\n", "bad.yaml:1:10: mass has no 'm'"},
    {"masses: [{name: a, m: 1}, {name: a, m: 2}]\n",
     "bad.yaml:1:34: duplicate mass name 'a' (first defined at bad.yaml:1:10)"},
    {"masses: [{name: a, m: 0}]\n", "bad.yaml:1:23: m must be > 0, got 0"},
    {"masses: [{name: a, m: -3}]\n", "bad.yaml:1:23: m must be > 0, got -3"},
    {"masses: [{name: a, m: .nan}]\n",
     "bad.yaml:1:23: m must be a finite number, got '.nan'"},
    {"masses: [{name: a, m: nan}]\n", "m must be a finite number, got 'nan'"},
    {"masses: [{name: a, m: 1e999}]\n", "m must be a finite number, got '1e999'"},
    {"masses: [{name: a, m: heavy}]\n", "m must be a finite number, got 'heavy'"},
    {"masses: [{name: a, m: [1]}]\n", "bad.yaml:1:23: m must be a scalar, got a list"},
    {"masses: [{name: 'a.b', m: 1}]\n", "bad.yaml:1:17: invalid mass name 'a.b'"},
    {"masses: [{name: ground, m: 1}]\n", "'ground' is reserved"},
    {"masses: {a: 1}\n", "bad.yaml:1:9: masses must be a list, got a mapping"},
    {"masses: [{name: a, m: 1, m: 2}]\n", "bad.yaml:1:26: duplicate key 'm' in mass"},
    {"masses: [{name: a, m: 1}]\nlinks: [{name: l, between: [a, b], k: 1}]\n",
     "bad.yaml:2:32: link 'l' joins unknown mass 'b'"},
    {"masses: [{name: a, m: 1}]\nlinks: [{name: l, between: [a, ground], k: -1}]\n",
     "bad.yaml:2:44: k must be >= 0, got -1"},
    {"masses: [{name: a, m: 1}]\nlinks: [{name: l, between: [a, ground], k: 1, c: -2}]\n",
     "bad.yaml:2:50: c must be >= 0, got -2"},
    {"masses: [{name: a, m: 1}]\nlinks: [{name: l, between: [a, ground], k: .inf}]\n",
     "k must be a finite number, got '.inf'"},
    {"masses: [{name: a, m: 1}]\nlinks: [{name: l, between: [a], k: 1}]\n",
     "bad.yaml:2:28: between must list exactly two ends"},
    {"masses: [{name: a, m: 1}]\nlinks: [{name: l, between: [a, a], k: 1}]\n",
     "joins 'a' to itself"},
    {"masses: [{name: a, m: 1}]\nlinks: [{name: l, between: [a, ground]}]\n",
     "bad.yaml:2:9: link has neither 'k' nor 'c'"},
    {"masses: [{name: a, m: 1}]\nlinks: [{name: l, between: [a, ground], k: 1},"
     " {name: l, between: [a, ground], k: 2}]\n",
     "bad.yaml:2:55: duplicate link name 'l'"},
    {"masses: [{name: a, m: 1}, {name: b, m: 1}]\n"
     "links: [{name: l, between: [a, ground], k: 1}, {name: l2, between: [b, ground], c: 1}]\n",
     "bad.yaml:1:27: mass 'b' has no path of links with k > 0 to ground"},
    {"masses: [{name: a, m: 1}]\nlinks: [{name: l, between: [a, ground], k: 1}]\n"
     "observables: {t: {num: z}}\n",
     "bad.yaml:3:24: observable 't' refers to unknown mass 'z'"},
    {"masses: [{name: a, m: 1}]\nlinks: [{name: l, between: [a, ground], k: 1}]\n"
     "observables: {a: {num: a}}\n",
     "bad.yaml:3:15: observable 'a' has the name of a mass"},
    {"masses: [{name: a, m: 1}]\nlinks: [{name: l, between: [a, ground], k: 1}]\n"
     "observables: {t: {den: a}}\n",
     "bad.yaml:3:15: observable has no 'num'"},
    {"masses: []\n", "bad.yaml: model has no masses"},
    {"include: nothere.yaml\n", "bad.yaml:1:10: include: nothere.yaml: cannot open"},
    {"ground: {amplitude: 0}\n", "bad.yaml:1:21: amplitude must not be 0"},
    {"masses: [{name: a, m: 1}]\n---\nmasses: []\n",
     "bad.yaml:3:1: more than one YAML document"},
    {"a: &x [1]\nb: *y\n", "bad.yaml:2:4: found undefined alias"},
    /* link models: each with its own parameters, all of them */
    {"masses: [{name: a, m: 1}]\nlinks: [{name: l, between: [a, ground], model: voigt, k: 1}]\n",
     "bad.yaml:2:48: unknown link model 'voigt' (expected kelvin, zener, maxwell or fractional)"},
    {"masses: [{name: a, m: 1}]\nlinks: [{name: l, between: [a, ground], model: zener, k: 1, c1: 2}]\n",
     "bad.yaml:2:9: a zener link needs 'k1' (its parameters: k, k1 and c1)"},
    {"masses: [{name: a, m: 1}]\nlinks: [{name: l, between: [a, ground], model: zener, k: 1, c: 3, "
     "k1: 1, c1: 2}]\n",
     "bad.yaml:2:64: a zener link has no parameter 'c' (its parameters: k, k1 and c1)"},
    {"masses: [{name: a, m: 1}]\nlinks: [{name: l, between: [a, ground], model: maxwell, k: 1, k1: 1, "
     "c1: 2}]\n",
     "bad.yaml:2:60: a maxwell link has no parameter 'k' (its parameters: k1 and c1)"},
    {"masses: [{name: a, m: 1}]\nlinks: [{name: l, between: [a, ground], k: 1, k1: 1}]\n",
     "bad.yaml:2:51: a kelvin link has no parameter 'k1' (its parameters: k and c)"},
    {"masses: [{name: a, m: 1}]\nlinks: [{name: l, between: [a, ground], model: zener, k: 1, k1: 0, "
     "c1: 2}]\n",
     "bad.yaml:2:65: k1 must be within 0..1e+20 (> 0), got 0"},
    {"masses: [{name: a, m: 1}]\nlinks: [{name: l, between: [a, ground], model: maxwell, k1: 5, c1: -2}, "
     "{name: s, between: [a, ground], k: 1}]\n",
     "bad.yaml:2:68: c1 must be within 0..1e+20 (> 0), got -2"},
    /* a maxwell link carries no force at rest: no stiffness path */
    {"masses: [{name: a, m: 1}]\nlinks: [{name: l, between: [a, ground], model: maxwell, k1: 5, c1: 2}]\n",
     "bad.yaml:1:10: mass 'a' has no path of links with k > 0 to ground"},
    {"masses: [{name: a, m: 1}]\nlinks: [{name: l, between: [a, ground], model: [zener], k: 1}]\n",
     "bad.yaml:2:48: model must be a scalar, got a list"},
};

START_TEST(test_bad_models)
{
    char msg[1024];
    int status = tu_model_error(bad[_i].yaml, msg, sizeof msg);
    ck_assert_int_eq(status, WC_EINPUT);
    ck_assert_msg(strncmp(msg, bad[_i].msg, strlen(bad[_i].msg)) == 0 ||
                      (strncmp(bad[_i].msg, "bad.yaml", 8) != 0 &&
                       strstr(msg, bad[_i].msg)),
                  "case %d: expected '%s', got '%s'", _i, bad[_i].msg, msg);
}
END_TEST

START_TEST(test_missing_file)
{
    wc_model_t *m = NULL;
    ck_assert_int_eq(wc_model_load("/nonexistent/x.yaml", &m), WC_EINPUT);
    ck_assert_ptr_null(m);
    ck_assert_str_eq(wc_error_message(),
                     "/nonexistent/x.yaml: cannot open: No such file or directory");
    ck_assert_int_eq(wc_model_load(tu_path("params"), &m), WC_EINPUT);
    ck_assert_ptr_nonnull(strstr(wc_error_message(), "params: is a directory"));
}
END_TEST

START_TEST(test_defaults)
{
    wc_model_t *m = tu_model("masses: [{name: a, m: 2}]\n"
                             "links: [{name: s, between: [ground, a], k: 10}]\n"
                             "observables: {t: {num: a}}\n");
    ck_assert_double_eq(m->y0, 1.0);
    ck_assert_uint_eq(m->link[0].a, 0); /* ground is stored as the second end */
    ck_assert_uint_eq(m->link[0].b, WC_GROUND);
    ck_assert_double_eq(m->link[0].c, 0);
    ck_assert_uint_eq(m->obs[0].den, WC_GROUND);
    ck_assert_uint_eq(wc_model_find_observable(m, "t"), 0);
    ck_assert_uint_eq(wc_model_find_observable(m, "u"), WC_NONE);
    wc_model_free(m);
}
END_TEST

/* occupant.body_mass scales the occupant's masses from Table 1's 81.33 kg;
 * with occupant.scale_tissue 1 its links' k and c scale too. */
START_TEST(test_body_mass)
{
    wc_model_t *m = tu_foam;
    double *v;
    ck_assert_int_eq(wc_model_param(m, "occupant.body_mass", &v), WC_OK);
    ck_assert_double_eq_tol(*v, 81.33, 1e-12);
    double head = m->mass[0].m, seat = m->mass[7].m;
    double k7 = m->link[7].k, cushion = m->link[8].k;
    ck_assert_int_eq(wc_model_assign(m, "occupant.body_mass=100"), WC_OK);
    ck_assert_double_eq_tol(m->mass[0].m, head * 100 / 81.33, 1e-12);
    ck_assert_double_eq(m->mass[7].m, seat); /* the wheelchair is not scaled */
    ck_assert_double_eq(m->link[7].k, k7);   /* tissue not scaled by default */
    double total = 0;
    for (size_t i = 0; i < 7; i++)
        total += m->mass[i].m;
    ck_assert_double_eq_tol(total, 100, 1e-12);
    ck_assert_int_eq(wc_model_assign(m, "occupant.scale_tissue=1"), WC_OK);
    ck_assert_int_eq(wc_model_assign(m, "occupant.body_mass=50"), WC_OK);
    /* scaled from the path values, whatever was set before */
    ck_assert_double_eq_tol(m->link[7].k, k7 * 50 / 81.33, 1e-9); /* pelvis_seat */
    ck_assert_double_eq(m->link[8].k, cushion);            /* not occupant */
    ck_assert_int_eq(wc_model_assign(m, "occupant.body_mass=0"), WC_EINPUT);
    ck_assert_int_eq(wc_model_assign(m, "occupant.scale_tissue=2"), WC_EINPUT);
    ck_assert_int_eq(wc_model_assign(m, "wheelchair.body_mass=2"), WC_EINPUT);
}
END_TEST

/* Limits: more masses than WC_MODEL_MAX_MASSES is an input error. */
START_TEST(test_limits)
{
    size_t n = WC_MODEL_MAX_MASSES + 1, cap = 64 * n + 64, len = 0;
    char *y = malloc(cap), msg[1024];
    len += (size_t) snprintf(y + len, cap - len, "masses:\n");
    for (size_t i = 0; i < n; i++)
        len += (size_t) snprintf(y + len, cap - len, "  - {name: m%zu, m: 1}\n", i);
    ck_assert_int_eq(tu_model_error(y, msg, sizeof msg), WC_EINPUT);
    ck_assert_msg(strstr(msg, "more than 1000 masses"), "%s", msg);
    free(y);
}
END_TEST

START_TEST(test_parse_double)
{
    double v;
    ck_assert_int_eq(wc_parse_double("1.5e3", &v), 0);
    ck_assert_double_eq(v, 1500);
    ck_assert_int_eq(wc_parse_double(" 2 ", &v), 0);
    ck_assert_int_eq(wc_parse_double("", &v), -1);
    ck_assert_int_eq(wc_parse_double("1x", &v), -1);
    ck_assert_int_eq(wc_parse_double("inf", &v), -1);
    ck_assert_int_eq(wc_parse_double("-nan", &v), -1);
    ck_assert_int_eq(wc_parse_double("1e999", &v), -1);
    ck_assert_int_eq(wc_parse_double("1e-400", &v), 0); /* underflow is 0 */
    ck_assert_double_eq(v, 0);
}
END_TEST

/* The library from several threads on separate objects: each thread
 * loads its own models from files (the process's table of files read is
 * shared), builds, finds peaks, frees and forgets the files read (as a
 * host between jobs), 40 times; each thread's result
 * is the one a single thread gets, and ASan sees no race on the table
 * (it saw a double free there every run). */
typedef struct {
    int failures;
    double peak;
} thread_job_t;

static void *thread_job(void *arg)
{
    thread_job_t *job = arg;
    for (int it = 0; it < 40; it++) {
        wc_model_t *m = NULL;
        wc_system_t *sys = NULL;
        wc_frf_t *f = NULL;
        wc_grid_t g = {0, NULL};
        wc_peak_t pk[32];
        char path[4096]; /* tu_path's buffer is shared: not from threads */
        snprintf(path, sizeof path, "%s/%s", TOP_SRCDIR,
                 it % 2 ? "params/foam.yaml" : "params/foam_zener.yaml");
        if (wc_model_load(path, &m) ||
            wc_system_alloc(m, &sys) || wc_frf_alloc(wc_frf_direct, sys, &f) ||
            wc_grid_step(&g, 0.5, 15, 0.05) || wc_series_count(m) > 32 ||
            wc_peaks_find(f, m, &g, pk))
            job->failures++;
        else if (it % 2)
            job->peak = pk[wc_series_find(m, "seat_transmissibility")].peak;
        wc_grid_clear(&g);
        wc_frf_free(f);
        wc_system_free(sys);
        wc_model_free(m);
        wc_file_forget(); /* a host between jobs */
    }
    return NULL;
}

START_TEST(test_threads)
{
    thread_job_t one = {0, 0}, job[4] = {{0, 0}};
    thread_job(&one);
    ck_assert_int_eq(one.failures, 0);
    pthread_t t[4];
    for (int i = 0; i < 4; i++)
        ck_assert_int_eq(pthread_create(&t[i], NULL, thread_job, &job[i]), 0);
    for (int i = 0; i < 4; i++) {
        ck_assert_int_eq(pthread_join(t[i], NULL), 0);
        ck_assert_int_eq(job[i].failures, 0);
        ck_assert_double_eq(job[i].peak, one.peak);
    }
    wc_file_forget();
}
END_TEST

Suite *model_suite(void)
{
    Suite *s = suite_create("model");
    TCase *tc0 = tcase_create("core");
    tcase_add_checked_fixture(tc0, tu_foam_setup, tu_foam_teardown);
    tcase_add_test(tc0, test_foam_composes);
    tcase_add_test(tc0, test_threads);
    tcase_add_test(tc0, test_paths);
    tcase_add_test(tc0, test_link_model_paths);
    tcase_add_test(tc0, test_defaults);
    tcase_add_test(tc0, test_body_mass);
    suite_add_tcase(s, tc0);
    TCase *tc1 = tcase_create("limits");
    tcase_add_checked_fixture(tc1, tu_foam_setup, tu_foam_teardown);
    tcase_add_test(tc1, test_limits);
    tcase_add_test(tc1, test_parse_double);
    suite_add_tcase(s, tc1);
    TCase *tc2 = tcase_create("errors");
    tcase_add_checked_fixture(tc2, tu_foam_setup, tu_foam_teardown);
    tcase_add_test(tc2, test_assign_errors);
    tcase_add_loop_test(tc2, test_bad_models, 0, sizeof bad / sizeof bad[0]);
    tcase_add_test(tc2, test_missing_file);
    suite_add_tcase(s, tc2);
    return s;
}
