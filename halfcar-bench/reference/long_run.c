/* The long run of issue 19 the way a C programmer would write it: the 8x8 of Table 1 written out
 * straight-line, a classic RK4 loop over the paper's step from rest, and the peaks and RMS of
 * bounce and pitch kept at every step. The yardstick `halfcar-bench/long-run.sh` times the CLI's
 * `halfcar simulate --vehicle 8x8 --speed 40 --t-end 1000 --dt 1e-4 --method rk4 --format
 * summary` against. The same right-hand side as `benches/common/reference.rs` and the loop of
 * `reference_run` in `benches/long_run.rs` but for when a wheel meets the step (see `heights`).
 *
 *   long_run_c [T_END [DT]]      defaults 1000 s and 1e-4 s
 *
 * Prints `bounce MAX MIN RMS` and `pitch MAX MIN RMS` (m, rad), over the samples t = k dt,
 * k = 0..steps, as the CLI's summary counts them. */

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

/* Axle positions of the 8x8, m from the centre of gravity, front positive (Table 1;
 * `vehicles/8x8.toml`). */
#define L1 2.38
#define L2 0.79
#define L3 (-0.79)
#define L4 (-2.38)

/* Table 1, as `Params::paper(4)` of `halfcar-core/src/params.rs`: PAPER_HULL_MASS,
 * PAPER_PITCH_INERTIA, PAPER_SUSPENSION_STIFFNESS, PAPER_SUSPENSION_DAMPING, PAPER_TYRE_STIFFNESS,
 * PAPER_WHEEL_MASS; the same on every axle. */
#define MB 11000.0    /* kg */
#define IY 57499.2    /* kg m^2 */
#define KB 200000.0   /* N/m */
#define CB 28000.0    /* N s/m */
#define KW 1250000.0  /* N/m */
#define MW 190.0      /* kg */

/* The paper's road: 0.1 m met by the front wheel at 1 s, at 40 km/h. */
#define STEP_H 0.1
#define STEP_T 1.0
#define SPEED (40.0 / 3.6)

#define N 12

static const double INV_MB = 1.0 / MB;
static const double INV_IY = 1.0 / IY;
static const double INV_MW = 1.0 / MW;

/* State: bounce, pitch, wheels 1..4, then their rates. */
static void rhs(const double *x, const double *zr, double *dx)
{
    const double zb = x[0], th = x[1], vb = x[6], om = x[7];
    const double f1 = KB * (zb + L1 * th - x[2]) + CB * (vb + L1 * om - x[8]);
    const double f2 = KB * (zb + L2 * th - x[3]) + CB * (vb + L2 * om - x[9]);
    const double f3 = KB * (zb + L3 * th - x[4]) + CB * (vb + L3 * om - x[10]);
    const double f4 = KB * (zb + L4 * th - x[5]) + CB * (vb + L4 * om - x[11]);
    dx[0] = vb;
    dx[1] = om;
    dx[2] = x[8];
    dx[3] = x[9];
    dx[4] = x[10];
    dx[5] = x[11];
    dx[6] = -(f1 + f2 + f3 + f4) * INV_MB;
    dx[7] = -(L1 * f1 + L2 * f2 + L3 * f3 + L4 * f4) * INV_IY;
    dx[8] = (f1 - KW * (x[2] - zr[0])) * INV_MW;
    dx[9] = (f2 - KW * (x[3] - zr[1])) * INV_MW;
    dx[10] = (f3 - KW * (x[4] - zr[2])) * INV_MW;
    dx[11] = (f4 - KW * (x[5] - zr[3])) * INV_MW;
}

/* The road under the wheels for the RK4 step that starts at t: wheel i meets the step at tau[i],
 * (L1 - l_i) / v after the front one. Every tau (1, 1.1431, 1.2853, 1.4284 s) is a step's end
 * at dt = 1e-4, so a step lies wholly before or after each jump, and the CLI, which steps to a jump
 * and never across it, takes all four stages of a step on the road it starts on. So this is asked
 * once a step, at its start. Asking at t + dt/2 and t + dt as well (as `reference_run` in
 * `benches/long_run.rs` does) lets the step that ends on a jump see it in its last stage, as if
 * the wheel met it dt/6 early: the bounce RMS at 10 s then differs from the CLI's by 9.5e-7
 * relative, against 1e-16 this way. A jump within 1e-9 dt of t counts as at t, the CLI's
 * tolerance, so that k dt falling an ulp short of tau does not put it a step late. */
static void heights(double t, double dt, const double *tau, double *zr)
{
    int i;
    for (i = 0; i < 4; i++)
        zr[i] = t >= tau[i] - 1e-9 * dt ? STEP_H : 0.0;
}

static double arg(const char *s, const char *name)
{
    char *end;
    double v;
    errno = 0;
    v = strtod(s, &end);
    if (end == s || *end != '\0' || errno != 0 || !(v > 0.0) || !isfinite(v)) {
        fprintf(stderr, "long_run_c: %s `%s`: allowed is a finite number > 0\n", name, s);
        exit(2);
    }
    return v;
}

int main(int argc, char **argv)
{
    const double l[4] = {L1, L2, L3, L4};
    double t_end = 1000.0, dt = 1e-4;
    double tau[4], x[N] = {0}, k1[N], k2[N], k3[N], k4[N], tmp[N], zr[4];
    double max_b, min_b, sq_b, max_p, min_p, sq_p;
    long steps, k;
    int i;

    if (argc > 3) {
        fprintf(stderr, "usage: long_run_c [T_END [DT]]\n");
        return 2;
    }
    if (argc > 1)
        t_end = arg(argv[1], "T_END");
    if (argc > 2)
        dt = arg(argv[2], "DT");
    /* As the CLI counts its steps (`SimOptions::steps`), so that a ratio an ulp short of a whole
     * number is not a step short. */
    steps = (long)floor(t_end / dt + 1e-9 + 1e-12 * (t_end / dt));
    for (i = 0; i < 4; i++)
        tau[i] = STEP_T + (L1 - l[i]) / SPEED;

    /* The state at t = 0 is a sample too, as in the CLI's summary. */
    max_b = min_b = x[0];
    max_p = min_p = x[1];
    sq_b = x[0] * x[0];
    sq_p = x[1] * x[1];
    for (k = 0; k < steps; k++) {
        const double t = (double)k * dt;
        heights(t, dt, tau, zr);
        rhs(x, zr, k1);
        for (i = 0; i < N; i++)
            tmp[i] = x[i] + 0.5 * dt * k1[i];
        rhs(tmp, zr, k2);
        for (i = 0; i < N; i++)
            tmp[i] = x[i] + 0.5 * dt * k2[i];
        rhs(tmp, zr, k3);
        for (i = 0; i < N; i++)
            tmp[i] = x[i] + dt * k3[i];
        rhs(tmp, zr, k4);
        for (i = 0; i < N; i++)
            x[i] += dt / 6.0 * (k1[i] + 2.0 * (k2[i] + k3[i]) + k4[i]);
        if (x[0] > max_b) max_b = x[0];
        if (x[0] < min_b) min_b = x[0];
        sq_b += x[0] * x[0];
        if (x[1] > max_p) max_p = x[1];
        if (x[1] < min_p) min_p = x[1];
        sq_p += x[1] * x[1];
    }
    printf("bounce %.17g %.17g %.17g\n", max_b, min_b, sqrt(sq_b / (double)(steps + 1)));
    printf("pitch %.17g %.17g %.17g\n", max_p, min_p, sqrt(sq_p / (double)(steps + 1)));
    return 0;
}
