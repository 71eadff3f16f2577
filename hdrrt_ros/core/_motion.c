/* Costs and validity of a batch of straight motions (Eq. 1 of [1]) in one call, compiled.
 *
 * See hdrrt_ros/core/cost.py (MotionCost.motions, _one_motion, _evaluate_with_ends) and
 * hdrrt_ros/core/field.py (PotentialField.evaluate) for the contracts: this is their
 * arithmetic, operation by operation, for a scene that hands over a compiled kernel
 * (_kernel_api.h). Python keeps what it computes with the BLAS or einsum (the motion
 * lengths, the bounds L_g(dq) of scene.motion_bounds, the weighted cost of a batch), so
 * that those numbers are its own.
 *
 *   context(scene, polylines, coef, cols, q_goal, lower, upper) -> capsule
 *     scene     PyCapsule HDRRT_SCENE_KERNEL (distances in the order of q)
 *     polylines PyCapsule HDRRT_POLYLINE_KERNEL, or None (a field without demonstrations)
 *     coef      float64 [lambda_goal, sigma_goal, lambda_paths / |P|, sigma_paths,
 *                        lambda_arms, sigma_arms, lambda_obs / |O|, sigma_obs, delta,
 *                        omega_P, omega_I, omega_D]
 *     cols      int32 [column of d(L_q, R_q) (-1: none), |O|, then the columns of
 *                      d(A_q, O_j): left arm j = 0 .. |O|-1, then the right arm]
 *     q_goal, lower, upper float64 (n,)
 *   motions(ctx, q_from, q_to, length, bounds, known_from, known_to, single)
 *       -> (comp, cost, valid, end_values, easy, points, clearance, offsets, step, pieces,
 *           piece_bound, n_fresh), or None when the kernels decline the batch (a row
 *           the scene's lower bound cannot decide, a value the polyline kernel does not
 *           take, a non-finite value): the caller then takes the Python path, which gives
 *           the exact scene's verdict or the error
 *     q_from, q_to float64 (m, n); length float64 (m,): |q_to - q_from| as Python computes
 *     it; bounds float64 (m, n_groups): L_g(q_to - q_from); known_from, known_to: None or
 *     FieldEvaluation-like objects (value, valid, group_clearance) of m rows or one row;
 *     single: the summation order of MotionCost._one_motion (m == 1), else of motions
 *     comp (m, 3): c_P, c_I, c_D; cost (m,) with single (the scalar expression), else None;
 *     valid (m,) bool: every point free and inside the limits; end_values (m, 2);
 *     easy (m,) bool: every piece passes c_a,g + c_b,g > L_g / p; points (P, n) and
 *     clearance (P, n_groups): the lower bounds at the points; offsets, pieces (m,) intp;
 *     step (m,): length / pieces; piece_bound (m, n_groups): L_g / p; n_fresh: the points
 *     sent to the scene
 *   evaluate(ctx, q) -> (value, valid, low_min, low, inside) or None (declined, as
 *     motions): V at configurations q (m, n), the scene's verdict, its lower bounds, and
 *     whether each configuration is inside the limits
 *   uncertified(ctx, points, clearance, a, h, piece_bound) -> (failed, n_points) or None:
 *     MotionCost._uncertified with per-group bounds (see py_uncertified)
 *   timers() -> (scene, field): seconds spent so far in the scene kernel, and in the
 *     polyline kernel and V (profiling)
 *
 * Sums follow numpy's: np.add.reduce adds the pairwise sum of all elements to 0,
 * np.add.reduceat starts from the first element of each slice and adds the pairwise sum
 * of the others, a reduction over the leading axis adds row by row. exp is numpy's own
 * loop (the one np.exp runs on float64), called in place on a contiguous buffer. Compiled
 * without floating-point contraction (-ffp-contract=off), like numpy's elementwise
 * operations.
 *
 * [1] N. Garcia, R. Suarez, J. Rosell, IEEE T-SMC: Systems, 2019.
 */
#define PY_SSIZE_T_CLEAN
#include <Python.h>
#define NPY_NO_DEPRECATED_API NPY_1_7_API_VERSION
#include <numpy/arrayobject.h>
#include <numpy/ufuncobject.h>
#include <math.h>
#include <string.h>
#include <time.h>

#include "_kernel_api.h"

#define CONTEXT "hdrrt_ros.motion_context"
#define PW_BLOCKSIZE 128
#define ROUNDING 1e-9
#define N_COEF 12
#define MAX_JOINTS 64
#define MAX_PATHS 256

/* numpy's float64 exp loop */
static PyUFuncGenericFunction exp_loop = NULL;
static void *exp_data = NULL;
/* time spent in the scene kernel, and in the polyline kernel and V (profiling) */
static double scene_seconds = 0.0, field_seconds = 0.0;

static void exp_in_place(double *x, Py_ssize_t n)
{
    if (n <= 0)
        return;
    char *args[2] = {(char *)x, (char *)x};
    npy_intp dims[1] = {n}, steps[2] = {sizeof(double), sizeof(double)};
    exp_loop(args, dims, steps, exp_data);
}

static inline double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

/* numpy's pairwise summation of x[0], x[s], ... (n terms; loops_utils.h.src) */
static double pairwise_sum(const double *x, Py_ssize_t n, Py_ssize_t s)
{
    if (n < 8) {
        double res = 0.0;
        for (Py_ssize_t i = 0; i < n; ++i)
            res += x[i * s];
        return res;
    }
    if (n <= PW_BLOCKSIZE) {
        double r[8];
        Py_ssize_t i;
        for (int j = 0; j < 8; ++j)
            r[j] = x[j * s];
        for (i = 8; i < n - (n % 8); i += 8)
            for (int j = 0; j < 8; ++j)
                r[j] += x[(i + j) * s];
        double res = ((r[0] + r[1]) + (r[2] + r[3])) + ((r[4] + r[5]) + (r[6] + r[7]));
        for (; i < n; ++i)
            res += x[i * s];
        return res;
    }
    Py_ssize_t n2 = n / 2;
    n2 -= n2 % 8;
    return pairwise_sum(x, n2, s) + pairwise_sum(x + n2 * s, n - n2, s);
}

/* np.add.reduce of a contiguous x (n terms) */
static inline double reduce_sum(const double *x, Py_ssize_t n)
{
    return 0.0 + pairwise_sum(x, n, 1);
}

/* np.add.reduceat's slice x[0 .. n-1] */
static inline double reduceat_sum(const double *x, Py_ssize_t n)
{
    return n > 1 ? x[0] + pairwise_sum(x + 1, n - 1, 1) : x[0];
}

typedef struct {
    PyObject *scene_capsule, *polyline_capsule;
    const hdrrt_scene_kernel *scene;
    const hdrrt_polyline_kernel *polylines;     /* NULL: no demonstrations */
    double coef[N_COEF];
    int n, n_groups, n_paths, col_arms, n_obs;
    int *col_obs;                               /* 2 n_obs */
    double *q_goal, *lower, *upper;             /* n each */
} context_t;

static void context_free(PyObject *capsule)
{
    context_t *c = PyCapsule_GetPointer(capsule, CONTEXT);
    if (c == NULL)
        return;
    Py_XDECREF(c->scene_capsule);
    Py_XDECREF(c->polyline_capsule);
    PyMem_Free(c->col_obs);
    PyMem_Free(c->q_goal);
    PyMem_Free(c);
}

/* a C-contiguous array of the given type and size (elements), as a borrowed pointer: the
 * array object stays referenced by the caller for the duration of the call */
static void *array_data(PyObject *obj, int type, Py_ssize_t size, const char *name)
{
    if (!PyArray_Check(obj) || PyArray_TYPE((PyArrayObject *)obj) != type
        || !PyArray_IS_C_CONTIGUOUS((PyArrayObject *)obj)
        || PyArray_SIZE((PyArrayObject *)obj) != size) {
        PyErr_Format(PyExc_ValueError, "%s: expected a C-contiguous %s array of %zd values",
                     name, type == NPY_DOUBLE ? "float64" : (type == NPY_INT32 ? "int32"
                                                                : "bool"), size);
        return NULL;
    }
    return PyArray_DATA((PyArrayObject *)obj);
}

static PyObject *py_context(PyObject *self, PyObject *const *args, Py_ssize_t nargs)
{
    (void)self;
    if (nargs != 7) {
        PyErr_SetString(PyExc_TypeError, "context(scene, polylines, coef, cols, q_goal, lower, "
                        "upper) takes 7 arguments");
        return NULL;
    }
    const hdrrt_scene_kernel *scene = PyCapsule_GetPointer(args[0], HDRRT_SCENE_KERNEL);
    if (scene == NULL)
        return NULL;
    const hdrrt_polyline_kernel *polylines = NULL;
    if (args[1] != Py_None
        && (polylines = PyCapsule_GetPointer(args[1], HDRRT_POLYLINE_KERNEL)) == NULL)
        return NULL;
    const int n = scene->n_q, ng = scene->n_groups;
    if (n < 1 || n > MAX_JOINTS || (polylines != NULL && polylines->n_paths > MAX_PATHS)) {
        PyErr_Format(PyExc_ValueError, "%d joints, %d polylines: at most %d and %d", n,
                     polylines != NULL ? polylines->n_paths : 0, MAX_JOINTS, MAX_PATHS);
        return NULL;
    }
    if (polylines != NULL && polylines->n != n) {
        PyErr_Format(PyExc_ValueError, "polylines of %d dimensions for a scene of %d joints",
                     polylines->n, n);
        return NULL;
    }
    const double *coef = array_data(args[2], NPY_DOUBLE, N_COEF, "coef");
    if (coef == NULL)
        return NULL;
    if (!PyArray_Check(args[3]) || PyArray_TYPE((PyArrayObject *)args[3]) != NPY_INT32
        || !PyArray_IS_C_CONTIGUOUS((PyArrayObject *)args[3])
        || PyArray_SIZE((PyArrayObject *)args[3]) < 2) {
        PyErr_SetString(PyExc_ValueError, "cols: expected a C-contiguous int32 array");
        return NULL;
    }
    const int *cols = PyArray_DATA((PyArrayObject *)args[3]);
    const int n_obs = cols[1];
    if (n_obs < 0 || PyArray_SIZE((PyArrayObject *)args[3]) != 2 + 2 * (Py_ssize_t)n_obs
        || cols[0] < -1 || cols[0] >= ng) {
        PyErr_SetString(PyExc_ValueError, "cols: [arms column or -1, |O|, 2 |O| columns]");
        return NULL;
    }
    for (int k = 0; k < 2 * n_obs; ++k) {
        if (cols[2 + k] < 0 || cols[2 + k] >= ng) {
            PyErr_Format(PyExc_ValueError, "cols: obstacle column %d outside 0 .. %d",
                         cols[2 + k], ng - 1);
            return NULL;
        }
    }
    const double *limits[3];
    static const char *names[3] = {"q_goal", "lower", "upper"};
    for (int k = 0; k < 3; ++k)
        if ((limits[k] = array_data(args[4 + k], NPY_DOUBLE, n, names[k])) == NULL)
            return NULL;
    context_t *c = PyMem_Calloc(1, sizeof(context_t));
    if (c == NULL)
        return PyErr_NoMemory();
    c->col_obs = PyMem_Malloc(sizeof(int) * (2 * (size_t)n_obs + 1));
    c->q_goal = PyMem_Malloc(sizeof(double) * 3 * (size_t)n);
    if (c->col_obs == NULL || c->q_goal == NULL) {
        PyMem_Free(c->col_obs);
        PyMem_Free(c->q_goal);
        PyMem_Free(c);
        return PyErr_NoMemory();
    }
    c->lower = c->q_goal + n;
    c->upper = c->lower + n;
    memcpy(c->q_goal, limits[0], sizeof(double) * n);
    memcpy(c->lower, limits[1], sizeof(double) * n);
    memcpy(c->upper, limits[2], sizeof(double) * n);
    memcpy(c->col_obs, cols + 2, sizeof(int) * 2 * (size_t)n_obs);
    memcpy(c->coef, coef, sizeof(c->coef));
    c->scene = scene;
    c->polylines = polylines;
    c->n = n;
    c->n_groups = ng;
    c->n_paths = polylines != NULL ? polylines->n_paths : 0;
    c->col_arms = cols[0];
    c->n_obs = n_obs;
    c->scene_capsule = args[0];
    Py_INCREF(args[0]);
    c->polyline_capsule = args[1];
    Py_INCREF(args[1]);
    PyObject *capsule = PyCapsule_New(c, CONTEXT, context_free);
    if (capsule == NULL) {
        Py_DECREF(args[0]);
        Py_DECREF(args[1]);
        PyMem_Free(c->col_obs);
        PyMem_Free(c->q_goal);
        PyMem_Free(c);
    }
    return capsule;
}

/* the exp arguments per configuration: goal, paths, arms, obstacles */
static inline Py_ssize_t exp_width(const context_t *c)
{
    return 2 + c->n_paths + 2 * (Py_ssize_t)c->n_obs;
}

/* Scene, polylines and V of q (m, n): est and low (m, n_groups), low_min, valid (m),
 * value (m); work: (n_paths + exp_width) m doubles. Returns 0, or 1 when a kernel declines
 * (see motions), or -1 with an exception set. PotentialField.evaluate operation by
 * operation: V = (V_goal + V_paths) + (V_arms + V_obs). */
static int field_values(const context_t *c, const double *q, Py_ssize_t m, double *est,
                        double *low, double *low_min, char *valid, double *value,
                        double *work)
{
    const int n = c->n, ng = c->n_groups, n_paths = c->n_paths, n_obs = c->n_obs;
    const double *k = c->coef;
    if (m == 0)
        return 0;
    double t0 = now();
    Py_ssize_t r = c->scene->query(c->scene->self, q, m, est, low, low_min, valid);
    double t1 = now();
    scene_seconds += t1 - t0;
    if (r == HDRRT_NO_MEMORY) {
        PyErr_NoMemory();
        return -1;
    }
    if (r != 0)
        return 1;
    double *d = work, *e = work + (Py_ssize_t)n_paths * m;
    if (n_paths) {
        r = c->polylines->distances(c->polylines->self, q, m, d);
        if (r == HDRRT_NO_MEMORY) {
            PyErr_NoMemory();
            return -1;
        }
        if (r != 0)
            return 1;
    }
    const Py_ssize_t w = exp_width(c);
    const double neg_goal = -k[1], neg_path = -k[3], neg_arms = -k[5], neg_obs = -k[7];
    for (Py_ssize_t i = 0; i < m; ++i) {
        double *ei = e + i * w, sq[MAX_JOINTS];
        const double *qi = q + i * n, *g = est + i * ng;
        /* -sigma_goal * ((q - q_goal) * (q - q_goal)).sum(axis=1) */
        for (int j = 0; j < n; ++j) {
            const double x = qi[j] - c->q_goal[j];
            sq[j] = x * x;
        }
        ei[0] = neg_goal * reduce_sum(sq, n);
        /* -sigma_paths * d * d, -sigma_arms * d * d, -sigma_obs * (d * d) */
        for (int p = 0; p < n_paths; ++p) {
            const double dp = d[(Py_ssize_t)p * m + i];
            ei[1 + p] = neg_path * dp * dp;
        }
        const double a = c->col_arms >= 0 ? g[c->col_arms] : INFINITY;
        ei[1 + n_paths] = neg_arms * a * a;
        for (int o = 0; o < 2 * n_obs; ++o) {
            const double x = g[c->col_obs[o]];
            ei[2 + n_paths + o] = neg_obs * (x * x);
        }
    }
    exp_in_place(e, w * m);
    for (Py_ssize_t i = 0; i < m; ++i) {
        const double *ei = e + i * w;
        double v = k[0] * (1.0 - ei[0]);
        if (n_paths) {
            /* (1 - exp(...)).sum(axis=0) of (n_paths, m): row by row, or, for a single
             * configuration (the axis of length 1 dropped), a contiguous reduction */
            double t[MAX_PATHS], acc;
            for (int p = 0; p < n_paths; ++p)
                t[p] = 1.0 - ei[1 + p];
            if (m == 1) {
                acc = reduce_sum(t, n_paths);
            } else {
                acc = t[0];
                for (int p = 1; p < n_paths; ++p)
                    acc = acc + t[p];
            }
            v = v + k[2] * acc;
        }
        double rep = k[4] * ei[1 + n_paths];
        if (n_obs)
            rep = rep + k[6] * reduce_sum(ei + 2 + n_paths, 2 * (Py_ssize_t)n_obs);
        value[i] = v + rep;
    }
    field_seconds += now() - t1;
    return 0;
}

/* The value, valid and group clearance arrays of a known end (FieldEvaluation-like) */
typedef struct {
    PyObject *value, *valid, *groups;
    const double *v, *g;
    const char *ok;
    Py_ssize_t rows;
} known_t;

static void known_release(known_t *k)
{
    Py_XDECREF(k->value);
    Py_XDECREF(k->valid);
    Py_XDECREF(k->groups);
}

/* 0: read (or None: k->rows = 0), 1: not usable here (no group clearances, another
 * layout): the caller declines, -1: an exception */
static int known_read(PyObject *obj, Py_ssize_t m, int ng, known_t *k)
{
    memset(k, 0, sizeof(*k));
    if (obj == Py_None)
        return 0;
    k->value = PyObject_GetAttrString(obj, "value");
    k->valid = k->value ? PyObject_GetAttrString(obj, "valid") : NULL;
    k->groups = k->valid ? PyObject_GetAttrString(obj, "group_clearance") : NULL;
    if (k->groups == NULL)
        return -1;
    PyArrayObject *v = (PyArrayObject *)k->value, *ok = (PyArrayObject *)k->valid,
                  *g = (PyArrayObject *)k->groups;
    if (!PyArray_Check(k->value) || !PyArray_Check(k->valid) || !PyArray_Check(k->groups))
        return 1;
    Py_ssize_t rows = PyArray_SIZE(v);
    if ((rows != m && rows != 1) || PyArray_TYPE(v) != NPY_DOUBLE
        || !PyArray_IS_C_CONTIGUOUS(v) || PyArray_TYPE(ok) != NPY_BOOL
        || !PyArray_IS_C_CONTIGUOUS(ok) || PyArray_SIZE(ok) != rows
        || PyArray_TYPE(g) != NPY_DOUBLE || !PyArray_IS_C_CONTIGUOUS(g)
        || PyArray_SIZE(g) != rows * ng)
        return 1;
    k->v = PyArray_DATA(v);
    k->ok = PyArray_DATA(ok);
    k->g = PyArray_DATA(g);
    k->rows = rows;
    return 0;
}

static PyObject *new_array(int nd, npy_intp d0, npy_intp d1, int type)
{
    npy_intp dims[2] = {d0, d1};
    return PyArray_SimpleNew(nd, dims, type);
}

#define N_OUT 11

/* The context of a call that takes `expected` arguments, the context capsule first; NULL
 * with the exception set when the count or the capsule is wrong (usage: the call's
 * signature, quoted in the message) */
static const context_t *call_context(PyObject *const *args, Py_ssize_t nargs,
                                     Py_ssize_t expected, const char *usage)
{
    if (nargs != expected) {
        PyErr_Format(PyExc_TypeError, "%s takes %zd arguments", usage, expected);
        return NULL;
    }
    return PyCapsule_GetPointer(args[0], CONTEXT);
}

static PyObject *py_motions(PyObject *self, PyObject *const *args, Py_ssize_t nargs)
{
    (void)self;
    const context_t *c = call_context(args, nargs, 8, "motions(ctx, q_from, q_to, length, "
                                      "bounds, known_from, known_to, single)");
    if (c == NULL)
        return NULL;
    const int n = c->n, ng = c->n_groups;
    if (!PyArray_Check(args[1]) || PyArray_NDIM((PyArrayObject *)args[1]) != 2) {
        PyErr_SetString(PyExc_ValueError, "q_from: expected an (m, n) float64 array");
        return NULL;
    }
    const Py_ssize_t m = PyArray_DIM((PyArrayObject *)args[1], 0);
    const double *qf = array_data(args[1], NPY_DOUBLE, m * n, "q_from");
    const double *qt = qf ? array_data(args[2], NPY_DOUBLE, m * n, "q_to") : NULL;
    const double *len = qt ? array_data(args[3], NPY_DOUBLE, m, "length") : NULL;
    const double *bounds = len ? array_data(args[4], NPY_DOUBLE, m * ng, "bounds") : NULL;
    if (bounds == NULL)
        return NULL;
    const int single = PyObject_IsTrue(args[7]);
    if (single < 0)
        return NULL;
    if (single && m != 1) {
        PyErr_SetString(PyExc_ValueError, "single: for one motion only");
        return NULL;
    }
    known_t kf, kt;
    PyObject *result = NULL, *out[N_OUT] = {NULL};
    double *scratch = NULL;
    int r = known_read(args[5], m, ng, &kf);
    int r2 = r == 0 ? known_read(args[6], m, ng, &kt) : (memset(&kt, 0, sizeof(kt)), 0);
    if (r < 0 || r2 < 0)
        goto done;
    if (r > 0 || r2 > 0) {
        result = Py_None;
        Py_INCREF(result);
        goto done;
    }
    /* pieces and the layout of the points */
    npy_intp total = 0;
    out[7] = new_array(1, m, 0, NPY_INTP);      /* offsets */
    out[9] = new_array(1, m, 0, NPY_INTP);      /* pieces */
    if (out[7] == NULL || out[9] == NULL)
        goto done;
    npy_intp *off = PyArray_DATA((PyArrayObject *)out[7]);
    npy_intp *pieces = PyArray_DATA((PyArrayObject *)out[9]);
    const double delta_max = c->coef[8];
    for (Py_ssize_t i = 0; i < m; ++i) {
        double p = ceil(len[i] / delta_max - ROUNDING);
        if (!(p < 1e9)) {
            /* a huge or non-finite length: the Python path */
            result = Py_None;
            Py_INCREF(result);
            goto done;
        }
        pieces[i] = p > 1.0 ? (npy_intp)p : 1;
        off[i] = total;
        total += pieces[i] + 1;
    }
    out[0] = new_array(2, m, 3, NPY_DOUBLE);             /* comp */
    out[2] = new_array(1, m, 0, NPY_BOOL);               /* valid */
    out[3] = new_array(2, m, 2, NPY_DOUBLE);             /* end_values */
    out[4] = new_array(1, m, 0, NPY_BOOL);               /* easy */
    out[5] = new_array(2, total, n, NPY_DOUBLE);         /* points */
    out[6] = new_array(2, total, ng, NPY_DOUBLE);        /* clearance */
    out[8] = new_array(1, m, 0, NPY_DOUBLE);             /* step */
    out[10] = new_array(2, m, ng, NPY_DOUBLE);           /* piece_bound */
    if (single)
        out[1] = new_array(1, 1, 0, NPY_DOUBLE);         /* cost */
    for (int j = 0; j < N_OUT; ++j)
        if (out[j] == NULL && !(j == 1 && !single))
            goto done;
    double *comp = PyArray_DATA((PyArrayObject *)out[0]);
    char *valid = PyArray_DATA((PyArrayObject *)out[2]);
    double *ends = PyArray_DATA((PyArrayObject *)out[3]);
    char *easy = PyArray_DATA((PyArrayObject *)out[4]);
    double *points = PyArray_DATA((PyArrayObject *)out[5]);
    double *clear = PyArray_DATA((PyArrayObject *)out[6]);
    double *step = PyArray_DATA((PyArrayObject *)out[8]);
    double *pbound = PyArray_DATA((PyArrayObject *)out[10]);
    /* the points: q_from + (j / p) (q_to - q_from), and which of them are fresh */
    const Py_ssize_t w = exp_width(c);
    const size_t per_fresh = (size_t)n + 2 * (size_t)ng + 2 + (size_t)c->n_paths + (size_t)w;
    /* value, dv, the fresh points' flags (bytes), and per fresh point per_fresh */
    scratch = PyMem_Malloc(sizeof(double) * ((size_t)total * (per_fresh + 3) + (size_t)n));
    if (scratch == NULL) {
        PyErr_NoMemory();
        goto done;
    }
    double *value = scratch, *dv = value + total, *delta = dv + total;
    double *fq = delta + n, *fest = fq + (size_t)total * n, *flow = fest + (size_t)total * ng;
    double *fmin = flow + (size_t)total * ng, *fval = fmin + total;
    double *work = fval + total;
    char *fok = (char *)(work + (size_t)total * (c->n_paths + w));
    Py_ssize_t n_fresh = 0;
    for (Py_ssize_t i = 0; i < m; ++i) {
        const double *a = qf + i * n, *b = qt + i * n;
        const npy_intp p = pieces[i];
        for (int j = 0; j < n; ++j)
            delta[j] = b[j] - a[j];
        for (npy_intp s = 0; s <= p; ++s) {
            const double f = (double)s / (double)p;
            double *x = points + (off[i] + s) * n;
            for (int j = 0; j < n; ++j)
                x[j] = a[j] + f * delta[j];
            if ((s == 0 && kf.rows) || (s == p && kt.rows))
                continue;
            memcpy(fq + n_fresh * n, x, sizeof(double) * n);
            ++n_fresh;
        }
    }
    r = field_values(c, fq, n_fresh, fest, flow, fmin, fok, fval, work);
    if (r < 0)
        goto done;
    if (r > 0) {
        result = Py_None;
        Py_INCREF(result);
        goto done;
    }
    /* every point's V, validity and clearances, fresh or known */
    Py_ssize_t f = 0;
    const double *k = c->coef;
    for (Py_ssize_t i = 0; i < m; ++i) {
        const npy_intp p = pieces[i], o = off[i];
        const double *a = qf + i * n, *b = qt + i * n;
        int ok = 1;
        for (int j = 0; j < n; ++j)
            ok &= (a[j] >= c->lower[j]) & (a[j] <= c->upper[j]) & (b[j] >= c->lower[j])
                & (b[j] <= c->upper[j]);
        for (npy_intp s = 0; s <= p; ++s) {
            const known_t *kn = (s == 0 && kf.rows) ? &kf : (s == p && kt.rows) ? &kt : NULL;
            double *g = clear + (o + s) * ng;
            if (kn != NULL) {
                const Py_ssize_t row = kn->rows == 1 ? 0 : i;
                value[o + s] = kn->v[row];
                ok &= kn->ok[row] != 0;
                memcpy(g, kn->g + row * ng, sizeof(double) * ng);
            } else {
                value[o + s] = fval[f];
                ok &= fok[f] != 0;
                memcpy(g, flow + f * ng, sizeof(double) * ng);
                ++f;
            }
        }
        valid[i] = (char)ok;
        const double *v = value + o;
        for (npy_intp s = 0; s < p; ++s)
            dv[s] = fabs(v[s + 1] - v[s]);
        const double length = len[i], h = length / (double)p;
        double c_i, c_d;
        if (single) {
            /* step * (float(v.sum()) - 0.5 * float(v[0] + v[-1])),
             * float(np.abs(v[1:] - v[:-1]).sum()) */
            c_i = h * (reduce_sum(v, p + 1) - 0.5 * (v[0] + v[p]));
            c_d = reduce_sum(dv, p);
        } else {
            /* step * (np.add.reduceat(v, offsets) - 0.5 * (v[offsets] + v[ends - 1])), and
             * np.add.reduceat(dv, offsets) with dv[ends - 1] = 0 */
            c_i = h * (reduceat_sum(v, p + 1) - 0.5 * (v[0] + v[p]));
            dv[p] = 0.0;
            c_d = reduceat_sum(dv, p + 1);
        }
        comp[3 * i] = length;
        comp[3 * i + 1] = c_i;
        comp[3 * i + 2] = c_d;
        step[i] = h;
        ends[2 * i] = v[0];
        ends[2 * i + 1] = v[p];
        if (single)
            *(double *)PyArray_DATA((PyArrayObject *)out[1]) =
                k[9] * length + k[10] * c_i + k[11] * c_d;
        /* every piece certified by its ends' clearances: c_a,g + c_b,g > L_g / p */
        double *pb = pbound + i * ng;
        for (int g = 0; g < ng; ++g)
            pb[g] = bounds[i * ng + g] / (double)p;
        int all = 1;
        for (npy_intp s = 0; s < p && all; ++s) {
            const double *ca = clear + (o + s) * ng, *cb = ca + ng;
            for (int g = 0; g < ng; ++g)
                all &= ca[g] + cb[g] > pb[g];
        }
        easy[i] = (char)all;
    }
    if (!single) {
        out[1] = Py_None;
        Py_INCREF(Py_None);
    }
    result = PyTuple_New(N_OUT + 1);
    if (result == NULL)
        goto done;
    for (int j = 0; j < N_OUT; ++j) {
        PyTuple_SET_ITEM(result, j, out[j]);
        out[j] = NULL;
    }
    PyObject *nf = PyLong_FromSsize_t(n_fresh);
    if (nf == NULL) {
        Py_CLEAR(result);
        goto done;
    }
    PyTuple_SET_ITEM(result, N_OUT, nf);
done:
    for (int j = 0; j < N_OUT; ++j)
        Py_XDECREF(out[j]);
    PyMem_Free(scratch);
    known_release(&kf);
    known_release(&kt);
    return result;
}

static PyObject *py_evaluate(PyObject *self, PyObject *const *args, Py_ssize_t nargs)
{
    (void)self;
    const context_t *c = call_context(args, nargs, 2, "evaluate(ctx, q)");
    if (c == NULL)
        return NULL;
    if (!PyArray_Check(args[1]) || PyArray_NDIM((PyArrayObject *)args[1]) != 2) {
        PyErr_SetString(PyExc_ValueError, "q: expected an (m, n) float64 array");
        return NULL;
    }
    const Py_ssize_t m = PyArray_DIM((PyArrayObject *)args[1], 0);
    const double *q = array_data(args[1], NPY_DOUBLE, m * c->n, "q");
    if (q == NULL)
        return NULL;
    PyObject *value = new_array(1, m, 0, NPY_DOUBLE), *valid = new_array(1, m, 0, NPY_BOOL);
    PyObject *low_min = new_array(1, m, 0, NPY_DOUBLE);
    PyObject *low = new_array(2, m, c->n_groups, NPY_DOUBLE);
    PyObject *inside = new_array(1, m, 0, NPY_BOOL);
    double *scratch = PyMem_Malloc(sizeof(double) * ((size_t)m * ((size_t)c->n_groups
                                                                 + c->n_paths
                                                                 + exp_width(c)) + 1));
    PyObject *result = NULL;
    if (value == NULL || valid == NULL || low_min == NULL || low == NULL || inside == NULL
        || scratch == NULL) {
        if (scratch == NULL)
            PyErr_NoMemory();
        goto done;
    }
    int r = field_values(c, q, m, scratch, PyArray_DATA((PyArrayObject *)low),
                         PyArray_DATA((PyArrayObject *)low_min),
                         PyArray_DATA((PyArrayObject *)valid),
                         PyArray_DATA((PyArrayObject *)value),
                         scratch + (size_t)m * c->n_groups);
    if (r < 0)
        goto done;
    if (r > 0) {
        result = Py_None;
        Py_INCREF(result);
        goto done;
    }
    char *in = PyArray_DATA((PyArrayObject *)inside);
    for (Py_ssize_t i = 0; i < m; ++i) {
        int ok = 1;
        for (int j = 0; j < c->n; ++j)
            ok &= (q[i * c->n + j] >= c->lower[j]) & (q[i * c->n + j] <= c->upper[j]);
        in[i] = (char)ok;
    }
    result = PyTuple_Pack(5, value, valid, low_min, low, inside);
done:
    Py_XDECREF(inside);
    Py_XDECREF(value);
    Py_XDECREF(valid);
    Py_XDECREF(low_min);
    Py_XDECREF(low);
    PyMem_Free(scratch);
    return result;
}

/* uncertified(ctx, points, clearance, a, h, piece_bound) -> (failed, n_points) or None:
 * MotionCost._uncertified with per-group bounds, round by round as there (the same scene
 * batches in the same order, so the same numbers): the pieces (points[a], points[a + 1])
 * that their ends' clearances do not certify are split into n = max(2, min(ceil(max_g
 * 2 L_g / max(c_a,g + c_b,g, 1e-300)), ceil(h / (delta / 64)))) sub-pieces, the inner points
 * of every piece of a round go to the scene in one batch, a piece with a point in
 * collision fails, and its sub-pieces still uncertain go to the next round, or fail when
 * they are no longer than delta / 64. None: the scene kernel declines a batch (the caller
 * takes the Python path). */
static PyObject *py_uncertified(PyObject *self, PyObject *const *args, Py_ssize_t nargs)
{
    (void)self;
    const context_t *c = call_context(args, nargs, 6, "uncertified(ctx, points, clearance, a, "
                                      "h, piece_bound)");
    if (c == NULL)
        return NULL;
    const int n = c->n, ng = c->n_groups;
    if (!PyArray_Check(args[1]) || !PyArray_Check(args[3])) {
        PyErr_SetString(PyExc_ValueError, "points, a: expected arrays");
        return NULL;
    }
    const Py_ssize_t n_pts = PyArray_SIZE((PyArrayObject *)args[1]) / n;
    const Py_ssize_t k = PyArray_SIZE((PyArrayObject *)args[3]);
    const double *points = array_data(args[1], NPY_DOUBLE, n_pts * n, "points");
    const double *clear = points ? array_data(args[2], NPY_DOUBLE, n_pts * ng, "clearance")
                                 : NULL;
    const npy_intp *a = clear ? array_data(args[3], NPY_INTP, k, "a") : NULL;
    const double *h = a ? array_data(args[4], NPY_DOUBLE, k, "h") : NULL;
    const double *bound = h ? array_data(args[5], NPY_DOUBLE, k * ng, "piece_bound") : NULL;
    if (bound == NULL)
        return NULL;
    for (Py_ssize_t j = 0; j < k; ++j) {
        if (a[j] < 0 || a[j] + 1 >= n_pts) {
            PyErr_Format(PyExc_IndexError, "a[%zd] = %zd: not a piece of %zd points", j,
                         (Py_ssize_t)a[j], n_pts);
            return NULL;
        }
    }
    PyObject *failed_obj = new_array(1, k, 0, NPY_BOOL);
    if (failed_obj == NULL)
        return NULL;
    char *failed = PyArray_DATA((PyArrayObject *)failed_obj);
    if (k > 0)
        memset(failed, 0, (size_t)k);
    /* the open pieces of a round: owner, ends, clearances of the ends, h, bounds */
    Py_ssize_t n_open = 0, cap = 0, sent = 0;
    npy_intp *own = NULL;
    double *qa = NULL, *qb = NULL, *ca = NULL, *cb = NULL, *hh = NULL, *bb = NULL;
    double *buf = NULL, *est = NULL, *low = NULL, *lmin = NULL;
    char *ok = NULL;
    npy_intp *nsub = NULL;
    PyObject *result = NULL;
    int declined = 0;
#define GROW(ptr, count, type) do { type *t_ = PyMem_Realloc(ptr, sizeof(type) * ((size_t)(count) + 1)); \
        if (t_ == NULL) { PyErr_NoMemory(); goto done; } ptr = t_; } while (0)
    for (Py_ssize_t j = 0; j < k; ++j) {
        const double *c0 = clear + a[j] * ng, *c1 = c0 + ng, *b = bound + j * ng;
        int unsure = 0;
        for (int g = 0; g < ng; ++g)
            unsure |= c0[g] + c1[g] <= b[g];
        if (!unsure)
            continue;
        if (n_open == cap) {
            cap = 2 * cap + 16;
            GROW(own, cap, npy_intp); GROW(qa, cap * n, double); GROW(qb, cap * n, double);
            GROW(ca, cap * ng, double); GROW(cb, cap * ng, double); GROW(hh, cap, double);
            GROW(bb, cap * ng, double);
        }
        own[n_open] = j;
        memcpy(qa + n_open * n, points + a[j] * n, sizeof(double) * n);
        memcpy(qb + n_open * n, points + (a[j] + 1) * n, sizeof(double) * n);
        memcpy(ca + n_open * ng, c0, sizeof(double) * ng);
        memcpy(cb + n_open * ng, c1, sizeof(double) * ng);
        hh[n_open] = h[j];
        memcpy(bb + n_open * ng, b, sizeof(double) * ng);
        ++n_open;
    }
    const double min_h = c->coef[8] / 64.0;
    while (n_open > 0) {
        /* sub-pieces per open piece, and the round's inner points */
        GROW(nsub, n_open, npy_intp);
        Py_ssize_t n_inner = 0;
        for (Py_ssize_t i = 0; i < n_open; ++i) {
            double need = -INFINITY;
            for (int g = 0; g < ng; ++g) {
                double sum = ca[i * ng + g] + cb[i * ng + g];
                double r = 2.0 * bb[i * ng + g] / (sum >= 1e-300 || sum != sum ? sum : 1e-300);
                need = (r > need || r != r) ? r : need;
            }
            double x = ceil(need), y = ceil(hh[i] / min_h);
            double v = (x <= y || x != x) ? x : y;
            if (!(v < 1e9)) {
                declined = 1;
                goto done;
            }
            npy_intp p = (npy_intp)v;
            nsub[i] = p > 2 ? p : 2;
            n_inner += nsub[i] - 1;
        }
        GROW(buf, n_inner * n, double); GROW(est, n_inner * ng, double);
        GROW(low, n_inner * ng, double); GROW(lmin, n_inner, double);
        GROW(ok, n_inner, char);
        Py_ssize_t r = 0;
        for (Py_ssize_t i = 0; i < n_open; ++i) {
            const double *x0 = qa + i * n, *x1 = qb + i * n;
            for (npy_intp s = 1; s < nsub[i]; ++s, ++r) {
                const double f = (double)s / (double)nsub[i];
                for (int j = 0; j < n; ++j)
                    buf[r * n + j] = x0[j] + f * (x1[j] - x0[j]);
            }
        }
        double t0 = now();
        Py_ssize_t res = n_inner ? c->scene->query(c->scene->self, buf, n_inner, est, low,
                                                   lmin, ok) : 0;
        scene_seconds += now() - t0;
        if (res == HDRRT_NO_MEMORY) {
            PyErr_NoMemory();
            goto done;
        }
        if (res != 0) {
            declined = 1;
            goto done;
        }
        sent += n_inner;
        /* pieces with a point in collision fail; their open sub-pieces go on */
        Py_ssize_t next = 0;
        npy_intp *own2 = NULL;
        double *qa2 = NULL, *qb2 = NULL, *ca2 = NULL, *cb2 = NULL, *hh2 = NULL, *bb2 = NULL;
        Py_ssize_t cap2 = 0;
        r = 0;
        /* first the hits and the too-fine failures of this round (as numpy sets them
         * before dropping the sub-pieces of failed pieces) */
        for (int pass = 0; pass < 2; ++pass) {
            r = 0;
            for (Py_ssize_t i = 0; i < n_open; ++i) {
                const npy_intp p = nsub[i];
                int hit = 0;
                for (npy_intp s = 1; s < p; ++s)
                    hit |= !ok[r + s - 1];
                if (pass == 0 && hit)
                    failed[own[i]] = 1;
                const double sub_h = hh[i] / (double)p;
                for (npy_intp s = 0; s < p && !hit; ++s) {
                    const double *c0 = s == 0 ? ca + i * ng : low + (r + s - 1) * ng;
                    const double *c1 = s + 1 == p ? cb + i * ng : low + (r + s) * ng;
                    int open = 0;
                    for (int g = 0; g < ng; ++g)
                        open |= c0[g] + c1[g] <= bb[i * ng + g] / (double)p;
                    if (!open)
                        continue;
                    if (sub_h <= min_h * (1 + 1e-9)) {
                        if (pass == 0)
                            failed[own[i]] = 1;
                        continue;
                    }
                    if (pass == 0 || failed[own[i]])
                        continue;
                    if (next == cap2) {
                        cap2 = 2 * cap2 + 16;
                        GROW(own2, cap2, npy_intp); GROW(qa2, cap2 * n, double);
                        GROW(qb2, cap2 * n, double); GROW(ca2, cap2 * ng, double);
                        GROW(cb2, cap2 * ng, double); GROW(hh2, cap2, double);
                        GROW(bb2, cap2 * ng, double);
                    }
                    own2[next] = own[i];
                    const double *x0 = qa + i * n, *x1 = qb + i * n;
                    const double f0 = (double)s / (double)p, f1 = (double)(s + 1) / (double)p;
                    for (int j = 0; j < n; ++j) {
                        qa2[next * n + j] = x0[j] + f0 * (x1[j] - x0[j]);
                        qb2[next * n + j] = x0[j] + f1 * (x1[j] - x0[j]);
                    }
                    memcpy(ca2 + next * ng, c0, sizeof(double) * ng);
                    memcpy(cb2 + next * ng, c1, sizeof(double) * ng);
                    hh2[next] = sub_h;
                    for (int g = 0; g < ng; ++g)
                        bb2[next * ng + g] = bb[i * ng + g] / (double)p;
                    ++next;
                }
                r += p - 1;
            }
        }
        PyMem_Free(own); PyMem_Free(qa); PyMem_Free(qb); PyMem_Free(ca); PyMem_Free(cb);
        PyMem_Free(hh); PyMem_Free(bb);
        own = own2; qa = qa2; qb = qb2; ca = ca2; cb = cb2; hh = hh2; bb = bb2;
        n_open = next;
    }
#undef GROW
    result = Py_BuildValue("(On)", failed_obj, sent);
done:
    if (declined && !PyErr_Occurred()) {
        result = Py_None;
        Py_INCREF(result);
    }
    Py_DECREF(failed_obj);
    PyMem_Free(own); PyMem_Free(qa); PyMem_Free(qb); PyMem_Free(ca); PyMem_Free(cb);
    PyMem_Free(hh); PyMem_Free(bb); PyMem_Free(buf); PyMem_Free(est); PyMem_Free(low);
    PyMem_Free(lmin); PyMem_Free(ok); PyMem_Free(nsub);
    return result;
}

static PyObject *py_timers(PyObject *self, PyObject *unused)
{
    (void)self;
    (void)unused;
    return Py_BuildValue("(dd)", scene_seconds, field_seconds);
}

static PyMethodDef methods[] = {
    {"context", (PyCFunction)(void (*)(void))py_context, METH_FASTCALL,
     "context(scene, polylines, coef, cols, q_goal, lower, upper): what motions needs"},
    {"motions", (PyCFunction)(void (*)(void))py_motions, METH_FASTCALL,
     "motions(ctx, q_from, q_to, length, bounds, known_from, known_to, single): costs, "
     "validity and clearances of straight motions, or None (declined)"},
    {"evaluate", (PyCFunction)(void (*)(void))py_evaluate, METH_FASTCALL,
     "evaluate(ctx, q): V, validity and lower bounds of configurations, or None (declined)"},
    {"uncertified", (PyCFunction)(void (*)(void))py_uncertified, METH_FASTCALL,
     "uncertified(ctx, points, clearance, a, h, piece_bound): the pieces that cannot be "
     "certified (MotionCost._uncertified), or None (declined)"},
    {"timers", py_timers, METH_NOARGS,
     "timers(): seconds spent so far in the scene kernel, and in the polylines and V"},
    {NULL, NULL, 0, NULL}
};

static struct PyModuleDef module = {
    PyModuleDef_HEAD_INIT, "_motion", "Costs and validity of straight motions, compiled.", -1,
    methods, NULL, NULL, NULL, NULL
};

PyMODINIT_FUNC PyInit__motion(void)
{
    import_array();
    import_umath();
    PyObject *numpy = PyImport_ImportModule("numpy");
    if (numpy == NULL)
        return NULL;
    PyObject *exp = PyObject_GetAttrString(numpy, "exp");
    Py_DECREF(numpy);
    if (exp == NULL)
        return NULL;
    if (PyObject_TypeCheck(exp, &PyUFunc_Type)) {
        PyUFuncObject *uf = (PyUFuncObject *)exp;
        for (int i = 0; i < uf->ntypes; ++i) {
            if (uf->types[2 * i] == NPY_DOUBLE && uf->types[2 * i + 1] == NPY_DOUBLE) {
                exp_loop = uf->functions[i];
                exp_data = uf->data != NULL ? uf->data[i] : NULL;
                break;
            }
        }
    }
    Py_DECREF(exp);
    if (exp_loop == NULL) {
        PyErr_SetString(PyExc_ImportError, "numpy.exp has no float64 loop");
        return NULL;
    }
    return PyModule_Create(&module);
}
