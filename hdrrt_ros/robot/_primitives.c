/* Batched clearance kernel of a robot and scene made of primitives.
 *
 * See hdrrt_ros/robot/primitives.py for the model layout and the contracts.
 *   pair_table(mi, md) -> bytes: the pairs as query_one reads them (see pair_t), made
 *                         once per model by the caller
 *   kernel(mi, md, table) -> PyCapsule: distances for other extensions (the motion
 *                         evaluation of hdrrt_ros/core/_motion.c; core/_kernel_api.h)
 *   distances(mi, md, table, q, est, low, low_min, valid) -> n_unsure (or -1 - first bad row)
 *     mi   int32 model:   header [n_joints, n_bodies, n_pairs, n_groups, nq],
 *                         joints [parent, q_index, axis (0 x, 1 y, 2 z)] per joint,
 *                         bodies [type, joint (-1: fixed)] per body,
 *                         pairs  [a, b, group] per pair, type(a) <= type(b), by group
 *     md   float64 model: joints: placement in the parent (R row-major 9, t 3) = 12 each,
 *                         bodies: BODY_STRIDE each (layout in place_body)
 *     q    float64 (m, nq) configurations
 *     est  float64 (m, n_groups) out: each group's minimum distance [m], best estimate
 *     low  float64 (m, n_groups) out: a lower bound of it, low <= exact <= est
 *          (both clamped at 0: contact)
 *     low_min float64 (m,) out: min over the groups of the unclamped low, clamped at 0
 *     valid   bool (m,) out: low_min > 0 (free in the exact model)
 *   n_unsure counts the rows whose lower bound says contact and estimate says free.
 *   Batches go in blocks of four configurations (query_four, vectors), the rest one at a
 *   time (query_one): the same numbers to the bit.
 *   use_simd(flag) -> bool: the blocks' AVX2 variant on or off (when the CPU has AVX2);
 *   SIMD: "avx2" or "none", what the CPU allows
 *   gradients(mi, md, table, q, groups, est, grad, status, pair) -> the number of rows with
 *                         a G_UNRESOLVED group (or -1 - first bad row)
 *     groups bool (n_groups,): the groups to compute (the others: est NaN, status G_SKIPPED)
 *     est    float64 (m, n_groups) out: as distances' est (the same numbers)
 *     grad   float64 (m, n_groups, nq) out: ∂est/∂q of the group's minimising pair, from
 *            its witness points and the joints' world axes (0 unless status is G_OK or G_GJK)
 *     status int32 (m, n_groups) out: G_OK (witness points in closed form), G_GJK (the
 *            minimum is a GJK pair's: witness points by gjk_witness, to its 1e-12 m gap),
 *            G_CONTACT (est 0), G_UNRESOLVED (no unique direction, GJK did not converge,
 *            or the witness points disagree with est: by more than WITNESS_TOL, or
 *            GJK_TOL + WITNESS_TOL for a GJK pair), G_SKIPPED (not in groups)
 *     pair   int32 (m, n_groups) out: index of the minimising pair in the model (-1: none)
 */
#define PY_SSIZE_T_CLEAN
#include <Python.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "../core/_kernel_api.h"
#include "../core/_buffers.h"

enum { T_SPHERE = 0, T_CAPSULE = 1, T_BOX = 2, T_CYLINDER = 3, T_HALFSPACE = 4 };
#define JOINT_STRIDE 12
#define BODY_STRIDE 16
#define WORLD_STRIDE 28
#define MAX_JOINTS 64
#define MAX_BODIES 128
#define MAX_PAIRS 2048
#define MAX_GROUPS 256
#define GJK_TOL 1e-7
#define GJK_MAX_IT 48
#define MAX_DEFERRED 64
#define LOW_MARGIN 1e-9

typedef struct { double r[9], t[3]; } tf_t;

static inline double dot3(const double *a, const double *b)
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static inline void tf_mul(const tf_t *a, const tf_t *b, tf_t *c)
{
    for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j)
            c->r[3 * i + j] = a->r[3 * i] * b->r[j] + a->r[3 * i + 1] * b->r[3 + j]
                + a->r[3 * i + 2] * b->r[6 + j];
        c->t[i] = a->r[3 * i] * b->t[0] + a->r[3 * i + 1] * b->t[1]
            + a->r[3 * i + 2] * b->t[2] + a->t[i];
    }
}

static inline void tf_point(const tf_t *a, const double *p, double *out)
{
    for (int i = 0; i < 3; ++i)
        out[i] = a->r[3 * i] * p[0] + a->r[3 * i + 1] * p[1] + a->r[3 * i + 2] * p[2] + a->t[i];
}


/* sin and cos of x with |x| ≲ 1e6: x = k π/2 + r, |r| ≤ π/4 (π/2 in three parts,
 * Cody–Waite), Taylor polynomials to r¹⁵ and r¹⁶ (remainders < 5e-17), quadrant by k */
static inline void fast_sincos(double x, double *s_out, double *c_out)
{
    const double two_over_pi = 0.63661977236758134308;
    const double p1 = 1.5707963267341256e+00, p2 = 6.0771005065061922e-11,
                 p3 = 2.0222662487959506e-21;
    /* round to nearest even without a libm call (SSE2 has no rounding instruction):
     * adding and subtracting 1.5·2⁵² leaves the rounded value for |x·2/π| < 2⁵¹,
     * the same number nearbyint returns in the default rounding mode */
    const double shift = 6755399441055744.0;
    double y = x * two_over_pi + shift;   /* not folded: no -ffast-math */
    double k = y - shift;
    double r = ((x - k * p1) - k * p2) - k * p3;
    double r2 = r * r;
    double s = r * (1.0 + r2 * (-1.0 / 6 + r2 * (1.0 / 120 + r2 * (-1.0 / 5040
             + r2 * (1.0 / 362880 + r2 * (-1.0 / 39916800 + r2 * (1.0 / 6227020800
             + r2 * (-1.0 / 1307674368000))))))));
    double c = 1.0 + r2 * (-0.5 + r2 * (1.0 / 24 + r2 * (-1.0 / 720 + r2 * (1.0 / 40320
             + r2 * (-1.0 / 3628800 + r2 * (1.0 / 479001600 + r2 * (-1.0 / 87178291200
             + r2 * (1.0 / 20922789888000))))))));
    int quadrant = (int)((long long)k & 3);
    switch (quadrant) {
    case 0: *s_out = s; *c_out = c; break;
    case 1: *s_out = c; *c_out = -s; break;
    case 2: *s_out = -s; *c_out = -c; break;
    default: *s_out = -c; *c_out = s; break;
    }
}

/* f ← f · Rot(axis, q): columns (u, v) of the two axes other than `axis` rotate */
static inline void rotate_about(tf_t *f, int axis, double s, double c)
{
    int u = (axis + 1) % 3, v = (axis + 2) % 3;
    for (int i = 0; i < 3; ++i) {
        double a = f->r[3 * i + u], b = f->r[3 * i + v];
        f->r[3 * i + u] = c * a + s * b;
        f->r[3 * i + v] = -s * a + c * b;
    }
}




/* squared distance of the segments (a1, b1), (a2, b2) of two capsule-like world bodies,
 * without branches: s from the lines' closest points (0 if parallel), then t optimal
 * for s, then s optimal for t, each clamped to [0, 1] (Ericson's RTCD 5.1.9 with its
 * two end cases folded into the last step; a sphere is a segment of length 0) */
static inline double capsule_core_sq(const double *w1, const double *w2)
{
    const double *a1 = w1 + 5, *b1 = w1 + 8, *a2 = w2 + 5, *b2 = w2 + 8;
    double d1[3], d2[3], r[3];
    for (int i = 0; i < 3; ++i) {
        d1[i] = b1[i] - a1[i]; d2[i] = b2[i] - a2[i]; r[i] = a1[i] - a2[i];
    }
    double a = dot3(d1, d1), e = dot3(d2, d2), b = dot3(d1, d2);
    double c = dot3(d1, r), f = dot3(d2, r), ia = w1[11], ie = w2[11];
    double denom = a * e - b * b;
    double s = denom > 1e-12 * a * e ? (b * f - c * e) / denom : 0.0;
    s = s < 0.0 ? 0.0 : (s > 1.0 ? 1.0 : s);
    double t = (b * s + f) * ie;
    t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
    s = (b * t - c) * ia;
    s = s < 0.0 ? 0.0 : (s > 1.0 ? 1.0 : s);
    double sq = 0.0;
    for (int i = 0; i < 3; ++i) {
        double x = r[i] + d1[i] * s - d2[i] * t;
        sq += x * x;
    }
    return sq;
}

/* World body (WORLD_STRIDE doubles):
 *   [0..2] bounding-sphere centre, [3] its radius (inflation included), [4] inflation r
 *   sphere:   [5..7] centre, [8..10] centre again
 *   capsule:  [5..7] a, [8..10] b, [11] 1 / ‖b − a‖² (0 for a sphere: a = b)
 *   box:      [5..7] centre, [8..16] R (columns: box axes), [17..19] half extents
 *   cylinder: [5..7] centre, [8..16] R (column 2: axis), [17] radius, [18] half length,
 *             [19..21], [22..24] ends of its axis segment
 *   halfspace: [5..7] unit normal n, [8] offset d: the solid n·x ≤ d (bounding radius huge)
 */
static void support(int type, const double *w, const double *d, double *out)
{
    switch (type) {
    case T_SPHERE:
        out[0] = w[5]; out[1] = w[6]; out[2] = w[7];
        return;
    case T_CAPSULE: {
        const double *a = w + 5, *b = w + 8;
        const double *p = (dot3(a, d) >= dot3(b, d)) ? a : b;
        out[0] = p[0]; out[1] = p[1]; out[2] = p[2];
        return;
    }
    case T_BOX: {
        const double *c = w + 5, *r = w + 8, *h = w + 17;
        out[0] = c[0]; out[1] = c[1]; out[2] = c[2];
        for (int k = 0; k < 3; ++k) {
            double ax[3] = {r[k], r[3 + k], r[6 + k]};
            double sgn = dot3(ax, d) >= 0 ? h[k] : -h[k];
            out[0] += sgn * ax[0]; out[1] += sgn * ax[1]; out[2] += sgn * ax[2];
        }
        return;
    }
    case T_CYLINDER: {
        /* rim point: centre ± h·axis + r·(in-plane direction of d), in the
         * cylinder's own frame so that it stays on the rim when d is almost
         * along the axis; the cap's centre when d is along it */
        const double *c = w + 5, *r = w + 8;
        double x = r[0] * d[0] + r[3] * d[1] + r[6] * d[2];
        double y = r[1] * d[0] + r[4] * d[1] + r[7] * d[2];
        double z = r[2] * d[0] + r[5] * d[1] + r[8] * d[2];
        double rad = w[17], hl = z >= 0 ? w[18] : -w[18];
        double rho = sqrt(x * x + y * y);
        double k = rho > 1e-300 ? rad / rho : 0.0;
        x *= k; y *= k;
        for (int i = 0; i < 3; ++i)
            out[i] = c[i] + r[3 * i] * x + r[3 * i + 1] * y + r[3 * i + 2] * hl;
        return;
    }
    }
}

/* closest point to the origin of a simplex of 1-4 points; reduces it in place.
 * Returns 1 when the origin is inside a tetrahedron (intersection). */
static int closest_on_simplex(double (*s)[3], int *n, double *v)
{
    if (*n == 1) {
        memcpy(v, s[0], sizeof(double) * 3);
        return 0;
    }
    if (*n == 2) {
        double *a = s[1], *b = s[0];   /* a: newest */
        double ab[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
        double t = -dot3(a, ab), dd = dot3(ab, ab);
        if (t <= 0 || dd <= 0) {
            memcpy(s[0], a, sizeof(double) * 3); *n = 1;
            memcpy(v, a, sizeof(double) * 3);
            return 0;
        }
        if (t >= dd) {
            *n = 1; memcpy(v, b, sizeof(double) * 3);
            return 0;
        }
        t /= dd;
        for (int i = 0; i < 3; ++i) v[i] = a[i] + t * ab[i];
        return 0;
    }
    if (*n == 3) {
        /* Ericson 5.1.5, closest point on triangle abc to p = origin */
        double *a = s[2], *b = s[1], *c = s[0];
        double ab[3], ac[3], ap[3], bp[3], cp[3];
        for (int i = 0; i < 3; ++i) {
            ab[i] = b[i] - a[i]; ac[i] = c[i] - a[i]; ap[i] = -a[i]; bp[i] = -b[i];
            cp[i] = -c[i];
        }
        double d1 = dot3(ab, ap), d2 = dot3(ac, ap);
        if (d1 <= 0 && d2 <= 0) {
            memcpy(s[0], a, 24); *n = 1; memcpy(v, a, 24); return 0;
        }
        double d3 = dot3(ab, bp), d4 = dot3(ac, bp);
        if (d3 >= 0 && d4 <= d3) {
            memcpy(s[0], b, 24); *n = 1; memcpy(v, b, 24); return 0;
        }
        double vc = d1 * d4 - d3 * d2;
        if (vc <= 0 && d1 >= 0 && d3 <= 0) {
            double t = d1 / (d1 - d3);
            for (int i = 0; i < 3; ++i) v[i] = a[i] + t * ab[i];
            double aa[3], bb[3];
            memcpy(aa, a, 24); memcpy(bb, b, 24);
            memcpy(s[0], bb, 24); memcpy(s[1], aa, 24); *n = 2;
            return 0;
        }
        double d5 = dot3(ab, cp), d6 = dot3(ac, cp);
        if (d6 >= 0 && d5 <= d6) {
            memcpy(s[0], c, 24); *n = 1; memcpy(v, c, 24); return 0;
        }
        double vb = d5 * d2 - d1 * d6;
        if (vb <= 0 && d2 >= 0 && d6 <= 0) {
            double t = d2 / (d2 - d6);
            for (int i = 0; i < 3; ++i) v[i] = a[i] + t * ac[i];
            double aa[3];
            memcpy(aa, a, 24);
            /* keep c (s[0]) and a */
            memcpy(s[1], aa, 24); *n = 2;
            return 0;
        }
        double va = d3 * d6 - d5 * d4;
        if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
            double t = (d4 - d3) / ((d4 - d3) + (d5 - d6));
            for (int i = 0; i < 3; ++i) v[i] = b[i] + t * (c[i] - b[i]);
            double bb[3];
            memcpy(bb, b, 24);
            memcpy(s[1], bb, 24); *n = 2;   /* c, b */
            return 0;
        }
        double den = 1.0 / (va + vb + vc);
        double vv = vb * den, ww = vc * den;
        for (int i = 0; i < 3; ++i) v[i] = a[i] + ab[i] * vv + ac[i] * ww;
        return 0;
    }
    /* tetrahedron: s[3] newest. Check the faces through the newest point */
    {
        double best = INFINITY, bv[3], bs[3][3];
        int bn = 0, outside_any = 0;
        static const int faces[4][3] = {{0, 1, 3}, {1, 2, 3}, {2, 0, 3}, {0, 1, 2}};
        static const int opp[4] = {2, 0, 1, 3};
        for (int f = 0; f < 4; ++f) {
            double *p0 = s[faces[f][0]], *p1 = s[faces[f][1]], *p2 = s[faces[f][2]];
            double *po = s[opp[f]];
            double e1[3], e2[3], nrm[3];
            for (int i = 0; i < 3; ++i) { e1[i] = p1[i] - p0[i]; e2[i] = p2[i] - p0[i]; }
            nrm[0] = e1[1] * e2[2] - e1[2] * e2[1];
            nrm[1] = e1[2] * e2[0] - e1[0] * e2[2];
            nrm[2] = e1[0] * e2[1] - e1[1] * e2[0];
            double so = dot3(nrm, po) - dot3(nrm, p0);      /* opposite vertex side */
            double sx = -dot3(nrm, p0);                     /* origin side */
            if (so * sx > 0)
                continue;                                   /* origin on the inner side */
            outside_any = 1;
            double t[3][3];
            memcpy(t[0], p0, 24); memcpy(t[1], p1, 24); memcpy(t[2], p2, 24);
            int tn = 3;
            double tv[3];
            closest_on_simplex(t, &tn, tv);
            double d = dot3(tv, tv);
            if (d < best) {
                best = d; memcpy(bv, tv, 24); memcpy(bs, t, sizeof(bs)); bn = tn;
            }
        }
        if (!outside_any)
            return 1;
        memcpy(v, bv, 24);
        memcpy(s, bs, sizeof(double) * 3 * bn);
        *n = bn;
        return 0;
    }
}

/* GJK distance between the cores (points, segments, boxes, cylinders) of two world
 * bodies, from the search direction d0: *est = ‖v‖ for a point v of A − B (an upper
 * bound), *low = max over the iterations of w·v̂ (a lower bound: every x in A − B has
 * x·v̂ ≥ w·v̂ for the support point w in −v̂). Stops when they are GJK_TOL apart. */
static void gjk(int ta, const double *wa, int tb, const double *wb, const double *d0,
                double *est, double *low)
{
    double s[4][3], v[3], w[3], pa[3], pb[3], nv[3];
    int n = 0;
    memcpy(v, d0, sizeof v);
    if (dot3(v, v) < 1e-24) { v[0] = 1.0; v[1] = v[2] = 0.0; }
    double lb = 0.0;
    for (int it = 0; it < GJK_MAX_IT; ++it) {
        for (int i = 0; i < 3; ++i) nv[i] = -v[i];
        support(ta, wa, nv, pa);
        support(tb, wb, v, pb);
        for (int i = 0; i < 3; ++i) w[i] = pa[i] - pb[i];
        double vn = sqrt(dot3(v, v)), bound = dot3(v, w) / vn;
        if (bound > lb) lb = bound;
        if (n > 0 && vn - lb <= GJK_TOL)
            break;
        int dup = 0;
        for (int k = 0; k < n; ++k)
            dup |= s[k][0] == w[0] && s[k][1] == w[1] && s[k][2] == w[2];
        if (dup)
            break;
        memcpy(s[n], w, sizeof w); ++n;
        if (closest_on_simplex(s, &n, v) || dot3(v, v) < 1e-24) {
            *est = 0.0; *low = 0.0;     /* the cores touch */
            return;
        }
    }
    *est = sqrt(dot3(v, v));
    *low = lb < *est ? lb : *est;
}

/* distance from a point p (box frame) to the box [-h, h] */
static inline double point_box_sq_local(const double *p, const double *h)
{
    double s = 0.0;
    for (int i = 0; i < 3; ++i) {
        double e = fabs(p[i]) - h[i];
        if (e > 0.0) s += e * e;
    }
    return s;
}

static inline void to_box_frame(const double *w, const double *x, double *out)
{
    /* w: box world body; out = Rᵀ (x − c) */
    const double *c = w + 5, *r = w + 8;
    double d[3] = {x[0] - c[0], x[1] - c[1], x[2] - c[2]};
    out[0] = r[0] * d[0] + r[3] * d[1] + r[6] * d[2];
    out[1] = r[1] * d[0] + r[4] * d[1] + r[7] * d[2];
    out[2] = r[2] * d[0] + r[5] * d[1] + r[8] * d[2];
}

/* squared distance from the segment p0 + t d, t in [0, 1] (box frame) to the box [-h, h]:
 * f(t) = Σ_i max(0, |p0_i + t d_i| − h_i)² is convex and quadratic between the
 * breakpoints p0_i + t d_i = ±h_i; the minimum over each piece is closed form, and the
 * pieces are visited from t = 0 until one has its minimum before its right end */
static double segment_box_sq_local(const double *p0, const double *d, const double *h,
                                   double *t_best)
{
    double ts[8];
    int n = 0;
    ts[n++] = 0.0;
    for (int i = 0; i < 3; ++i) {
        if (d[i] == 0.0) continue;
        double inv = 1.0 / d[i];
        double ta = (h[i] - p0[i]) * inv, tb = (-h[i] - p0[i]) * inv;
        if (ta > 0.0 && ta < 1.0) ts[n++] = ta;
        if (tb > 0.0 && tb < 1.0) ts[n++] = tb;
    }
    ts[n++] = 1.0;
    /* insertion sort of the inner breakpoints */
    for (int i = 2; i < n - 1; ++i) {
        double x = ts[i];
        int j = i - 1;
        while (j > 0 && ts[j] > x) { ts[j + 1] = ts[j]; --j; }
        ts[j + 1] = x;
    }
    double best = INFINITY;
    for (int k = 0; k + 1 < n; ++k) {
        double lo = ts[k], hi = ts[k + 1];
        double mid = 0.5 * (lo + hi);
        double qa = 0.0, qb = 0.0;
        double e[3];
        int act[3];
        for (int i = 0; i < 3; ++i) {
            double x = p0[i] + mid * d[i];
            act[i] = x > h[i] ? 1 : (x < -h[i] ? -1 : 0);
            e[i] = act[i] ? p0[i] - act[i] * h[i] : 0.0;
            if (act[i]) { qa += d[i] * d[i]; qb += d[i] * e[i]; }
        }
        double t = qa > 0.0 ? -qb / qa : lo;
        t = t < lo ? lo : (t > hi ? hi : t);
        double f = 0.0;
        for (int i = 0; i < 3; ++i) {
            if (!act[i]) continue;
            double x = e[i] + t * d[i];
            f += x * x;
        }
        if (f < best) { best = f; if (t_best != NULL) *t_best = t; }
        /* f is convex: a minimum short of the piece's right end is the global one */
        if (best == 0.0 || t < hi) break;
    }
    return best;
}

/* closest points of segments p1-q1, p2-q2 (Ericson, RTCD 5.1.9); returns squared distance */
static double segment_segment_closest(const double *p1, const double *q1, const double *p2,
                                      const double *q2, double *c1, double *c2, double *t2)
{
    double d1[3], d2[3], r[3];
    for (int i = 0; i < 3; ++i) {
        d1[i] = q1[i] - p1[i]; d2[i] = q2[i] - p2[i]; r[i] = p1[i] - p2[i];
    }
    double a = dot3(d1, d1), e = dot3(d2, d2), f = dot3(d2, r), s, t;
    const double eps = 1e-18;
    if (a <= eps && e <= eps) {
        s = t = 0.0;
    } else if (a <= eps) {
        s = 0.0; t = f / e; t = t < 0 ? 0 : (t > 1 ? 1 : t);
    } else {
        double c = dot3(d1, r);
        if (e <= eps) {
            t = 0.0; s = -c / a; s = s < 0 ? 0 : (s > 1 ? 1 : s);
        } else {
            double b = dot3(d1, d2), denom = a * e - b * b;
            s = denom > 0.0 ? (b * f - c * e) / denom : 0.0;
            s = s < 0 ? 0 : (s > 1 ? 1 : s);
            t = (b * s + f) / e;
            if (t < 0.0) {
                t = 0.0; s = -c / a; s = s < 0 ? 0 : (s > 1 ? 1 : s);
            } else if (t > 1.0) {
                t = 1.0; s = (b - c) / a; s = s < 0 ? 0 : (s > 1 ? 1 : s);
            }
        }
    }
    double sq = 0.0;
    for (int i = 0; i < 3; ++i) {
        c1[i] = p1[i] + d1[i] * s; c2[i] = p2[i] + d2[i] * t;
        double x = c1[i] - c2[i];
        sq += x * x;
    }
    *t2 = t;
    return sq;
}

/* distance of two sphere/capsule world bodies, or cutoff when they are at least cutoff
 * apart (squared distance ≥ (cutoff + radii)²: it cannot lower a group's minimum, no
 * square root) */
static inline double capsule_pair(const double *wa, const double *wb, double cutoff)
{
    double ra = wa[4], rb = wb[4];
    double sq = capsule_core_sq(wa, wb), reach = cutoff + ra + rb;
    if (reach > 0.0 && sq >= reach * reach)
        return cutoff;
    return sqrt(sq) - ra - rb;
}

/* Distance of a pair, type(a) <= type(b): closed form for spheres, capsules and
 * capsule/sphere–box; GJK for cylinders, started from the closest points of the
 * cylinder's enclosing capsule (axis segment, its radius), whose distance is a lower
 * bound: if that bound is not below `cutoff` the pair cannot be a group's minimum
 * and GJK is skipped (*est = *low = that bound). */
static int pair_distance(int ta, const double *wa, int tb, const double *wb, double cutoff,
                         int defer, double *est, double *low)
{
    double ra = wa[4], rb = wb[4];
    if (tb == T_HALFSPACE) {
        /* exact: the body's deepest point along −n, n·s − d */
        double m[3] = {-wb[5], -wb[6], -wb[7]}, sp[3];
        support(ta, wa, m, sp);
        *est = *low = dot3(wb + 5, sp) - wb[8] - ra;
        return 0;
    }
    if (tb <= T_CAPSULE) {
        *est = *low = capsule_pair(wa, wb, cutoff);
        return 0;
    }
    if (tb == T_BOX && ta <= T_CAPSULE) {
        double p0[3], p1[3], sq;
        to_box_frame(wb, wa + 5, p0);
        if (ta == T_SPHERE) {
            sq = point_box_sq_local(p0, wb + 17);
        } else {
            to_box_frame(wb, wa + 8, p1);
            double d[3] = {p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2]};
            sq = segment_box_sq_local(p0, d, wb + 17, NULL);
        }
        *est = *low = sqrt(sq) - ra - rb;
        return 0;
    }
    /* cylinder (b) against a sphere, capsule, box or cylinder (a) */
    const double *cc = wb + 5, *cr = wb + 8, *axa = wb + 19, *axb = wb + 22;
    double rad = wb[17], hl = wb[18], d0[3], bound;
    if (ta == T_SPHERE) {
        /* closed form: radial and axial excess in the cylinder's frame */
        double p[3] = {wa[5] - cc[0], wa[6] - cc[1], wa[7] - cc[2]};
        double x = cr[0] * p[0] + cr[3] * p[1] + cr[6] * p[2];
        double y = cr[1] * p[0] + cr[4] * p[1] + cr[7] * p[2];
        double z = cr[2] * p[0] + cr[5] * p[1] + cr[8] * p[2];
        double er = sqrt(x * x + y * y) - rad, ez = fabs(z) - hl;
        er = er > 0.0 ? er : 0.0;
        ez = ez > 0.0 ? ez : 0.0;
        *est = *low = sqrt(er * er + ez * ez) - ra;
        return 0;
    }
    if (ta == T_BOX) {
        /* separating face normals of the box: each gives a lower bound, exact when the
         * cylinder's support point beyond the best face projects inside that face */
        const double *bc = wa + 5, *br = wa + 8, *bh = wa + 17;
        double best = -INFINITY, sp[3], s_best[3] = {0.0, 0.0, 0.0}, n_best[3] = {1.0, 0.0, 0.0};
        int face = 0;
        for (int i = 0; i < 3; ++i) {
            double n[3] = {br[i], br[3 + i], br[6 + i]};
            double side = (cc[0] - bc[0]) * n[0] + (cc[1] - bc[1]) * n[1] + (cc[2] - bc[2]) * n[2];
            if (side < 0.0) { n[0] = -n[0]; n[1] = -n[1]; n[2] = -n[2]; }
            double m[3] = {-n[0], -n[1], -n[2]};
            support(T_CYLINDER, wb, m, sp);
            double sep = (sp[0] - bc[0]) * n[0] + (sp[1] - bc[1]) * n[1]
                + (sp[2] - bc[2]) * n[2] - bh[i];
            if (sep > best) {
                best = sep; face = i;
                memcpy(s_best, sp, sizeof sp); memcpy(n_best, n, sizeof n);
            }
        }
        bound = best - rb;
        if (best > 0.0) {
            double p[3];
            to_box_frame(wa, s_best, p);
            int inside = 1;
            for (int j = 0; j < 3; ++j)
                if (j != face && fabs(p[j]) > bh[j]) inside = 0;
            if (inside) {
                *est = *low = bound;
                return 0;
            }
        }
        d0[0] = -n_best[0]; d0[1] = -n_best[1]; d0[2] = -n_best[2];
        if (defer) {
            /* an upper bound: the distance from one point of the cylinder to the box */
            double p[3];
            to_box_frame(wa, s_best, p);
            *est = sqrt(point_box_sq_local(p, bh)) - rb;
            *low = bound;
            return 1;
        }
    } else {
        /* the cylinder's enclosing capsule (axis segment, radius): a lower bound, exact
         * when its closest point lies on the lateral surface (strictly inside the axis
         * segment), which the cylinder shares */
        double ca[3], cb[3], t, s = 0.5, sq;
        double extra = rad;
        if (ta == T_CAPSULE) {
            sq = segment_segment_closest(wa + 5, wa + 8, axa, axb, ca, cb, &t);
        } else {   /* cylinder–cylinder */
            sq = segment_segment_closest(wa + 19, wa + 22, axa, axb, ca, cb, &t);
            double t1;
            segment_segment_closest(axa, axb, wa + 19, wa + 22, cb, ca, &t1);
            s = t1;
            extra += wa[17];
        }
        bound = sqrt(sq) - extra - ra - rb;
        const double eps = 1e-9;
        if (t > eps && t < 1.0 - eps && s > eps && s < 1.0 - eps) {
            *est = *low = bound;
            return 0;
        }
        for (int i = 0; i < 3; ++i) d0[i] = ca[i] - cb[i];
        if (defer) {
            /* an upper bound: the distance between a point of each body (for a capsule,
             * to the lateral point of the cylinder facing it; else the axis points) */
            double pc[3];
            memcpy(pc, cb, sizeof pc);
            if (ta == T_CAPSULE) {
                double u[3] = {cr[2], cr[5], cr[8]}, x = dot3(d0, u);
                double perp[3] = {d0[0] - x * u[0], d0[1] - x * u[1], d0[2] - x * u[2]};
                double pn = sqrt(dot3(perp, perp));
                if (pn > 1e-12)
                    for (int i = 0; i < 3; ++i) pc[i] += rad * perp[i] / pn;
            }
            double dd[3] = {ca[0] - pc[0], ca[1] - pc[1], ca[2] - pc[2]};
            *est = sqrt(dot3(dd, dd)) - ra;
            *low = bound;
            return 1;
        }
    }
    if (bound >= cutoff) {
        *est = *low = bound;
        return 0;
    }
    double e, l;
    gjk(ta, wa, tb, wb, d0, &e, &l);
    *est = e - ra - rb;
    l -= ra + rb;
    *low = l > bound ? l : bound;
    return 0;
}



/* Body records (BODY_STRIDE doubles, in the frame of its joint or of the root):
 *   sphere:   centre 3, radius
 *   capsule:  a 3, b 3, radius, half length
 *   box:      R 9, t 3, half extents 3, bounding radius
 *   cylinder: R 9 (column 2: axis), t 3, radius, half length, bounding radius
 *   halfspace: unit normal 3, offset (the solid n·x ≤ offset) */
static void place_body(int type, const double *p, const tf_t *f, double *w)
{
    switch (type) {
    case T_SPHERE:      /* a degenerate capsule: a = b */
        tf_point(f, p, w + 5);
        memcpy(w, w + 5, 3 * sizeof(double));
        memcpy(w + 8, w + 5, 3 * sizeof(double));
        w[3] = w[4] = p[3];
        w[11] = 0.0;
        break;
    case T_CAPSULE:
        tf_point(f, p, w + 5);
        tf_point(f, p + 3, w + 8);
        for (int i = 0; i < 3; ++i) w[i] = 0.5 * (w[5 + i] + w[8 + i]);
        w[3] = p[7] + p[6];
        w[4] = p[6];
        w[11] = p[7] > 0.0 ? 0.25 / (p[7] * p[7]) : 0.0;   /* 1 / ‖b − a‖² */
        break;
    case T_HALFSPACE: {
        double n[3] = {f->r[0] * p[0] + f->r[1] * p[1] + f->r[2] * p[2],
                       f->r[3] * p[0] + f->r[4] * p[1] + f->r[5] * p[2],
                       f->r[6] * p[0] + f->r[7] * p[1] + f->r[8] * p[2]};
        memcpy(w + 5, n, sizeof n);
        w[8] = p[3] + dot3(n, f->t);
        w[0] = w[1] = w[2] = 0.0;
        w[3] = 1e150;      /* never pruned: every pair with it is evaluated (cheap) */
        w[4] = 0.0;
        break;
    }
    case T_BOX:
    case T_CYLINDER: {
        tf_t local, placed;
        memcpy(local.r, p, 9 * sizeof(double));
        memcpy(local.t, p + 9, 3 * sizeof(double));
        tf_mul(f, &local, &placed);
        memcpy(w + 5, placed.t, 3 * sizeof(double));
        memcpy(w + 8, placed.r, 9 * sizeof(double));
        memcpy(w, placed.t, 3 * sizeof(double));
        w[4] = 0.0;
        if (type == T_BOX) {
            memcpy(w + 17, p + 12, 3 * sizeof(double));
            w[3] = p[15];
        } else {
            w[17] = p[12]; w[18] = p[13]; w[3] = p[14];
            for (int i = 0; i < 3; ++i) {
                w[19 + i] = placed.t[i] - p[13] * placed.r[3 * i + 2];
                w[22 + i] = placed.t[i] + p[13] * placed.r[3 * i + 2];
            }
        }
        break;
    }
    }
}

static const tf_t IDENTITY = {{1, 0, 0, 0, 1, 0, 0, 0, 1}, {0, 0, 0}};

/* Place every moving body for configuration q (FK over the joint tree); frames
 * (MAX_JOINTS) receives each joint's world placement after its rotation */
static void place_bodies(const int *mi, const double *md, const double *q, double *world,
                         tf_t *frames)
{
    int nj = mi[0], nb = mi[1];
    const int *jt = mi + 5, *bt = jt + 3 * nj;
    const double *jd = md, *bd = md + JOINT_STRIDE * nj;
    for (int j = 0; j < nj; ++j) {
        const double *p = jd + JOINT_STRIDE * j;
        tf_t local;
        memcpy(local.r, p, 9 * sizeof(double));
        memcpy(local.t, p + 9, 3 * sizeof(double));
        int parent = jt[3 * j];
        if (parent < 0)
            frames[j] = local;
        else
            tf_mul(&frames[parent], &local, &frames[j]);
        double sj, cj;
        fast_sincos(q[jt[3 * j + 1]], &sj, &cj);
        rotate_about(&frames[j], jt[3 * j + 2], sj, cj);
    }
    for (int b = 0; b < nb; ++b) {
        int joint = bt[2 * b + 1];
        if (joint >= 0)
            place_body(bt[2 * b], bd + BODY_STRIDE * b, &frames[joint], world + WORLD_STRIDE * b);
    }
}

static void fixed_bodies(const int *mi, const double *md, double *world)
{
    int nj = mi[0], nb = mi[1];
    const int *bt = mi + 5 + 3 * nj;
    const double *bd = md + JOINT_STRIDE * nj;
    for (int b = 0; b < nb; ++b)
        if (bt[2 * b + 1] < 0)
            place_body(bt[2 * b], bd + BODY_STRIDE * b, &IDENTITY, world + WORLD_STRIDE * b);
}

/* A collision pair as query_one reads it, built once per model (pair_table):
 * the bodies' offsets into the world array, their kinds, whether the broad phase is a
 * point–box distance (b a box, a not), and the pair's reach: the bounding radii that the
 * broad phase subtracts (w[3] of both bodies, or of a alone against a box). The bounding
 * radii do not depend on q, so reach and reach² are the same numbers query_one used to
 * recompute per configuration. */
typedef struct {
    int wa, wb, ta, tb, box;
    double reach, reach2;
} pair_t;

/* bounding radius w[3] of a body record, as place_body writes it */
static double body_reach(int type, const double *p)
{
    switch (type) {
    case T_SPHERE: return p[3];
    case T_CAPSULE: return p[7] + p[6];
    case T_BOX: return p[15];
    case T_CYLINDER: return p[14];
    default: return 1e150;
    }
}

/* the pair table, and each group's first pair (group_start[g] .. group_start[g + 1]) */
static void pair_table(const int *mi, const double *md, pair_t *pairs, int *group_start)
{
    int nj = mi[0], nb = mi[1], np = mi[2], ng = mi[3];
    const int *bt = mi + 5 + 3 * nj, *pt = bt + 2 * nb;
    const double *bd = md + JOINT_STRIDE * nj;
    int k = 0;
    for (int g = 0; g < ng; ++g) {
        group_start[g] = k;
        for (; k < np && pt[3 * k + 2] == g; ++k) {
            int a = pt[3 * k], b = pt[3 * k + 1];
            pair_t *p = &pairs[k];
            p->wa = WORLD_STRIDE * a;
            p->wb = WORLD_STRIDE * b;
            p->ta = bt[2 * a];
            p->tb = bt[2 * b];
            p->box = p->tb == T_BOX && p->ta != T_BOX;
            double ra = body_reach(p->ta, bd + BODY_STRIDE * a);
            p->reach = p->box ? ra : ra + body_reach(p->tb, bd + BODY_STRIDE * b);
            p->reach2 = p->reach * p->reach;
        }
    }
    group_start[ng] = k;
}

/* One pair of query_one's sequence: skipped when its bounding spheres put it at least the
 * running minimum best_e away; else its distance lowers best_e (best_j its pair) and best_l,
 * or it waits in deferred (a cylinder pair that needs GJK: its lower bound in deferred_low,
 * its upper bound already in best_e). gap2: the pair's broad-phase squared distance */
static inline void group_pair(const pair_t *pairs, const double *world, double gap2, int j,
                              double *best_e, double *best_l, int *best_j, int *deferred,
                              double *deferred_low, int *n_deferred)
{
    const pair_t *p = &pairs[j];
    double r = *best_e + p->reach;      /* skip: centres ≥ best + radii apart */
    if (r > 0.0 && gap2 >= r * r)
        return;
    double e, l;
    int later = 0;
    if (p->tb <= T_CAPSULE)             /* most pairs: inline */
        e = l = capsule_pair(world + p->wa, world + p->wb, *best_e);
    else
        later = pair_distance(p->ta, world + p->wa, p->tb, world + p->wb, *best_e,
                              *n_deferred < MAX_DEFERRED, &e, &l);
    if (later) {
        deferred[*n_deferred] = j;
        deferred_low[(*n_deferred)++] = l;
    }
    if (e < *best_e) { *best_e = e; *best_j = j; }
    if (!later && l < *best_l) *best_l = l;
}

/* One configuration: every group's minimum distance, est and low.
 *
 * Pairs are pruned exactly: a pair is evaluated only when its bounding spheres (or bounding sphere
 * against the box) allow a distance below the group's best estimate so far, the
 * one with the smallest allowance first; pairs that need GJK wait until every other
 * pair has lowered that estimate. A skipped pair's distance is at least the best
 * estimate, so est stays the minimum of the evaluated pairs' estimates and low a
 * lower bound of every pair's distance. */
static void query_one(const int *mi, const double *md, const pair_t *pairs,
                      const int *group_start, const double *q, double *world,
                      tf_t *frames, const char *mask, double *est, double *low, int *arg)
{
    int ng = mi[3];
    double gap2[MAX_PAIRS];
    int cand[MAX_PAIRS];
    place_bodies(mi, md, q, world, frames);
    for (int g = 0; g < ng; ++g) {
        if (mask != NULL && !mask[g]) {
            /* a group not asked for (gradients): not computed */
            est[g] = low[g] = NAN;
            arg[g] = -1;
            continue;
        }
        double best_e = INFINITY, best_l = INFINITY;
        int k = group_start[g], k1 = group_start[g + 1], first = -1;
        double first_key = INFINITY;
        for (int j = k; j < k1; ++j) {
            const pair_t *p = &pairs[j];
            const double *wa = world + p->wa, *wb = world + p->wb;
            double d2;
            if (p->box) {
                double c[3];
                to_box_frame(wb, wa, c);
                d2 = point_box_sq_local(c, wb + 17);
            } else {
                double dx = wa[0] - wb[0], dy = wa[1] - wb[1], dz = wa[2] - wb[2];
                d2 = dx * dx + dy * dy + dz * dz;
            }
            gap2[j] = d2;
            double key = d2 - p->reach2;
            if (key < first_key) { first_key = key; first = j; }
        }
        int deferred[MAX_DEFERRED], n_deferred = 0;
        double deferred_low[MAX_DEFERRED];
        int best_j = -1;
        if (first >= 0) {
            group_pair(pairs, world, gap2[first], first, &best_e, &best_l, &best_j, deferred,
                       deferred_low, &n_deferred);
            /* the others in table order. Those the estimate after the first pair already
             * prunes are dropped here without a branch: the estimate only decreases (and
             * the sequence stops at 0), so they would be pruned when reached too */
            int n = 0;
            if (best_e > 0.0) {
                double b0 = best_e;
                for (int j = k; j < k1; ++j) {
                    double r = b0 + pairs[j].reach;
                    cand[n] = j;
                    n += (gap2[j] < r * r) & (j != first);
                }
            }
            for (int i = 0; i < n && best_e > 0.0; ++i)
                group_pair(pairs, world, gap2[cand[i]], cand[i], &best_e, &best_l, &best_j,
                           deferred, deferred_low, &n_deferred);
        }
        for (int j = 0; j < n_deferred; ++j) {
            double l = deferred_low[j];
            if (l < best_e && best_e > 0.0) {
                const pair_t *p = &pairs[deferred[j]];
                double e;
                pair_distance(p->ta, world + p->wa, p->tb, world + p->wb, best_e, 0, &e, &l);
                if (e < best_e) { best_e = e; best_j = deferred[j]; }
            }
            if (l < best_l) best_l = l;
        }
        est[g] = best_e;
        if (arg != NULL)
            arg[g] = best_j;
        /* a margin for the rounding of the placements (~1e-15 m) */
        low[g] = (best_l < best_e ? best_l : best_e) - LOW_MARGIN;
    }
}

/* Four configurations at once (distances, batches of four or more).
 *
 * The same sequence as query_one for each of the four (lanes), with the sphere/capsule
 * pairs, most of the model, taken for the four together in vectors: each lane's step is
 * query_one's, the same decisions (stopped at contact, the lane's first pair, the bounding
 * spheres' pruning, capsule_pair's cutoff test) and the same operations in the same order
 * (no fused multiply-add: the build sets -ffp-contract=off), so every lane's numbers are
 * query_one's to the bit. A vector step computes the pair for the four lanes whether each
 * needs it or not (its result is kept only where query_one's would be), branch free; the
 * other pairs (boxes, cylinders) are query_one's scalar code, lane by lane.
 *
 * GCC's vector extensions: four doubles, one AVX register in the AVX2 variant (used when
 * the CPU has AVX2, see use_simd), two SSE2 registers in the portable one; the same
 * numbers either way. */
#define LANES 4
typedef double v4d __attribute__((vector_size(32)));
typedef long long v4l __attribute__((vector_size(32)));

/* the world bodies' numbers (layout above support), lane by lane */
#define S_FIELDS 25
enum { S_R = 4, S_AX = 5, S_AY, S_AZ, S_BX, S_BY, S_BZ, S_INV };

/* m ? a : b, lane by lane (macros, as the helpers below are inlined: no vector crosses a
 * call, so no ABI question) */
#define SEL(m, a, b) ((v4d)(((v4l)(a) & (m)) | ((v4l)(b) & ~(m))))
/* s < 0 ? 0 : (s > 1 ? 1 : s), as capsule_core_sq */
#define CLAMP01(s) SEL((s) < zero, zero, SEL((s) > one, one, (s)))

/* capsule_core_sq for four lanes: the same operations in the same order */
static inline __attribute__((always_inline)) void capsule_core_sq4(const v4d *w1,
                                                                   const v4d *w2, v4d *out)
{
    const v4d one = {1.0, 1.0, 1.0, 1.0};
    v4d d1x = w1[S_BX] - w1[S_AX], d1y = w1[S_BY] - w1[S_AY], d1z = w1[S_BZ] - w1[S_AZ];
    v4d d2x = w2[S_BX] - w2[S_AX], d2y = w2[S_BY] - w2[S_AY], d2z = w2[S_BZ] - w2[S_AZ];
    v4d rx = w1[S_AX] - w2[S_AX], ry = w1[S_AY] - w2[S_AY], rz = w1[S_AZ] - w2[S_AZ];
    v4d a = d1x * d1x + d1y * d1y + d1z * d1z, e = d2x * d2x + d2y * d2y + d2z * d2z;
    v4d b = d1x * d2x + d1y * d2y + d1z * d2z;
    v4d c = d1x * rx + d1y * ry + d1z * rz, f = d2x * rx + d2y * ry + d2z * rz;
    v4d denom = a * e - b * b;
    const v4d tiny = {1e-12, 1e-12, 1e-12, 1e-12}, zero = {0.0, 0.0, 0.0, 0.0};
    v4d s = SEL(denom > tiny * a * e, (b * f - c * e) / denom, zero);
    s = CLAMP01(s);
    v4d t = (b * s + f) * w2[S_INV];
    t = CLAMP01(t);
    s = (b * t - c) * w1[S_INV];
    s = CLAMP01(s);
    v4d x = rx + d1x * s - d2x * t, y = ry + d1y * s - d2y * t, z = rz + d1z * s - d2z * t;
    *out = x * x + y * y + z * z;
}

/* Per-lane state of a group's sequence */
typedef struct {
    v4d best_e;                  /* the running minimum (est) */
    v4l best_j;                  /* its pair */
    double best_l[LANES];
    int first[LANES];
    int deferred[LANES][MAX_DEFERRED], n_deferred[LANES];
    double deferred_low[LANES][MAX_DEFERRED];
} lanes_t;

/* One sphere/capsule pair j for the four lanes (query_one's group_pair and capsule_pair):
 * a lane takes it when it has not stopped at contact, j is not its first pair, its bounding
 * spheres do not prune it, and its squared distance is under (best + radii)²; then its
 * distance lowers the lane's estimate. (Its lower bound is the same number, never below
 * the estimate: query_one's best_l does not need it.) */
static inline __attribute__((always_inline)) void capsule_step4(lanes_t *st, const v4d *soa, const v4d *gap2, const pair_t *p,
                                 int j, int ia, int ib)
{
    const v4d zero = {0.0, 0.0, 0.0, 0.0};
    const v4l jj = {j, j, j, j};
    const v4l none = {-1, -1, -1, -1};
    const v4l first = {st->first[0], st->first[1], st->first[2], st->first[3]};
    v4d best = st->best_e, reach = best + p->reach;
    v4l take = (best > zero) & (first != jj) & (first != none)
        & ~((reach > zero) & (gap2[j] >= reach * reach));
    if (!(take[0] | take[1] | take[2] | take[3]))
        return;
    const v4d *w1 = soa + S_FIELDS * ia, *w2 = soa + S_FIELDS * ib;
    v4d sq;
    capsule_core_sq4(w1, w2, &sq);
    v4d ra = w1[S_R], rb = w2[S_R], cut = best + ra + rb;
    take &= ~((cut > zero) & (sq >= cut * cut));
    v4d root;
    for (int l = 0; l < LANES; ++l)
        root[l] = sqrt(sq[l]);
    v4d e = root - ra - rb;
    take &= e < best;
    st->best_e = SEL(take, e, best);
    st->best_j = (take & jj) | (~take & st->best_j);
}

/* to_box_frame for four lanes: out = Rᵀ (x − c) of the box body w */
static inline __attribute__((always_inline)) void to_box_frame4(const v4d *w, const v4d *x,
                                                                v4d *out)
{
    const v4d *c = w + 5, *r = w + 8;
    v4d d0 = x[0] - c[0], d1 = x[1] - c[1], d2 = x[2] - c[2];
    out[0] = r[0] * d0 + r[3] * d1 + r[6] * d2;
    out[1] = r[1] * d0 + r[4] * d1 + r[7] * d2;
    out[2] = r[2] * d0 + r[5] * d1 + r[8] * d2;
}

/* point_box_sq_local for four lanes ("if (e > 0) s += e²": adding 0 to the sum, which
 * starts at +0, leaves it as it is) */
static inline __attribute__((always_inline)) void point_box_sq4(const v4d *p, const v4d *h,
                                                                v4d *out)
{
    const v4d zero = {0.0, 0.0, 0.0, 0.0};
    const v4l abs_mask = {~(1LL << 63), ~(1LL << 63), ~(1LL << 63), ~(1LL << 63)};
    v4d sq = zero;
    for (int i = 0; i < 3; ++i) {
        v4d e = (v4d)((v4l)p[i] & abs_mask) - h[i];
        sq = sq + SEL(e > zero, e * e, zero);
    }
    *out = sq;
}

/* segment_box_sq_local for four lanes, its steps lane by lane: the breakpoints in (0, 1)
 * (the others +inf), sorted by a sorting network (the same ascending values as the
 * insertion sort), then the pieces from t = 0, each lane stopping where the scalar loop
 * breaks; the vector loop ends when every lane has */
static inline __attribute__((always_inline)) void segment_box_sq4(const v4d *p0, const v4d *d,
                                                                  const v4d *h, v4d *out)
{
    const v4d zero = {0.0, 0.0, 0.0, 0.0}, one = {1.0, 1.0, 1.0, 1.0},
              half = {0.5, 0.5, 0.5, 0.5}, inf = {INFINITY, INFINITY, INFINITY, INFINITY};
    v4d ts[6];
    for (int i = 0; i < 3; ++i) {
        v4l nz = d[i] != zero;
        v4d inv = one / d[i];
        v4d ta = (h[i] - p0[i]) * inv, tb = (-h[i] - p0[i]) * inv;
        ts[2 * i] = SEL(nz & (ta > zero) & (ta < one), ta, inf);
        ts[2 * i + 1] = SEL(nz & (tb > zero) & (tb < one), tb, inf);
    }
    /* sorting network for six (Knuth's, 12 comparators) */
    static const int net[12][2] = {{1, 2}, {4, 5}, {0, 2}, {3, 5}, {0, 1}, {3, 4},
                                   {1, 4}, {0, 3}, {2, 5}, {1, 3}, {2, 4}, {2, 3}};
    for (int c = 0; c < 12; ++c) {
        v4d x = ts[net[c][0]], y = ts[net[c][1]];
        v4l gt = x > y;
        ts[net[c][0]] = SEL(gt, y, x);
        ts[net[c][1]] = SEL(gt, x, y);
    }
    v4d best = inf;
    v4l done = {0, 0, 0, 0};
    for (int k = 0; k < 7; ++k) {
        /* piece k: [ts[k - 1], ts[k]] (0 before the first, 1 after the last) */
        v4d lo = k == 0 ? zero : ts[k - 1];
        v4l exists = lo < inf;
        v4d hi = k < 6 ? SEL(ts[k] < inf, ts[k], one) : one;
        v4l live = exists & ~done;
        if (!(live[0] | live[1] | live[2] | live[3]))
            break;
        v4d mid = half * (lo + hi), qa = zero, qb = zero, e[3];
        v4l act[3];
        for (int i = 0; i < 3; ++i) {
            v4d x = p0[i] + mid * d[i];
            v4l pos = x > h[i], neg = ~pos & (x < -h[i]);
            act[i] = pos | neg;
            e[i] = SEL(pos, p0[i] - h[i], SEL(neg, p0[i] - (-h[i]), zero));
            qa = SEL(act[i], qa + d[i] * d[i], qa);
            qb = SEL(act[i], qb + d[i] * e[i], qb);
        }
        v4d t = SEL(qa > zero, -qb / qa, lo);
        t = SEL(t < lo, lo, SEL(t > hi, hi, t));
        v4d f = zero;
        for (int i = 0; i < 3; ++i) {
            v4d x = e[i] + t * d[i];
            f = SEL(act[i], f + x * x, f);
        }
        v4l better = live & (f < best);
        best = SEL(better, f, best);
        done |= live & ((best == zero) | (t < hi));
    }
    *out = best;
}

/* One sphere/capsule–box pair j for the four lanes (pair_distance's closed form), taken
 * where query_one's group_pair would take it, as capsule_step4 */
static inline __attribute__((always_inline)) void box_step4(lanes_t *st, const v4d *soa,
                                                            const v4d *gap2, const pair_t *p,
                                                            int j, int ia, int ib)
{
    const v4d zero = {0.0, 0.0, 0.0, 0.0};
    const v4l jj = {j, j, j, j}, none = {-1, -1, -1, -1};
    const v4l first = {st->first[0], st->first[1], st->first[2], st->first[3]};
    v4d best = st->best_e, reach = best + p->reach;
    v4l take = (best > zero) & (first != jj) & (first != none)
        & ~((reach > zero) & (gap2[j] >= reach * reach));
    if (!(take[0] | take[1] | take[2] | take[3]))
        return;
    const v4d *wa = soa + S_FIELDS * ia, *wb = soa + S_FIELDS * ib;
    v4d p0[3], sq;
    to_box_frame4(wb, wa + 5, p0);
    if (p->ta == T_SPHERE) {
        point_box_sq4(p0, wb + 17, &sq);
    } else {
        v4d p1[3], d[3];
        to_box_frame4(wb, wa + 8, p1);
        for (int i = 0; i < 3; ++i) d[i] = p1[i] - p0[i];
        segment_box_sq4(p0, d, wb + 17, &sq);
    }
    v4d root;
    for (int l = 0; l < LANES; ++l)
        root[l] = sqrt(sq[l]);
    v4d e = root - wa[S_R] - wb[S_R];
    take &= e < best;
    st->best_e = SEL(take, e, best);
    st->best_j = (take & jj) | (~take & st->best_j);
}

/* Forward kinematics for four lanes: place_bodies' steps (fast_sincos, rotate_about,
 * tf_mul, place_body) with the same operations in the same order */
typedef struct { v4d r[9], t[3]; } tf4_t;

/* c = a b, b the same for the four lanes (tf_mul) */
static inline __attribute__((always_inline)) void tf_mul4(const tf4_t *a, const tf_t *b,
                                                          tf4_t *c)
{
    for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j)
            c->r[3 * i + j] = a->r[3 * i] * b->r[j] + a->r[3 * i + 1] * b->r[3 + j]
                + a->r[3 * i + 2] * b->r[6 + j];
        c->t[i] = a->r[3 * i] * b->t[0] + a->r[3 * i + 1] * b->t[1]
            + a->r[3 * i + 2] * b->t[2] + a->t[i];
    }
}

static inline __attribute__((always_inline)) void tf_point4(const tf4_t *a, const double *p,
                                                            v4d *out)
{
    for (int i = 0; i < 3; ++i)
        out[i] = a->r[3 * i] * p[0] + a->r[3 * i + 1] * p[1] + a->r[3 * i + 2] * p[2] + a->t[i];
}

static inline __attribute__((always_inline)) void fast_sincos4(const v4d *xp, v4d *s_out,
                                                               v4d *c_out)
{
    v4d x = *xp;
    const double two_over_pi = 0.63661977236758134308;
    const double p1 = 1.5707963267341256e+00, p2 = 6.0771005065061922e-11,
                 p3 = 2.0222662487959506e-21;
    const double shift = 6755399441055744.0;
    v4d y = x * two_over_pi + shift;
    v4d k = y - shift;
    v4d r = ((x - k * p1) - k * p2) - k * p3;
    v4d r2 = r * r;
    v4d s = r * (1.0 + r2 * (-1.0 / 6 + r2 * (1.0 / 120 + r2 * (-1.0 / 5040
             + r2 * (1.0 / 362880 + r2 * (-1.0 / 39916800 + r2 * (1.0 / 6227020800
             + r2 * (-1.0 / 1307674368000))))))));
    v4d c = 1.0 + r2 * (-0.5 + r2 * (1.0 / 24 + r2 * (-1.0 / 720 + r2 * (1.0 / 40320
             + r2 * (-1.0 / 3628800 + r2 * (1.0 / 479001600 + r2 * (-1.0 / 87178291200
             + r2 * (1.0 / 20922789888000))))))));
    const v4l three = {3, 3, 3, 3}, q1 = {1, 1, 1, 1}, q2 = {2, 2, 2, 2}, q0 = {0, 0, 0, 0};
    v4l quadrant = __builtin_convertvector(k, v4l) & three;
    v4l is0 = quadrant == q0, is1 = quadrant == q1, is2 = quadrant == q2;
    *s_out = SEL(is0, s, SEL(is1, c, SEL(is2, -s, -c)));
    *c_out = SEL(is0, c, SEL(is1, -s, SEL(is2, -c, s)));
}

static inline __attribute__((always_inline)) void rotate_about4(tf4_t *f, int axis,
                                                                const v4d *sp, const v4d *cp)
{
    v4d s = *sp, c = *cp;
    int u = (axis + 1) % 3, v = (axis + 2) % 3;
    for (int i = 0; i < 3; ++i) {
        v4d a = f->r[3 * i + u], b = f->r[3 * i + v];
        f->r[3 * i + u] = c * a + s * b;
        f->r[3 * i + v] = -s * a + c * b;
    }
}

/* place_body for four lanes into w (S_FIELDS vectors); returns how many of the body's
 * world numbers there are (the scalar code's) */
static inline __attribute__((always_inline)) int place_body4(int type, const double *p,
                                                             const tf4_t *f, v4d *w)
{
    const v4d zero = {0.0, 0.0, 0.0, 0.0};
    switch (type) {
    case T_SPHERE:
        tf_point4(f, p, w + 5);
        for (int i = 0; i < 3; ++i) w[i] = w[8 + i] = w[5 + i];
        w[3] = w[4] = zero + p[3];
        w[11] = zero;
        return 12;
    case T_CAPSULE:
        tf_point4(f, p, w + 5);
        tf_point4(f, p + 3, w + 8);
        for (int i = 0; i < 3; ++i) w[i] = 0.5 * (w[5 + i] + w[8 + i]);
        w[3] = zero + (p[7] + p[6]);
        w[4] = zero + p[6];
        w[11] = zero + (p[7] > 0.0 ? 0.25 / (p[7] * p[7]) : 0.0);
        return 12;
    case T_HALFSPACE: {
        v4d n[3] = {f->r[0] * p[0] + f->r[1] * p[1] + f->r[2] * p[2],
                    f->r[3] * p[0] + f->r[4] * p[1] + f->r[5] * p[2],
                    f->r[6] * p[0] + f->r[7] * p[1] + f->r[8] * p[2]};
        for (int i = 0; i < 3; ++i) w[5 + i] = n[i];
        w[8] = p[3] + (n[0] * f->t[0] + n[1] * f->t[1] + n[2] * f->t[2]);
        w[0] = w[1] = w[2] = zero;
        w[3] = zero + 1e150;
        w[4] = zero;
        return 9;
    }
    default: {      /* box, cylinder */
        tf_t local;
        tf4_t placed;
        memcpy(local.r, p, 9 * sizeof(double));
        memcpy(local.t, p + 9, 3 * sizeof(double));
        tf_mul4(f, &local, &placed);
        for (int i = 0; i < 3; ++i) w[5 + i] = w[i] = placed.t[i];
        for (int i = 0; i < 9; ++i) w[8 + i] = placed.r[i];
        w[4] = zero;
        if (type == T_BOX) {
            for (int i = 0; i < 3; ++i) w[17 + i] = zero + p[12 + i];
            w[3] = zero + p[15];
            return 20;
        }
        w[17] = zero + p[12]; w[18] = zero + p[13]; w[3] = zero + p[14];
        for (int i = 0; i < 3; ++i) {
            w[19 + i] = placed.t[i] - p[13] * placed.r[3 * i + 2];
            w[22 + i] = placed.t[i] + p[13] * placed.r[3 * i + 2];
        }
        return 25;
    }
    }
}

/* place_bodies for four lanes: every moving body into soa and into each lane's world
 * array; the fixed bodies' numbers (in the world arrays already) copied into soa */
static inline __attribute__((always_inline)) void place_bodies4(const int *mi, const double *md,
                                                                const double *q, double **world,
                                                                v4d *soa)
{
    int nj = mi[0], nb = mi[1], nq = mi[4];
    const int *jt = mi + 5, *bt = jt + 3 * nj;
    const double *jd = md, *bd = md + JOINT_STRIDE * nj;
    tf4_t frames[MAX_JOINTS];
    for (int j = 0; j < nj; ++j) {
        const double *p = jd + JOINT_STRIDE * j;
        tf_t local;
        memcpy(local.r, p, 9 * sizeof(double));
        memcpy(local.t, p + 9, 3 * sizeof(double));
        int parent = jt[3 * j];
        if (parent < 0) {
            const v4d zero = {0.0, 0.0, 0.0, 0.0};
            for (int i = 0; i < 9; ++i) frames[j].r[i] = zero + local.r[i];
            for (int i = 0; i < 3; ++i) frames[j].t[i] = zero + local.t[i];
        } else {
            tf_mul4(&frames[parent], &local, &frames[j]);
        }
        int qi = jt[3 * j + 1];
        v4d x = {q[qi], q[nq + qi], q[2 * nq + qi], q[3 * nq + qi]}, sj, cj;
        fast_sincos4(&x, &sj, &cj);
        rotate_about4(&frames[j], jt[3 * j + 2], &sj, &cj);
    }
    for (int b = 0; b < nb; ++b) {
        int type = bt[2 * b], joint = bt[2 * b + 1];
        v4d *w = soa + S_FIELDS * b;
        if (joint < 0) {
            int n = type <= T_CAPSULE ? 12 : (type == T_BOX ? 20 : (type == T_CYLINDER ? 25 : 9));
            for (int i = 0; i < n; ++i)
                w[i] = (v4d){0.0, 0.0, 0.0, 0.0} + world[0][WORLD_STRIDE * b + i];
            continue;
        }
        int n = place_body4(type, bd + BODY_STRIDE * b, &frames[joint], w);
        for (int l = 0; l < LANES; ++l) {
            double *o = world[l] + WORLD_STRIDE * b;
            for (int i = 0; i < n; ++i) o[i] = w[i][l];
        }
    }
}

/* query_one for the four configurations q[0 .. 3 nq]: worlds (four world arrays of nb
 * bodies, fixed bodies placed), soa and gap2 scratch (S_FIELDS nb and np vectors) */
static inline __attribute__((always_inline))
void query_four_body(const int *mi, const double *md, const pair_t *pairs,
                     const int *group_start, const double *q, double *worlds, v4d *soa,
                     v4d *gap2, double *est, double *low)
{
    int nb = mi[1], ng = mi[3];
    double *world[LANES];
    for (int l = 0; l < LANES; ++l)
        world[l] = worlds + (size_t)l * nb * WORLD_STRIDE;
    place_bodies4(mi, md, q, world, soa);
    for (int g = 0; g < ng; ++g) {
        int k = group_start[g], k1 = group_start[g + 1];
        lanes_t st;
        /* the broad phase (query_one's, the four lanes in vectors) */
        const v4d inf = {INFINITY, INFINITY, INFINITY, INFINITY}, zero = {0.0, 0.0, 0.0, 0.0};
        v4d first_key = inf;
        v4l first4 = {-1, -1, -1, -1};
        for (int j = k; j < k1; ++j) {
            const pair_t *p = &pairs[j];
            const v4d *wa = soa + S_FIELDS * (p->wa / WORLD_STRIDE);
            const v4d *wb = soa + S_FIELDS * (p->wb / WORLD_STRIDE);
            v4d d2;
            if (p->box) {
                /* to_box_frame and point_box_sq_local ("if (e > 0) s += e²": adding 0 to
                 * the sum, which starts at +0, leaves it as it is) */
                const v4d *c = wb + 5, *r = wb + 8, *h = wb + 17;
                v4d d0 = wa[0] - c[0], d1 = wa[1] - c[1], d2_ = wa[2] - c[2];
                v4d x[3] = {r[0] * d0 + r[3] * d1 + r[6] * d2_, r[1] * d0 + r[4] * d1 + r[7] * d2_,
                            r[2] * d0 + r[5] * d1 + r[8] * d2_};
                const v4l abs_mask = {~(1LL << 63), ~(1LL << 63), ~(1LL << 63), ~(1LL << 63)};
                d2 = zero;
                for (int i = 0; i < 3; ++i) {
                    v4d e = (v4d)((v4l)x[i] & abs_mask) - h[i];
                    d2 = d2 + SEL(e > zero, e * e, zero);
                }
            } else {
                v4d dx = wa[0] - wb[0], dy = wa[1] - wb[1], dz = wa[2] - wb[2];
                d2 = dx * dx + dy * dy + dz * dz;
            }
            gap2[j] = d2;
            v4d key = d2 - p->reach2;
            v4l less = key < first_key;
            const v4l jj = {j, j, j, j};
            first_key = SEL(less, key, first_key);
            first4 = (less & jj) | (~less & first4);
        }
        for (int l = 0; l < LANES; ++l) {
            int first = (int)first4[l];
            st.first[l] = first;
            st.best_e[l] = INFINITY;
            st.best_j[l] = -1;
            st.best_l[l] = INFINITY;
            st.n_deferred[l] = 0;
            /* the lane's first pair */
            if (first >= 0) {
                double be = INFINITY, bl = INFINITY;
                int bj = -1;
                group_pair(pairs, world[l], gap2[first][l], first, &be, &bl, &bj,
                           st.deferred[l], st.deferred_low[l], &st.n_deferred[l]);
                st.best_e[l] = be; st.best_l[l] = bl; st.best_j[l] = bj;
            }
        }
        /* the others in table order */
        for (int j = k; j < k1; ++j) {
            const pair_t *p = &pairs[j];
            if (p->tb <= T_CAPSULE) {
                capsule_step4(&st, soa, gap2, p, j, p->wa / WORLD_STRIDE, p->wb / WORLD_STRIDE);
                continue;
            }
            if (p->tb == T_BOX && p->ta <= T_CAPSULE) {
                box_step4(&st, soa, gap2, p, j, p->wa / WORLD_STRIDE, p->wb / WORLD_STRIDE);
                continue;
            }
            for (int l = 0; l < LANES; ++l) {
                double be = st.best_e[l];
                if (!(be > 0.0) || j == st.first[l] || st.first[l] < 0)
                    continue;
                int bj = (int)st.best_j[l];
                group_pair(pairs, world[l], gap2[j][l], j, &be, &st.best_l[l], &bj,
                           st.deferred[l], st.deferred_low[l], &st.n_deferred[l]);
                st.best_e[l] = be;
                st.best_j[l] = bj;
            }
        }
        /* the deferred pairs and the results, lane by lane (query_one's) */
        for (int l = 0; l < LANES; ++l) {
            double best_e = st.best_e[l], best_l = st.best_l[l];
            for (int i = 0; i < st.n_deferred[l]; ++i) {
                double lo = st.deferred_low[l][i];
                if (lo < best_e && best_e > 0.0) {
                    const pair_t *p = &pairs[st.deferred[l][i]];
                    double e;
                    pair_distance(p->ta, world[l] + p->wa, p->tb, world[l] + p->wb, best_e, 0,
                                  &e, &lo);
                    if (e < best_e) best_e = e;
                }
                if (lo < best_l) best_l = lo;
            }
            est[l * ng + g] = best_e;
            low[l * ng + g] = (best_l < best_e ? best_l : best_e) - LOW_MARGIN;
        }
    }
}

/* the portable variant and, on x86-64, the AVX2 one (no FMA: the same numbers) */
static void query_four_portable(const int *mi, const double *md, const pair_t *pairs,
                                const int *group_start, const double *q, double *worlds,
                                v4d *soa, v4d *gap2, double *est, double *low)
{
    query_four_body(mi, md, pairs, group_start, q, worlds, soa, gap2, est, low);
}

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define HAVE_AVX2_VARIANT 1
__attribute__((target("avx2")))
static void query_four_avx2(const int *mi, const double *md, const pair_t *pairs,
                            const int *group_start, const double *q, double *worlds, v4d *soa,
                            v4d *gap2, double *est, double *low)
{
    query_four_body(mi, md, pairs, group_start, q, worlds, soa, gap2, est, low);
}
#endif

/* whether query_four uses the AVX2 variant (set when the module loads, use_simd) */
static int use_avx2 = 0, cpu_has_avx2 = 0;

static void query_four(const int *mi, const double *md, const pair_t *pairs,
                       const int *group_start, const double *q, double *worlds, v4d *soa,
                       v4d *gap2, double *est, double *low)
{
#ifdef HAVE_AVX2_VARIANT
    if (use_avx2) {
        query_four_avx2(mi, md, pairs, group_start, q, worlds, soa, gap2, est, low);
        return;
    }
#endif
    query_four_portable(mi, md, pairs, group_start, q, worlds, soa, gap2, est, low);
}

/* Gradients of the group distances (gradients): status of each group's gradient */
enum { G_OK = 0, G_GJK = 1, G_CONTACT = 2, G_UNRESOLVED = 3, G_SKIPPED = 4 };
/* largest difference [m] between a witness pair's distance and the group's estimate */
#define WITNESS_TOL 1e-9

/* out = c + R x: from the frame of a box or cylinder world body to the world */
static inline void from_body_frame(const double *w, const double *x, double *out)
{
    const double *c = w + 5, *r = w + 8;
    for (int i = 0; i < 3; ++i)
        out[i] = c[i] + r[3 * i] * x[0] + r[3 * i + 1] * x[1] + r[3 * i + 2] * x[2];
}

/* the closest points of capsule_core_sq, with the same steps (so the same s and t) */
static void capsule_core_points(const double *w1, const double *w2, double *c1, double *c2)
{
    const double *a1 = w1 + 5, *b1 = w1 + 8, *a2 = w2 + 5, *b2 = w2 + 8;
    double d1[3], d2[3], r[3];
    for (int i = 0; i < 3; ++i) {
        d1[i] = b1[i] - a1[i]; d2[i] = b2[i] - a2[i]; r[i] = a1[i] - a2[i];
    }
    double a = dot3(d1, d1), e = dot3(d2, d2), b = dot3(d1, d2);
    double c = dot3(d1, r), f = dot3(d2, r), ia = w1[11], ie = w2[11];
    double denom = a * e - b * b;
    double s = denom > 1e-12 * a * e ? (b * f - c * e) / denom : 0.0;
    s = s < 0.0 ? 0.0 : (s > 1.0 ? 1.0 : s);
    double t = (b * s + f) * ie;
    t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
    s = (b * t - c) * ia;
    s = s < 0.0 ? 0.0 : (s > 1.0 ? 1.0 : s);
    for (int i = 0; i < 3; ++i) {
        c1[i] = a1[i] + d1[i] * s;
        c2[i] = a2[i] + d2[i] * t;
    }
}

/* Closest points of a pair's cores in closed form, type(a) <= type(b), by the branches of
 * pair_distance: pa on a's core, pb on b's, and the radii that the distance subtracts,
 * d = |pa - pb| - radii. Returns G_GJK where pair_distance needs GJK (a cylinder's cap or
 * rim against a capsule or cylinder; a cylinder against a box beyond the face test). */
static int pair_witness(int ta, const double *wa, int tb, const double *wb, double *pa,
                        double *pb, double *radii)
{
    *radii = wa[4] + wb[4];
    if (tb == T_HALFSPACE) {
        /* the body's deepest point along -n and its projection on the plane */
        double m[3] = {-wb[5], -wb[6], -wb[7]};
        support(ta, wa, m, pa);
        double sep = dot3(wb + 5, pa) - wb[8];
        for (int i = 0; i < 3; ++i) pb[i] = pa[i] - sep * wb[5 + i];
        return G_OK;
    }
    if (tb <= T_CAPSULE) {
        capsule_core_points(wa, wb, pa, pb);
        return G_OK;
    }
    if (tb == T_BOX && ta <= T_CAPSULE) {
        /* the segment's point at the minimising t and the box point nearest to it */
        double p0[3], p1[3], d[3] = {0.0, 0.0, 0.0}, x[3], t = 0.0;
        to_box_frame(wb, wa + 5, p0);
        if (ta == T_CAPSULE) {
            to_box_frame(wb, wa + 8, p1);
            for (int i = 0; i < 3; ++i) d[i] = p1[i] - p0[i];
            segment_box_sq_local(p0, d, wb + 17, &t);
        }
        for (int i = 0; i < 3; ++i) {
            double h = wb[17 + i], xi = p0[i] + t * d[i];
            x[i] = xi > h ? h : (xi < -h ? -h : xi);
            pa[i] = wa[5 + i] + t * (wa[8 + i] - wa[5 + i]);
        }
        from_body_frame(wb, x, pb);
        return G_OK;
    }
    const double *cc = wb + 5, *cr = wb + 8, *axa = wb + 19, *axb = wb + 22;
    double rad = wb[17], hl = wb[18];
    if (ta == T_SPHERE) {
        /* the cylinder point nearest to the centre: radial and axial clamps */
        double p[3] = {wa[5] - cc[0], wa[6] - cc[1], wa[7] - cc[2]};
        double x[3] = {cr[0] * p[0] + cr[3] * p[1] + cr[6] * p[2],
                       cr[1] * p[0] + cr[4] * p[1] + cr[7] * p[2],
                       cr[2] * p[0] + cr[5] * p[1] + cr[8] * p[2]};
        double rho = sqrt(x[0] * x[0] + x[1] * x[1]);
        if (rho > rad) { x[0] *= rad / rho; x[1] *= rad / rho; }
        x[2] = x[2] > hl ? hl : (x[2] < -hl ? -hl : x[2]);
        memcpy(pa, wa + 5, 3 * sizeof(double));
        from_body_frame(wb, x, pb);
        return G_OK;
    }
    if (ta == T_BOX) {
        /* pair_distance's face test: the cylinder's support point beyond the best face
         * and its projection on that face, when it lies inside the face */
        const double *bc = wa + 5, *br = wa + 8, *bh = wa + 17;
        double best = -INFINITY, sp[3], s_best[3] = {0.0, 0.0, 0.0}, n_best[3] = {1.0, 0.0, 0.0};
        int face = 0;
        for (int i = 0; i < 3; ++i) {
            double n[3] = {br[i], br[3 + i], br[6 + i]};
            double side = (cc[0] - bc[0]) * n[0] + (cc[1] - bc[1]) * n[1] + (cc[2] - bc[2]) * n[2];
            if (side < 0.0) { n[0] = -n[0]; n[1] = -n[1]; n[2] = -n[2]; }
            double m[3] = {-n[0], -n[1], -n[2]};
            support(T_CYLINDER, wb, m, sp);
            double sep = (sp[0] - bc[0]) * n[0] + (sp[1] - bc[1]) * n[1]
                + (sp[2] - bc[2]) * n[2] - bh[i];
            if (sep > best) {
                best = sep; face = i;
                memcpy(s_best, sp, sizeof sp); memcpy(n_best, n, sizeof n);
            }
        }
        if (!(best > 0.0))
            return G_GJK;
        double p[3];
        to_box_frame(wa, s_best, p);
        for (int j = 0; j < 3; ++j)
            if (j != face && fabs(p[j]) > bh[j])
                return G_GJK;
        for (int i = 0; i < 3; ++i) {
            pb[i] = s_best[i];
            pa[i] = s_best[i] - best * n_best[i];
        }
        return G_OK;
    }
    /* a capsule or cylinder (a) against the cylinder (b): the closest points of the axis
     * segments, exact when both lie strictly inside them (the lateral surfaces) */
    double t, s = 0.5;
    if (ta == T_CAPSULE) {
        segment_segment_closest(wa + 5, wa + 8, axa, axb, pa, pb, &t);
    } else {
        segment_segment_closest(wa + 19, wa + 22, axa, axb, pa, pb, &t);
        segment_segment_closest(axa, axb, wa + 19, wa + 22, pb, pa, &s);
        rad += wa[17];
    }
    const double eps = 1e-9;
    if (!(t > eps && t < 1.0 - eps && s > eps && s < 1.0 - eps))
        return G_GJK;
    *radii += rad;
    return G_OK;
}

/* barycentric coordinates lam (k) of the point of the affine hull of w[idx[0..k-1]] nearest
 * to the origin; 0 when the points are affinely dependent */
static int affine_nearest(double (*w)[3], const int *idx, int k, double *lam)
{
    if (k == 1) {
        lam[0] = 1.0;
        return 1;
    }
    /* x = w0 + Σ_j μ_j e_j, e_j = w_j - w0: the normal equations G μ = -E w0 */
    double e[3][3], g[3][4];
    const double *w0 = w[idx[0]];
    int n = k - 1;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < 3; ++i) e[j][i] = w[idx[j + 1]][i] - w0[i];
    double scale = 0.0;
    for (int j = 0; j < n; ++j) {
        for (int l = 0; l < n; ++l) g[j][l] = dot3(e[j], e[l]);
        g[j][n] = -dot3(e[j], w0);
        scale = g[j][j] > scale ? g[j][j] : scale;
    }
    /* Gaussian elimination with partial pivoting */
    for (int c = 0; c < n; ++c) {
        int piv = c;
        for (int r = c + 1; r < n; ++r)
            if (fabs(g[r][c]) > fabs(g[piv][c])) piv = r;
        if (!(fabs(g[piv][c]) > 1e-14 * scale))
            return 0;
        if (piv != c)
            for (int l = 0; l <= n; ++l) {
                double t = g[c][l];
                g[c][l] = g[piv][l];
                g[piv][l] = t;
            }
        for (int r = c + 1; r < n; ++r) {
            double f = g[r][c] / g[c][c];
            for (int l = c; l <= n; ++l) g[r][l] -= f * g[c][l];
        }
    }
    double mu[3], sum = 0.0;
    for (int c = n - 1; c >= 0; --c) {
        double x = g[c][n];
        for (int l = c + 1; l < n; ++l) x -= g[c][l] * mu[l];
        mu[c] = x / g[c][c];
        sum += mu[c];
    }
    lam[0] = 1.0 - sum;
    for (int j = 0; j < n; ++j) lam[j + 1] = mu[j];
    return 1;
}

/* the point of the hull of the n <= 4 points w nearest to the origin, by trying every
 * subset (the nearest point is the one of a subset whose affine projection has positive
 * barycentric coordinates, and no such point is nearer); keeps that subset in w, a, b,
 * its coordinates in lam. Returns 1 when the origin is inside a tetrahedron. */
static int hull_nearest(double (*w)[3], double (*a)[3], double (*b)[3], int *n, double *lam,
                        double *v)
{
    double best = INFINITY, best_lam[4] = {1.0, 0.0, 0.0, 0.0};
    int best_idx[4] = {0, 0, 0, 0}, best_k = 1;
    for (int mask = 1; mask < (1 << *n); ++mask) {
        int idx[4], k = 0;
        double l[4], x[3] = {0.0, 0.0, 0.0};
        for (int i = 0; i < *n; ++i)
            if (mask >> i & 1) idx[k++] = i;
        if (!affine_nearest(w, idx, k, l))
            continue;
        int inside = 1;
        for (int i = 0; i < k; ++i) inside &= l[i] >= 0.0;
        if (!inside)
            continue;
        for (int i = 0; i < k; ++i)
            for (int c = 0; c < 3; ++c) x[c] += l[i] * w[idx[i]][c];
        double xx = dot3(x, x);
        if (xx < best) {
            best = xx; best_k = k;
            memcpy(best_idx, idx, sizeof idx); memcpy(best_lam, l, sizeof l);
        }
    }
    if (best_k == 4)
        return 1;
    double w2[4][3], a2[4][3], b2[4][3];
    v[0] = v[1] = v[2] = 0.0;
    for (int i = 0; i < best_k; ++i) {
        memcpy(w2[i], w[best_idx[i]], 24); memcpy(a2[i], a[best_idx[i]], 24);
        memcpy(b2[i], b[best_idx[i]], 24);
        lam[i] = best_lam[i];
        for (int c = 0; c < 3; ++c) v[c] += lam[i] * w2[i][c];
    }
    memcpy(w, w2, sizeof(double) * 3 * best_k); memcpy(a, a2, sizeof(double) * 3 * best_k);
    memcpy(b, b2, sizeof(double) * 3 * best_k);
    *n = best_k;
    return 0;
}

/* Witness points of two cores by GJK, to a duality gap of GJKW_TOL: the support points
 * (a_i, b_i) of each simplex point w_i = a_i - b_i are kept, and pa = Σ λ_i a_i,
 * pb = Σ λ_i b_i for the nearest point v = Σ λ_i w_i. Separate from gjk (which the
 * distances are computed with): a tighter tolerance, for the witnesses only. Returns G_OK,
 * or G_UNRESOLVED when the cores touch or the gap stays above 1e-9 m. */
#define GJKW_TOL 1e-12
#define GJKW_MAX_IT 200
static int gjk_witness(int ta, const double *wa, int tb, const double *wb, double *pa,
                       double *pb)
{
    double w[4][3], a[4][3], b[4][3], lam[4] = {1.0, 0.0, 0.0, 0.0}, v[3];
    double gap = INFINITY;
    int n = 0;
    for (int i = 0; i < 3; ++i) v[i] = wa[i] - wb[i];
    if (dot3(v, v) < 1e-24) { v[0] = 1.0; v[1] = v[2] = 0.0; }
    for (int it = 0; it < GJKW_MAX_IT; ++it) {
        double nv[3] = {-v[0], -v[1], -v[2]}, sa[3], sb[3], sw[3];
        support(ta, wa, nv, sa);
        support(tb, wb, v, sb);
        for (int i = 0; i < 3; ++i) sw[i] = sa[i] - sb[i];
        double vn = sqrt(dot3(v, v));
        if (n > 0) {
            gap = vn - dot3(v, sw) / vn;
            if (gap <= GJKW_TOL)
                break;
        }
        int dup = 0;
        for (int k = 0; k < n; ++k)
            dup |= w[k][0] == sw[0] && w[k][1] == sw[1] && w[k][2] == sw[2];
        if (dup)
            break;
        memcpy(w[n], sw, 24); memcpy(a[n], sa, 24); memcpy(b[n], sb, 24);
        ++n;
        if (hull_nearest(w, a, b, &n, lam, v) || dot3(v, v) < 1e-24)
            return G_UNRESOLVED;
    }
    if (!(gap <= 1e-9))
        return G_UNRESOLVED;
    for (int c = 0; c < 3; ++c) {
        pa[c] = pb[c] = 0.0;
        for (int i = 0; i < n; ++i) { pa[c] += lam[i] * a[i][c]; pb[c] += lam[i] * b[i][c]; }
    }
    return G_OK;
}

/* g[q index of j] += sign * u·(ω_j × (p - o_j)) for every joint j from `joint` to the root:
 * the derivative of u·p for a point p fixed to the body on `joint`, with ω_j the joint's
 * world axis and o_j its origin (revolute joints) */
static void chain_gradient(const int *mi, const tf_t *frames, int joint, const double *p,
                           const double *u, double sign, double *g)
{
    const int *jt = mi + 5;
    for (int j = joint; j >= 0; j = jt[3 * j]) {
        const tf_t *f = &frames[j];
        int ax = jt[3 * j + 2];
        double w[3] = {f->r[ax], f->r[3 + ax], f->r[6 + ax]};
        double r[3] = {p[0] - f->t[0], p[1] - f->t[1], p[2] - f->t[2]};
        double c[3] = {r[1] * u[2] - r[2] * u[1], r[2] * u[0] - r[0] * u[2],
                       r[0] * u[1] - r[1] * u[0]};
        g[jt[3 * j + 1]] += sign * dot3(w, c);
    }
}

/* One configuration: query_one's est (unclamped) and, for each group's minimising pair,
 * the gradient of its distance, ∂d/∂q_j = u·(∂pa/∂q_j - ∂pb/∂q_j), u = (pa - pb)/|pa - pb|
 * (the witness points held fixed on their bodies: their sliding on the surfaces does not
 * change d to first order), into grad (ng, nq); status and the pair per group */
static void gradient_one(const int *mi, const double *md, const pair_t *pairs,
                         const int *group_start, const double *q, const char *mask,
                         double *world, double *est, double *grad, int *status, int *arg)
{
    int nj = mi[0], ng = mi[3], nq = mi[4];
    const int *bt = mi + 5 + 3 * nj;
    double low[MAX_GROUPS];
    tf_t frames[MAX_JOINTS];
    query_one(mi, md, pairs, group_start, q, world, frames, mask, est, low, arg);
    memset(grad, 0, sizeof(double) * ng * nq);
    for (int g = 0; g < ng; ++g) {
        int j = arg[g];
        if (!mask[g]) {
            status[g] = G_SKIPPED;
            continue;
        }
        if (j < 0) {            /* a group without pairs: d = +inf, no gradient */
            status[g] = G_OK;
            continue;
        }
        if (!(est[g] > 0.0)) {
            status[g] = G_CONTACT;
            continue;
        }
        const pair_t *p = &pairs[j];
        double pa[3], pb[3], radii, u[3];
        int st = pair_witness(p->ta, world + p->wa, p->tb, world + p->wb, pa, pb, &radii);
        double tol = WITNESS_TOL;
        if (st == G_GJK) {
            /* est is GJK's, within GJK_TOL above the distance */
            if (gjk_witness(p->ta, world + p->wa, p->tb, world + p->wb, pa, pb) != G_OK)
                st = G_UNRESOLVED;
            tol = GJK_TOL + WITNESS_TOL;
        }
        if (st != G_UNRESOLVED) {
            for (int i = 0; i < 3; ++i) u[i] = pa[i] - pb[i];
            double sep = sqrt(dot3(u, u));
            if (!(sep > 1e-12) || fabs(sep - radii - est[g]) > tol) {
                st = G_UNRESOLVED;
            } else {
                for (int i = 0; i < 3; ++i) u[i] /= sep;
                double *gg = grad + g * nq;
                chain_gradient(mi, frames, bt[2 * (p->wa / WORLD_STRIDE) + 1], pa, u, 1.0, gg);
                chain_gradient(mi, frames, bt[2 * (p->wb / WORLD_STRIDE) + 1], pb, u, -1.0, gg);
            }
        }
        status[g] = st;
    }
}

/* the model arrays' header and sizes (ValueError when inconsistent) */
static int check_model(const int *mi, Py_ssize_t len_i, Py_ssize_t len_d)
{
    if (len_i < 5 * (Py_ssize_t)sizeof(int)) {
        PyErr_SetString(PyExc_ValueError, "mi: model header missing");
        return -1;
    }
    int nj = mi[0], nb = mi[1], np = mi[2], ng = mi[3], nq = mi[4];
    if (nj < 0 || nj > MAX_JOINTS || nb < 0 || nb > MAX_BODIES || np < 0 || np > MAX_PAIRS
        || ng <= 0 || ng > MAX_GROUPS || nq <= 0
        || len_i != (Py_ssize_t)sizeof(int) * (5 + 3 * nj + 2 * nb + 3 * np)
        || len_d != (Py_ssize_t)sizeof(double) * (JOINT_STRIDE * nj + BODY_STRIDE * nb)) {
        PyErr_SetString(PyExc_ValueError, "mi, md: inconsistent model arrays");
        return -1;
    }
    return 0;
}

static Py_ssize_t table_size(int np, int ng)
{
    return (Py_ssize_t)sizeof(pair_t) * np + (Py_ssize_t)sizeof(int) * (ng + 1);
}

/* a table that cannot index outside the world array or the pair range */
static int table_fits(const pair_t *pairs, const int *group_start, int np, int nb, int ng)
{
    int ok = group_start[0] == 0 && group_start[ng] == np;
    for (int g = 0; g < ng; ++g)
        ok &= group_start[g] <= group_start[g + 1];
    for (int k = 0; k < np; ++k) {
        const pair_t *p = &pairs[k];
        ok &= p->wa >= 0 && p->wa < WORLD_STRIDE * nb && p->wb >= 0
            && p->wb < WORLD_STRIDE * nb && p->ta >= 0 && p->ta <= T_HALFSPACE
            && p->tb >= 0 && p->tb <= T_HALFSPACE;
    }
    return ok;
}

/* Every group's distances of q (m, nq) for a checked model and table: the number of unsure
 * rows (see distances), or -1 - the first row with a non-finite value (nothing computed
 * then), or HDRRT_NO_MEMORY */
static Py_ssize_t distances_core(const int *mi, const double *md, const pair_t *pairs,
                                 const int *group_start, const double *q, Py_ssize_t m,
                                 double *est, double *low, double *low_min, char *valid)
{
    int nb = mi[1], np = mi[2], ng = mi[3], nq = mi[4];
    Py_ssize_t result = 0;
    for (Py_ssize_t i = 0; i < m * nq; ++i)
        if (!isfinite(q[i]))
            return -1 - i / nq;
    double world[MAX_BODIES * WORLD_STRIDE];
    tf_t frames[MAX_JOINTS];
    /* blocks of four (query_four): four world arrays, the capsules' and the broad
     * phase's vectors, one allocation aligned for the vectors */
    Py_ssize_t n_four = m / LANES * LANES;
    size_t n_worlds = ((size_t)LANES * nb * WORLD_STRIDE * sizeof(double) + 31) / 32 * 32;
    size_t scratch = n_worlds + sizeof(v4d) * ((size_t)S_FIELDS * nb + np);
    char *block = n_four > 0 ? aligned_alloc(32, scratch) : NULL;
    if (n_four > 0 && block == NULL)
        return HDRRT_NO_MEMORY;
    PyThreadState *ts = m >= 32 ? PyEval_SaveThread() : NULL;
    fixed_bodies(mi, md, world);
    if (n_four > 0) {
        double *worlds = (double *)block;
        v4d *soa = (v4d *)(block + n_worlds), *gap2 = soa + S_FIELDS * nb;
        for (int l = 0; l < LANES; ++l)
            fixed_bodies(mi, md, worlds + (size_t)l * nb * WORLD_STRIDE);
        for (Py_ssize_t i = 0; i < n_four; i += LANES)
            query_four(mi, md, pairs, group_start, q + i * nq, worlds, soa, gap2,
                       est + i * ng, low + i * ng);
    }
    for (Py_ssize_t i = 0; i < m; ++i) {
        double *e = est + i * ng, *l = low + i * ng, e_min = INFINITY, l_min = INFINITY;
        if (i >= n_four)
            query_one(mi, md, pairs, group_start, q + i * nq, world, frames, NULL, e, l,
                      NULL);
        for (int g = 0; g < ng; ++g) {
            e_min = e[g] < e_min ? e[g] : e_min;
            l_min = l[g] < l_min ? l[g] : l_min;
            e[g] = e[g] > 0.0 ? e[g] : 0.0;
            l[g] = l[g] > 0.0 ? l[g] : 0.0;
        }
        valid[i] = l_min > 0.0;
        low_min[i] = l_min > 0.0 ? l_min : 0.0;
        /* the lower bound says contact, the estimate free: the caller decides */
        result += l_min <= 0.0 && e_min > 0.0;
    }
    if (ts != NULL)
        PyEval_RestoreThread(ts);
    free(block);
    return result;
}

#define N_ARGS 8

/* distances(mi, md, table, q, est, low, low_min, valid) -> number of unsure rows, or
 * -1 - row of the first configuration with a non-finite value (nothing computed then) */
static PyObject *py_distances(PyObject *self, PyObject *const *args, Py_ssize_t nargs)
{
    (void)self;
    static const char *names[N_ARGS] = {"mi", "md", "table", "q", "est", "low", "low_min", "valid"};
    static const char fmts[N_ARGS] = {'i', 'd', 'B', 'd', 'd', 'd', 'd', '?'};
    static const int writable[N_ARGS] = {0, 0, 0, 0, 1, 1, 1, 1};
    Py_buffer b[N_ARGS];
    int got = 0;
    if (nargs != N_ARGS) {
        PyErr_SetString(PyExc_TypeError,
                        "distances(mi, md, table, q, est, low, low_min, valid) takes 8 arguments");
        return NULL;
    }
    for (; got < N_ARGS; ++got)
        if (get_buffer(args[got], &b[got], writable[got], fmts[got], names[got]) < 0)
            goto fail;
    const int *mi = b[0].buf;
    if (check_model(mi, b[0].len, b[1].len) < 0)
        goto fail;
    int nb = mi[1], np = mi[2], ng = mi[3], nq = mi[4];
    const pair_t *pairs = b[2].buf;
    const int *group_start = (const int *)(pairs + np);
    if (b[2].len != table_size(np, ng) || !table_fits(pairs, group_start, np, nb, ng)) {
        PyErr_SetString(PyExc_ValueError, "table: not the pair_table of this model");
        goto fail;
    }
    Py_ssize_t m = b[3].len / (Py_ssize_t)(sizeof(double) * nq);
    if (b[3].len != m * nq * (Py_ssize_t)sizeof(double)
        || b[4].len != m * ng * (Py_ssize_t)sizeof(double) || b[5].len != b[4].len
        || b[6].len != m * (Py_ssize_t)sizeof(double) || b[7].len != m) {
        PyErr_SetString(PyExc_ValueError, "q, est, low, low_min, valid: shapes (m, nq), "
                        "(m, n_groups), (m, n_groups), (m,), (m,) expected");
        goto fail;
    }
    const double *md = b[1].buf, *q = b[3].buf;
    double *est = b[4].buf, *low = b[5].buf, *low_min = b[6].buf;
    char *valid = b[7].buf;
    Py_ssize_t result = distances_core(mi, md, pairs, group_start, q, m, est, low, low_min,
                                       valid);
    if (result == HDRRT_NO_MEMORY) {
        release_buffers(b, N_ARGS);
        return PyErr_NoMemory();
    }
    release_buffers(b, N_ARGS);
    return PyLong_FromSsize_t(result);
fail:
    release_buffers(b, got);
    return NULL;
}

/* kernel(mi, md, table) -> a PyCapsule HDRRT_SCENE_KERNEL (core/_kernel_api.h): distances
 * for this model and table (checked once here) for another extension; the capsule keeps
 * the three arrays alive */
typedef struct {
    hdrrt_scene_kernel api;
    Py_buffer b[3];
} scene_capsule_t;

static Py_ssize_t capsule_query(const void *self, const double *q, Py_ssize_t m, double *est,
                                double *low, double *low_min, char *valid)
{
    const scene_capsule_t *k = self;
    const int *mi = k->b[0].buf;
    const pair_t *pairs = k->b[2].buf;
    return distances_core(mi, k->b[1].buf, pairs, (const int *)(pairs + mi[2]), q, m, est, low,
                          low_min, valid);
}

static void capsule_free(PyObject *capsule)
{
    scene_capsule_t *k = PyCapsule_GetPointer(capsule, HDRRT_SCENE_KERNEL);
    if (k == NULL)
        return;
    release_buffers(k->b, 3);
    PyMem_Free(k);
}

static PyObject *py_kernel(PyObject *self, PyObject *const *args, Py_ssize_t nargs)
{
    (void)self;
    static const char *names[3] = {"mi", "md", "table"};
    static const char fmts[3] = {'i', 'd', 'B'};
    if (nargs != 3) {
        PyErr_SetString(PyExc_TypeError, "kernel(mi, md, table) takes 3 arguments");
        return NULL;
    }
    scene_capsule_t *k = PyMem_Calloc(1, sizeof(scene_capsule_t));
    if (k == NULL)
        return PyErr_NoMemory();
    int got = 0;
    for (; got < 3; ++got)
        if (get_buffer(args[got], &k->b[got], 0, fmts[got], names[got]) < 0)
            goto fail;
    const int *mi = k->b[0].buf;
    if (check_model(mi, k->b[0].len, k->b[1].len) < 0)
        goto fail;
    const pair_t *pairs = k->b[2].buf;
    if (k->b[2].len != table_size(mi[2], mi[3])
        || !table_fits(pairs, (const int *)(pairs + mi[2]), mi[2], mi[1], mi[3])) {
        PyErr_SetString(PyExc_ValueError, "table: not the pair_table of this model");
        goto fail;
    }
    k->api.query = capsule_query;
    k->api.self = k;
    k->api.n_q = mi[4];
    k->api.n_groups = mi[3];
    PyObject *capsule = PyCapsule_New(k, HDRRT_SCENE_KERNEL, capsule_free);
    if (capsule != NULL)
        return capsule;
fail:
    release_buffers(k->b, got);
    PyMem_Free(k);
    return NULL;
}

#define N_GRAD_ARGS 9

/* gradients(mi, md, table, q, groups, est, grad, status, pair) -> the number of rows with an
 * unresolved group, or -1 - row of the first configuration with a non-finite value (nothing
 * computed then) */
static PyObject *py_gradients(PyObject *self, PyObject *const *args, Py_ssize_t nargs)
{
    (void)self;
    static const char *names[N_GRAD_ARGS] = {"mi", "md", "table", "q", "groups", "est", "grad",
                                             "status", "pair"};
    static const char fmts[N_GRAD_ARGS] = {'i', 'd', 'B', 'd', '?', 'd', 'd', 'i', 'i'};
    static const int writable[N_GRAD_ARGS] = {0, 0, 0, 0, 0, 1, 1, 1, 1};
    Py_buffer b[N_GRAD_ARGS];
    int got = 0;
    if (nargs != N_GRAD_ARGS) {
        PyErr_SetString(PyExc_TypeError, "gradients(mi, md, table, q, groups, est, grad, "
                        "status, pair) takes 9 arguments");
        return NULL;
    }
    for (; got < N_GRAD_ARGS; ++got)
        if (get_buffer(args[got], &b[got], writable[got], fmts[got], names[got]) < 0)
            goto fail;
    const int *mi = b[0].buf;
    if (check_model(mi, b[0].len, b[1].len) < 0)
        goto fail;
    int nb = mi[1], np = mi[2], ng = mi[3], nq = mi[4];
    const pair_t *pairs = b[2].buf;
    const int *group_start = (const int *)(pairs + np);
    if (b[2].len != table_size(np, ng) || !table_fits(pairs, group_start, np, nb, ng)) {
        PyErr_SetString(PyExc_ValueError, "table: not the pair_table of this model");
        goto fail;
    }
    Py_ssize_t m = b[3].len / (Py_ssize_t)(sizeof(double) * nq);
    if (b[3].len != m * nq * (Py_ssize_t)sizeof(double) || b[4].len != ng
        || b[5].len != m * ng * (Py_ssize_t)sizeof(double)
        || b[6].len != m * ng * nq * (Py_ssize_t)sizeof(double)
        || b[7].len != m * ng * (Py_ssize_t)sizeof(int) || b[8].len != b[7].len) {
        PyErr_SetString(PyExc_ValueError, "q, groups, est, grad, status, pair: shapes (m, nq), "
                        "(n_groups,), (m, n_groups), (m, n_groups, nq), (m, n_groups), "
                        "(m, n_groups) expected");
        goto fail;
    }
    const double *md = b[1].buf, *q = b[3].buf;
    const char *mask = b[4].buf;
    double *est = b[5].buf, *grad = b[6].buf;
    int *status = b[7].buf, *arg = b[8].buf;
    Py_ssize_t result = 0;
    for (Py_ssize_t i = 0; i < m * nq; ++i) {
        if (!isfinite(q[i])) {
            result = -1 - i / nq;
            break;
        }
    }
    if (result == 0) {
        double world[MAX_BODIES * WORLD_STRIDE];
        PyThreadState *ts = m >= 32 ? PyEval_SaveThread() : NULL;
        fixed_bodies(mi, md, world);
        for (Py_ssize_t i = 0; i < m; ++i) {
            double *e = est + i * ng;
            int *st = status + i * ng, unresolved = 0;
            gradient_one(mi, md, pairs, group_start, q + i * nq, mask, world, e,
                         grad + i * ng * nq, st, arg + i * ng);
            for (int g = 0; g < ng; ++g) {
                if (mask[g])
                    e[g] = e[g] > 0.0 ? e[g] : 0.0;
                unresolved |= st[g] == G_UNRESOLVED;
            }
            result += unresolved;
        }
        if (ts != NULL)
            PyEval_RestoreThread(ts);
    }
    release_buffers(b, N_GRAD_ARGS);
    return PyLong_FromSsize_t(result);
fail:
    release_buffers(b, got);
    return NULL;
}

static PyObject *py_pair_table(PyObject *self, PyObject *const *args, Py_ssize_t nargs)
{
    (void)self;
    Py_buffer b[2];
    if (nargs != 2) {
        PyErr_SetString(PyExc_TypeError, "pair_table(mi, md) takes 2 arguments");
        return NULL;
    }
    if (get_buffer(args[0], &b[0], 0, 'i', "mi") < 0)
        return NULL;
    if (get_buffer(args[1], &b[1], 0, 'd', "md") < 0) {
        PyBuffer_Release(&b[0]);
        return NULL;
    }
    PyObject *out = NULL;
    const int *mi = b[0].buf;
    if (check_model(mi, b[0].len, b[1].len) == 0) {
        int np = mi[2], ng = mi[3];
        out = PyBytes_FromStringAndSize(NULL, table_size(np, ng));
        if (out != NULL) {
            pair_t *pairs = (pair_t *)PyBytes_AS_STRING(out);
            pair_table(mi, b[1].buf, pairs, (int *)(pairs + np));
        }
    }
    PyBuffer_Release(&b[0]);
    PyBuffer_Release(&b[1]);
    return out;
}

/* use_simd(flag) -> bool: use the AVX2 variant of the four-configuration blocks if flag and
 * the CPU has it (the default when the module loads); returns whether it is used now. Both
 * give the same numbers: the switch is there to check that. */
static PyObject *py_use_simd(PyObject *self, PyObject *flag)
{
    (void)self;
    int on = PyObject_IsTrue(flag);
    if (on < 0)
        return NULL;
    use_avx2 = on && cpu_has_avx2;
    return PyBool_FromLong(use_avx2);
}

static PyMethodDef methods[] = {
    {"use_simd", py_use_simd, METH_O,
     "use_simd(flag): use the AVX2 variant when flag and the CPU has it; returns whether it "
     "is used"},
    {"pair_table", (PyCFunction)(void (*)(void))py_pair_table, METH_FASTCALL,
     "pair_table(mi, md): the model's pairs as distances reads them (bytes)"},
    {"kernel", (PyCFunction)(void (*)(void))py_kernel, METH_FASTCALL,
     "kernel(mi, md, table): the distances of this model as a capsule for other extensions"},
    {"distances", (PyCFunction)(void (*)(void))py_distances, METH_FASTCALL,
     "distances(mi, md, table, q, est, low, low_min, valid): every group's minimum distance"},
    {"gradients", (PyCFunction)(void (*)(void))py_gradients, METH_FASTCALL,
     "gradients(mi, md, table, q, groups, est, grad, status, pair): the minimum distance of "
     "each group asked for and its gradient"},
    {NULL, NULL, 0, NULL}
};

static struct PyModuleDef module = {
    PyModuleDef_HEAD_INIT, "_primitives", "Batched clearance kernel of primitive models.", -1,
    methods, NULL, NULL, NULL, NULL
};

PyMODINIT_FUNC PyInit__primitives(void)
{
    const char *simd = "none";
#ifdef HAVE_AVX2_VARIANT
    __builtin_cpu_init();
    if (__builtin_cpu_supports("avx2")) {
        use_avx2 = cpu_has_avx2 = 1;
        simd = "avx2";
    }
#endif
    PyObject *mod = PyModule_Create(&module);
    if (mod != NULL && PyModule_AddStringConstant(mod, "SIMD", simd) < 0) {
        Py_DECREF(mod);
        return NULL;
    }
    return mod;
}
