/* series.c: the series of a model (see series.h). */
#include "series.h"

#include <gsl/gsl_complex_math.h>

#include <string.h>

#include "error.h"
#include "frf.h"
#include "model_internal.h"

size_t wc_series_count(const wc_model_t *model)
{
    return model->n_mass + model->n_obs;
}

wc_series_t wc_series_of(const wc_model_t *model, size_t s)
{
    wc_series_t q = {s, WC_GROUND};
    if (s >= model->n_mass) {
        q.num = model->obs[s - model->n_mass].num;
        q.den = model->obs[s - model->n_mass].den;
    }
    return q;
}

size_t wc_series_find(const wc_model_t *model, const char *name)
{
    size_t i = wc_model_find_observable(model, name);
    if (i != WC_NONE)
        return model->n_mass + i;
    i = wc_model_find_mass(model, name);
    return i < model->n_mass ? i : WC_NONE;
}

const char *wc_series_name(const wc_model_t *model, size_t s)
{
    if (s == WC_SERIES_APPARENT_MASS)
        return WC_SERIES_APPARENT_MASS_NAME;
    return s < model->n_mass ? model->mass[s].name : model->obs[s - model->n_mass].name;
}

gsl_complex wc_series_complex(const wc_model_t *model, size_t s, const gsl_vector_complex *Y)
{
    if (s == WC_SERIES_APPARENT_MASS) { /* sum m_i Y_i */
        double re = 0, im = 0;
        for (size_t i = 0; i < model->n_mass; i++) {
            gsl_complex y = gsl_vector_complex_get(Y, i);
            re += model->mass[i].m * GSL_REAL(y);
            im += model->mass[i].m * GSL_IMAG(y);
        }
        return gsl_complex_rect(re, im);
    }
    return s < model->n_mass ? gsl_vector_complex_get(Y, s)
                             : wc_frf_observable(&model->obs[s - model->n_mass], Y);
}

double wc_series_value(const wc_model_t *model, size_t s, const gsl_vector_complex *Y,
                       double *phase_deg)
{
    gsl_complex z = wc_series_complex(model, s, Y);
    if (phase_deg)
        *phase_deg = wc_phase_deg(z);
    return gsl_complex_abs(z);
}

int wc_series_named(const wc_model_t *model, const char *name, const wc_pos_t *pos,
                    size_t *series)
{
    *series = wc_series_find(model, name);
    if (*series != WC_NONE)
        return WC_OK;
    if (name && strcmp(name, WC_SERIES_APPARENT_MASS_NAME) == 0) {
        *series = WC_SERIES_APPARENT_MASS;
        return WC_OK;
    }
    char known[512] = "";
    for (size_t j = 0; j < model->n_obs; j++) {
        if (j)
            strncat(known, ", ", sizeof known - strlen(known) - 1);
        strncat(known, model->obs[j].name, sizeof known - strlen(known) - 1);
    }
    return wc_error_at(WC_EINPUT, pos,
                       "unknown observable '%.64s' (model has: %s; or name a mass)",
                       name ? name : "", known[0] ? known : "none");
}

int wc_series_of_data(const wc_model_t *model, const wc_data_t *data, size_t *series)
{
    *series = WC_NONE;
    if (!data->observable) {
        if (model->n_obs == 0)
            return wc_error(WC_EINPUT,
                            "%s names no observable and the model defines none "
                            "(add '# observable: NAME')", data->file);
        *series = model->n_mass;
        return WC_OK;
    }
    return wc_series_named(model, data->observable, &data->observable_pos, series);
}
