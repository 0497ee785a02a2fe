/* integrate.c - one time step of the quadrotor model (paper Eqs. 55-56).
 *
 * Guarantees: allocation-free and lock-free (safe on the real-time job path); the
 * input is held constant over the step (zero-order hold, as a periodic task applies
 * it); on error (-EDOM: singular J in the full model, -EINVAL: unknown integrator)
 * the state is left exactly as it was.
 *
 *   euler                q_{k+1} = q_k + dt q'_k
 *                        q'_{k+1} = q'_k + dt q''(q_k, q'_k)       (the paper's method)
 *   semi-implicit-euler  q'_{k+1} = q'_k + dt q''(q_k, q'_k)
 *                        q_{k+1} = q_k + dt q'_{k+1}
 *   rk4                  classical Runge-Kutta on y = (q, q'), y' = (q', q''(q, q'))
 */
#include "rtf_quadrotor.h"

#include <errno.h>

static int step_euler(const struct rtf_quad_params *p, double dt,
		      const struct rtf_quad_input *in, struct rtf_quad_state *s)
{
	double a[6];
	int rc = rtf_quad_accel(p, s, in, a);
	if (rc < 0)
		return rc;
	for (int i = 0; i < 6; i++) {
		s->q[i] += dt * s->dq[i];
		s->dq[i] += dt * a[i];
	}
	return 0;
}

static int step_semi_implicit(const struct rtf_quad_params *p, double dt,
			      const struct rtf_quad_input *in, struct rtf_quad_state *s)
{
	double a[6];
	int rc = rtf_quad_accel(p, s, in, a);
	if (rc < 0)
		return rc;
	for (int i = 0; i < 6; i++) {
		s->dq[i] += dt * a[i];
		s->q[i] += dt * s->dq[i];
	}
	return 0;
}

/* k = (q', q'') at state y. */
static int deriv(const struct rtf_quad_params *p, const struct rtf_quad_state *y,
		 const struct rtf_quad_input *in, struct rtf_quad_state *k)
{
	for (int i = 0; i < 6; i++)
		k->q[i] = y->dq[i];
	return rtf_quad_accel(p, y, in, k->dq);
}

/* y = s + h k */
static void axpy(const struct rtf_quad_state *s, double h, const struct rtf_quad_state *k,
		 struct rtf_quad_state *y)
{
	for (int i = 0; i < 6; i++) {
		y->q[i] = s->q[i] + h * k->q[i];
		y->dq[i] = s->dq[i] + h * k->dq[i];
	}
}

static int step_rk4(const struct rtf_quad_params *p, double dt, const struct rtf_quad_input *in,
		    struct rtf_quad_state *s)
{
	struct rtf_quad_state k1, k2, k3, k4, y;
	int rc;
	if ((rc = deriv(p, s, in, &k1)) < 0)
		return rc;
	axpy(s, 0.5 * dt, &k1, &y);
	if ((rc = deriv(p, &y, in, &k2)) < 0)
		return rc;
	axpy(s, 0.5 * dt, &k2, &y);
	if ((rc = deriv(p, &y, in, &k3)) < 0)
		return rc;
	axpy(s, dt, &k3, &y);
	if ((rc = deriv(p, &y, in, &k4)) < 0)
		return rc;
	const double h6 = dt / 6.0;
	for (int i = 0; i < 6; i++) {
		s->q[i] += h6 * (k1.q[i] + 2.0 * k2.q[i] + 2.0 * k3.q[i] + k4.q[i]);
		s->dq[i] += h6 * (k1.dq[i] + 2.0 * k2.dq[i] + 2.0 * k3.dq[i] + k4.dq[i]);
	}
	return 0;
}

int rtf_quad_step(const struct rtf_quad_params *p, enum rtf_quad_integrator integ, double dt,
		  const struct rtf_quad_input *in, struct rtf_quad_state *s)
{
	switch (integ) {
	case RTF_QUAD_EULER:
		return step_euler(p, dt, in, s);
	case RTF_QUAD_SEMI_IMPLICIT_EULER:
		return step_semi_implicit(p, dt, in, s);
	case RTF_QUAD_RK4:
		return step_rk4(p, dt, in, s);
	}
	return -EINVAL;
}
