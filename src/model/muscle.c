#include "fingerbench/model/muscle.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>
#include <gsl/gsl_poly.h>
#include <math.h>
#include <string.h>

fb_muscle_coeffs muscle_coeffs_paper(void)
{
    return (fb_muscle_coeffs){
        .tf1_n1 = -2.072,
        .tf1_n0 = 6.622,
        .tf1_d1 = 2.112,
        .tf1_d0 = 0.1259,
        .tf2_n1 = 0.02032,
        .tf2_n0 = 0.003318,
        .tf2_d0 = 0.2947,
    };
}

int muscle_check(const fb_muscle_coeffs *c, fb_error *err)
{
    const double all[] = {c->tf1_n1, c->tf1_n0, c->tf1_d1, c->tf1_d0,
                          c->tf2_n1, c->tf2_n0, c->tf2_d0};
    for (size_t i = 0; i < sizeof all / sizeof all[0]; i++)
        if (!isfinite(all[i]))
            return fb_fail(err, "muscle coefficients must be finite numbers");
    return 0;
}

void muscle_realise(const fb_muscle_coeffs *c, fb_muscle_ss *ss)
{
    memset(ss, 0, sizeof *ss);
    /* TF1 in controllable canonical form: states x1 and x2 = x1'. */
    ss->a[0][1] = 1.0;
    ss->a[1][0] = -c->tf1_d0;
    ss->a[1][1] = -c->tf1_d1;
    ss->b[1] = 1.0;
    ss->c_temp[0] = c->tf1_n0;
    ss->c_temp[1] = c->tf1_n1;
    /* TF2 driven by T = c_temp . x: x3' = -d0 x3 + T, F = n1 T + (n0 - n1 d0) x3. */
    ss->a[2][0] = c->tf1_n0;
    ss->a[2][1] = c->tf1_n1;
    ss->a[2][2] = -c->tf2_d0;
    ss->c_force[0] = c->tf2_n1 * c->tf1_n0;
    ss->c_force[1] = c->tf2_n1 * c->tf1_n1;
    ss->c_force[2] = c->tf2_n0 - c->tf2_n1 * c->tf2_d0;
}

/* The realisation is sparse (controllable canonical form): spelled out, it is a third of the
 * full 3x3 product, and this runs in every right-hand side. */
void muscle_derivative(const fb_muscle_ss *ss, const double x[3], double power, double dx[3])
{
    dx[0] = x[1];
    dx[1] = ss->a[1][0] * x[0] + ss->a[1][1] * x[1] + power;
    dx[2] = ss->a[2][0] * x[0] + ss->a[2][1] * x[1] + ss->a[2][2] * x[2];
}

static double dot3(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

double muscle_temperature(const fb_muscle_ss *ss, const double x[3])
{
    return dot3(ss->c_temp, x);
}

double muscle_force(const fb_muscle_ss *ss, const double x[3])
{
    return dot3(ss->c_force, x);
}

double muscle_dc_gain_tf1(const fb_muscle_coeffs *c)
{
    return c->tf1_n0 / c->tf1_d0;
}

double muscle_dc_gain_tf2(const fb_muscle_coeffs *c)
{
    return c->tf2_n0 / c->tf2_d0;
}

double muscle_dc_gain_chain(const fb_muscle_coeffs *c)
{
    return muscle_dc_gain_tf1(c) * muscle_dc_gain_tf2(c);
}

int muscle_poles(const fb_muscle_coeffs *c, double re[3], double im[3], fb_error *err)
{
    const double den[3] = {c->tf1_d0, c->tf1_d1, 1.0};
    double z[4];
    gsl_poly_complex_workspace *ws = gsl_poly_complex_workspace_alloc(3);
    if (!ws)
        return fb_fail(err, "out of memory for the polynomial solver");
    int status = gsl_poly_complex_solve(den, 3, ws, z);
    gsl_poly_complex_workspace_free(ws);
    if (status != GSL_SUCCESS)
        return fb_fail(err, "TF1 poles: %s", gsl_strerror(status));
    /* GSL leaves the order of the roots open; slowest first reads best. */
    int slow_first = hypot(z[0], z[1]) <= hypot(z[2], z[3]);
    for (int i = 0; i < 2; i++) {
        int k = slow_first ? i : 1 - i;
        re[i] = z[2 * k];
        im[i] = z[2 * k + 1];
    }
    re[2] = -c->tf2_d0;
    im[2] = 0.0;
    return 0;
}

static double first_order_zero(double n1, double n0)
{
    return n1 != 0.0 ? -n0 / n1 : NAN;
}

double muscle_zero_tf1(const fb_muscle_coeffs *c)
{
    return first_order_zero(c->tf1_n1, c->tf1_n0);
}

double muscle_zero_tf2(const fb_muscle_coeffs *c)
{
    return first_order_zero(c->tf2_n1, c->tf2_n0);
}

typedef struct driven {
    fb_muscle_ss ss;
    double t0, t1, p0, p1; /* the power's piece: linear, or flat when p1 = p0 */
} driven;

static int driven_rhs(double t, const double x[], double dx[], void *user)
{
    const driven *d = user;
    double power = d->p0 + (d->p1 - d->p0) * (t - d->t0) / (d->t1 - d->t0);
    muscle_derivative(&d->ss, x, power, dx);
    return GSL_SUCCESS;
}

int muscle_response(const fb_muscle_coeffs *c, const double *times, const double *power, int n,
                    bool linear, double *temp, double *force, fb_error *err)
{
    if (muscle_check(c, err))
        return -1;
    fb_gsl_errors_returned();
    driven d;
    muscle_realise(c, &d.ss);
    gsl_odeiv2_system sys = {driven_rhs, NULL, 3, &d};
    gsl_odeiv2_driver *drv =
        gsl_odeiv2_driver_alloc_y_new(&sys, gsl_odeiv2_step_rk8pd, 1e-3, 1e-12, 1e-11);
    if (!drv)
        return fb_fail(err, "out of memory for the muscle's solver");
    double x[3] = {0.0, 0.0, 0.0};
    int status = GSL_SUCCESS;
    for (int i = 0; i < n; i++) {
        if (i > 0) {
            /* each piece is smooth: the solver restarts at every sample */
            d = (driven){d.ss, times[i - 1], times[i], power[i - 1],
                         linear ? power[i] : power[i - 1]};
            double t = times[i - 1];
            gsl_odeiv2_driver_reset(drv);
            status = gsl_odeiv2_driver_apply(drv, &t, times[i], x);
            if (status != GSL_SUCCESS)
                break;
        }
        temp[i] = muscle_temperature(&d.ss, x);
        force[i] = muscle_force(&d.ss, x);
    }
    gsl_odeiv2_driver_free(drv);
    if (status != GSL_SUCCESS)
        return fb_fail(err, "the muscle's response failed: %s", gsl_strerror(status));
    return 0;
}
