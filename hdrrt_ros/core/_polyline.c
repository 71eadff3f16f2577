/* Point-to-polyline distances of V_paths (Eq. 4 of [1]), compiled.
 *
 * See hdrrt_ros/core/field.py (Polylines) for the contract and the layout, built there:
 *   SIMD: "avx2+fma" when the CPU runs the AVX2 and FMA variants, else "none"
 *   use_simd(flag) -> bool: switch them off and on again (the same numbers either way)
 *   distances(index, pack, seg, q, d, closest, prune) -> 0, or -1 - row of the first
 *                         configuration with a non-finite value or one above HUGE_Q in
 *                         magnitude (nothing computed then)
 *   kernel(index, pack, seg, prune) -> PyCapsule: these distances (no closest points) for
 *                         other extensions (_kernel_api.h, hdrrt_polyline_kernel)
 *     index   int32:   header [n, n_paths, n_chunks, n_segments, LANES],
 *                      per path [first chunk, number of chunks],
 *                      per chunk [first segment, number of segments (1..LANES)]
 *     pack    float64: [M = max over segments of |a| + |D| (an upper bound)], then per chunk
 *                      CHUNK_STRIDE(n) values: its bounding box lo (n), hi (n); the segments
 *                      as columns of LANES (padded with the chunk's last segment): 2D (n x
 *                      LANES), 2a (n x LANES); then 2 a.D, |a|^2, |D|^2, 1/(2|D|^2) (0 for
 *                      a point) LANES each
 *     seg     float64 (n_segments, 2n): a and D of every segment (the closest points)
 *     q       float64 (m, n) configurations
 *     d       float64 (n_paths, m) out: d(q, P_i)
 *     closest float64 (m, n_paths, n) out, or None: the closest point a + tD of the
 *             minimising segment (the first one of equal squared distances)
 *     prune   int: skip the chunks whose bounding box is provably farther than the best
 *             segment so far (the result is the same bit for bit; see chunk_bound)
 *
 * The arithmetic is the numpy code's, operation by operation, with the dot products 2D.q,
 * 2a.q summed in index order with one fused multiply-add per term (numpy leaves their order
 * to the BLAS: OpenBLAS's gemm kernels on x86-64 with FMA do the same, its gemv, numpy's
 * path for one configuration, does not) and |q|^2 in numpy's pairwise order:
 *   P = 2D.q - 2a.D, t = min(max(P / (2|D|^2), 0), 1),
 *   sq = (|q|^2 - 2a.q) + |a|^2 - (P - t|D|^2) t, d = sqrt(max(min sq, 0)).
 * Everything else is compiled without floating-point contraction (-ffp-contract=off), so
 * the numbers do not depend on the CPU or the vector width.
 */
#define PY_SSIZE_T_CLEAN
#include <Python.h>
#include <math.h>
#include <stdlib.h>

#include "_kernel_api.h"
#include "_buffers.h"

#define LANES 8
#define HUGE_Q 1e100
#define CHUNK_STRIDE(n) (2 * (n) + 2 * (n) * LANES + 4 * LANES)
/* numpy's pairwise summation block (numpy/_core/src/umath/loops_utils.h.src) */
#define PW_BLOCKSIZE 128

/* numpy's np.maximum / np.minimum of doubles: the first argument on ties, NaN propagates */
static inline double np_max(double a, double b) { return (a >= b || a != a) ? a : b; }
static inline double np_min(double a, double b) { return (a <= b || a != a) ? a : b; }

/* sum of x[0..n-1]*x[0..n-1] in the order of numpy's pairwise sum of (q * q) over a row */
static double pairwise_square_sum(const double *x, Py_ssize_t n)
{
    if (n < 8) {
        double res = 0.0;
        for (Py_ssize_t i = 0; i < n; ++i)
            res += x[i] * x[i];
        return res;
    }
    if (n <= PW_BLOCKSIZE) {
        double r[8];
        Py_ssize_t i;
        for (int j = 0; j < 8; ++j)
            r[j] = x[j] * x[j];
        for (i = 8; i < n - (n % 8); i += 8)
            for (int j = 0; j < 8; ++j)
                r[j] += x[i + j] * x[i + j];
        double res = ((r[0] + r[1]) + (r[2] + r[3])) + ((r[4] + r[5]) + (r[6] + r[7]));
        for (; i < n; ++i)
            res += x[i] * x[i];
        return res;
    }
    Py_ssize_t n2 = n / 2;
    n2 -= n2 % 8;
    return pairwise_square_sum(x, n2) + pairwise_square_sum(x + n2, n - n2);
}

/* Squared distances of q to the LANES segments of one chunk, the numpy expression; returns
 * their minimum (the padding lanes repeat the chunk's last segment, so it is the minimum
 * over the chunk's segments) */
static double chunk_squared(const double *chunk, int n, const double *q, double qq,
                          double *sq, double *t_out)
{
    const double *d2 = chunk + 2 * n, *a2 = d2 + n * LANES, *ad2 = a2 + n * LANES;
    const double *aa = ad2 + LANES, *dd = aa + LANES, *inv2dd = dd + LANES;
    double p[LANES], qa[LANES];
    for (int l = 0; l < LANES; ++l) {
        p[l] = 0.0;
        qa[l] = 0.0;
    }
    /* 2D.q and 2a.q, lane by lane in index order, one fused multiply-add per term */
    for (int k = 0; k < n; ++k) {
        const double qk = q[k];
        for (int l = 0; l < LANES; ++l) {
            p[l] = fma(d2[k * LANES + l], qk, p[l]);
            qa[l] = fma(a2[k * LANES + l], qk, qa[l]);
        }
    }
    for (int l = 0; l < LANES; ++l) {
        double pl = p[l] - ad2[l];                       /* 2 (q - a).D */
        double t = np_min(np_max(pl * inv2dd[l], 0.0), 1.0);
        double s = qq - qa[l];                           /* |q|^2 - 2 q.a */
        s += aa[l];
        pl -= t * dd[l];                                 /* 2 (q - a).D - t |D|^2 */
        pl *= t;
        sq[l] = s - pl;
        t_out[l] = t;
    }
    double low = sq[0];
    for (int l = 1; l < LANES; ++l)
        low = sq[l] < low ? sq[l] : low;
    return low;
}

/* A lower bound of the squared distance that the numpy expression can give for q and any
 * segment of a chunk, from its bounding box:
 *   for any t in [0, 1] the expression equals |q - a - tD|^2 >= dist(q, box)^2 exactly, and
 *   its rounding error is below (n + 9) u (|q| + |a| + |D|)^2 (u = 2^-53; the constants
 *   2a.D, |a|^2, |D|^2 are rounded by as much again), so computed >= box^2 - slack with
 *   slack = 4 (n + 10) u (|q| + M)^2, and box^2 is computed with a relative error below
 *   (n + 2) u, covered by the factor (1 - 1e-13) for n below 10^3.
 * A chunk whose bound exceeds the best squared distance so far cannot hold the minimum,
 * nor tie with it. */
static double chunk_bound(const double *chunk, int n, const double *q)
{
    const double *lo = chunk, *hi = chunk + n;
    double b = 0.0;
    for (int k = 0; k < n; ++k) {
        double g = lo[k] - q[k];
        double h = q[k] - hi[k];
        g = g > h ? g : h;
        if (g > 0.0)
            b += g * g;
    }
    return b * (1.0 - 1e-13);
}

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <immintrin.h>
#define HAVE_AVX2_VARIANT 1

/* chunk_squared with AVX2 and FMA: the same operations lane by lane (max(0, x) and
 * min(1, x) as MAXPD/MINPD with the constant first are np.maximum(x, 0) and np.minimum(x, 1)
 * exactly, NaN and signed zeros included), so the same numbers */
__attribute__((target("avx2,fma")))
static double chunk_squared_avx2(const double *chunk, int n, const double *q, double qq,
                                 double *sq, double *t_out)
{
    enum { V = LANES / 4 };
    const double *d2 = chunk + 2 * n, *a2 = d2 + n * LANES, *ad2 = a2 + n * LANES;
    const double *aa = ad2 + LANES, *dd = aa + LANES, *inv2dd = dd + LANES;
    __m256d p[V], qa[V];
    for (int v = 0; v < V; ++v) {
        p[v] = _mm256_setzero_pd();
        qa[v] = _mm256_setzero_pd();
    }
    for (int k = 0; k < n; ++k) {
        const __m256d qk = _mm256_broadcast_sd(q + k);
        for (int v = 0; v < V; ++v) {
            p[v] = _mm256_fmadd_pd(_mm256_loadu_pd(d2 + k * LANES + 4 * v), qk, p[v]);
            qa[v] = _mm256_fmadd_pd(_mm256_loadu_pd(a2 + k * LANES + 4 * v), qk, qa[v]);
        }
    }
    const __m256d zero = _mm256_setzero_pd(), one = _mm256_set1_pd(1.0);
    const __m256d vqq = _mm256_set1_pd(qq);
    __m256d low = _mm256_set1_pd(INFINITY);
    for (int v = 0; v < V; ++v) {
        const int o = 4 * v;
        __m256d pl = _mm256_sub_pd(p[v], _mm256_loadu_pd(ad2 + o));
        __m256d t = _mm256_mul_pd(pl, _mm256_loadu_pd(inv2dd + o));
        t = _mm256_min_pd(one, _mm256_max_pd(zero, t));
        __m256d s = _mm256_sub_pd(vqq, qa[v]);
        s = _mm256_add_pd(s, _mm256_loadu_pd(aa + o));
        pl = _mm256_sub_pd(pl, _mm256_mul_pd(t, _mm256_loadu_pd(dd + o)));
        pl = _mm256_mul_pd(pl, t);
        const __m256d r = _mm256_sub_pd(s, pl);
        low = _mm256_min_pd(low, r);
        _mm256_storeu_pd(sq + o, r);
        _mm256_storeu_pd(t_out + o, t);
    }
    double part[4];
    _mm256_storeu_pd(part, low);
    const double a = part[0] < part[1] ? part[0] : part[1];
    const double b = part[2] < part[3] ? part[2] : part[3];
    return a < b ? a : b;
}

/* chunk_bound with AVX2 (the same bound up to the order of its sum, which the factor
 * 1 - 1e-13 covers either way) */
__attribute__((target("avx2,fma")))
static double chunk_bound_avx2(const double *chunk, int n, const double *q)
{
    const double *lo = chunk, *hi = chunk + n;
    __m256d acc = _mm256_setzero_pd();
    const __m256d zero = _mm256_setzero_pd();
    int k = 0;
    for (; k + 4 <= n; k += 4) {
        const __m256d qk = _mm256_loadu_pd(q + k);
        __m256d g = _mm256_max_pd(_mm256_sub_pd(_mm256_loadu_pd(lo + k), qk),
                                  _mm256_sub_pd(qk, _mm256_loadu_pd(hi + k)));
        g = _mm256_max_pd(g, zero);
        acc = _mm256_add_pd(acc, _mm256_mul_pd(g, g));
    }
    double part[4];
    _mm256_storeu_pd(part, acc);
    double b = (part[0] + part[1]) + (part[2] + part[3]);
    for (; k < n; ++k) {
        double g = lo[k] - q[k];
        double h = q[k] - hi[k];
        g = g > h ? g : h;
        if (g > 0.0)
            b += g * g;
    }
    return b * (1.0 - 1e-13);
}
#endif

/* whether the CPU runs the AVX2 and FMA variants (set once, when the module loads) */
static int use_avx2 = 0;

static inline double chunk_squared_any(const double *chunk, int n, const double *q,
                                       double qq, double *sq, double *t_out)
{
#ifdef HAVE_AVX2_VARIANT
    if (use_avx2)
        return chunk_squared_avx2(chunk, n, q, qq, sq, t_out);
#endif
    return chunk_squared(chunk, n, q, qq, sq, t_out);
}

static inline double chunk_bound_any(const double *chunk, int n, const double *q)
{
#ifdef HAVE_AVX2_VARIANT
    if (use_avx2)
        return chunk_bound_avx2(chunk, n, q);
#endif
    return chunk_bound(chunk, n, q);
}

/* Every configuration's distance to each path (and closest point), into d and closest;
 * work holds n_chunks + 2 m doubles. Path by path, so that a path's chunks stay in the
 * first-level cache over the whole batch. */
static void compute_batch(const int *ix, const double *pack, const double *seg,
                          const double *q, Py_ssize_t m, double *d, double *closest,
                          int prune, double *work)
{
    const int n = ix[0], n_paths = ix[1];
    const int *paths = ix + 5, *chunks = paths + 2 * n_paths;
    const double M = pack[0], u = ldexp(1.0, -53);
    const double *chunk0 = pack + 1;
    const Py_ssize_t stride = CHUNK_STRIDE(n);
    double *bound = work, *qq_all = work + ix[2], *slack_all = qq_all + m;
    for (Py_ssize_t i = 0; i < m; ++i) {
        const double qq = pairwise_square_sum(q + i * n, n);
        const double qn = sqrt(qq) * (1.0 + (n + 2) * u);
        qq_all[i] = qq;
        slack_all[i] = 4.0 * (n + 10) * u * (qn + M) * (qn + M);
    }
    for (int p = 0; p < n_paths; ++p) {
        const int c0 = paths[2 * p], c1 = c0 + paths[2 * p + 1];
        for (Py_ssize_t i = 0; i < m; ++i) {
            const double *qi = q + i * n;
            const double qq = qq_all[i], slack = slack_all[i];
            int first = c0;
            if (prune) {
                /* the chunk nearest by its box first: a small best early */
                for (int c = c0; c < c1; ++c) {
                    bound[c] = chunk_bound_any(chunk0 + c * stride, n, qi);
                    if (bound[c] < bound[first])
                        first = c;
                }
            }
            double best = INFINITY, best_t = 0.0;
            int best_j = -1;
            for (int k = 0; k <= c1 - c0; ++k) {
                /* first, then every other chunk in order */
                int c = k == 0 ? first : c0 + k - 1;
                if (k > 0 && (c == first || (prune && bound[c] - slack > best)))
                    continue;
                double sq[LANES], t[LANES];
                /* no segment of the chunk below or equal to the best: nothing to scan */
                if (!(chunk_squared_any(chunk0 + c * stride, n, qi, qq, sq, t) <= best))
                    continue;
                const int s0 = chunks[2 * c], count = chunks[2 * c + 1];
                for (int l = 0; l < count; ++l) {
                    /* np.argmin: the first of equal values */
                    if (sq[l] < best || (sq[l] == best && s0 + l < best_j)) {
                        best = sq[l];
                        best_t = t[l];
                        best_j = s0 + l;
                    }
                }
            }
            d[p * m + i] = sqrt(np_max(best, 0.0));
            if (closest != NULL) {
                const double *a = seg + (Py_ssize_t)best_j * 2 * n, *dv = a + n;
                double *out = closest + (i * n_paths + p) * n;
                for (int k = 0; k < n; ++k)
                    out[k] = a[k] + best_t * dv[k];
            }
        }
    }
}

/* The distances of q (m, n) with a checked layout: 0, or -1 - the first row with a value
 * that is not finite or above HUGE_Q in magnitude (nothing computed then), or
 * HDRRT_NO_MEMORY */
static Py_ssize_t distances_core(const int *ix, const double *pack, const double *seg,
                                 const double *q, Py_ssize_t m, double *d, double *closest,
                                 int prune)
{
    const int n = ix[0], n_chunks = ix[2];
    for (Py_ssize_t i = 0; i < m * n; ++i)
        if (!(fabs(q[i]) <= HUGE_Q))
            return -1 - i / n;
    double *work = PyMem_Malloc(sizeof(double) * ((size_t)n_chunks + 2 * (size_t)m));
    if (work == NULL)
        return HDRRT_NO_MEMORY;
    PyThreadState *ts = m >= 32 ? PyEval_SaveThread() : NULL;
    compute_batch(ix, pack, seg, q, m, d, closest, prune, work);
    if (ts != NULL)
        PyEval_RestoreThread(ts);
    PyMem_Free(work);
    return 0;
}

/* index consistent with itself and with the sizes of pack and seg */
static int check_layout(const int *ix, Py_ssize_t ix_len, Py_ssize_t pack_len,
                        Py_ssize_t seg_len)
{
    if (ix_len < 5 * (Py_ssize_t)sizeof(int))
        goto bad;
    int n = ix[0], np_ = ix[1], nc = ix[2], ns = ix[3];
    if (n < 1 || n > 1000 || np_ < 1 || nc < np_ || ns < nc || ix[4] != LANES
        || ix_len != (Py_ssize_t)sizeof(int) * (5 + 2 * (Py_ssize_t)np_ + 2 * (Py_ssize_t)nc)
        || pack_len != (Py_ssize_t)sizeof(double) * (1 + (Py_ssize_t)nc * CHUNK_STRIDE(n))
        || seg_len != (Py_ssize_t)sizeof(double) * 2 * (Py_ssize_t)n * ns)
        goto bad;
    const int *paths = ix + 5, *chunks = paths + 2 * np_;
    int next_chunk = 0, next_seg = 0;
    for (int p = 0; p < np_; ++p) {
        if (paths[2 * p] != next_chunk || paths[2 * p + 1] < 1)
            goto bad;
        next_chunk += paths[2 * p + 1];
    }
    if (next_chunk != nc)
        goto bad;
    for (int c = 0; c < nc; ++c) {
        if (chunks[2 * c] != next_seg || chunks[2 * c + 1] < 1 || chunks[2 * c + 1] > LANES)
            goto bad;
        next_seg += chunks[2 * c + 1];
    }
    if (next_seg != ns)
        goto bad;
    return 0;
bad:
    PyErr_SetString(PyExc_ValueError, "index, pack, seg: not a polyline layout of this kernel");
    return -1;
}

#define N_ARGS 7

static PyObject *py_distances(PyObject *self, PyObject *const *args, Py_ssize_t nargs)
{
    (void)self;
    static const char *names[N_ARGS] = {"index", "pack", "seg", "q", "d", "closest", "prune"};
    static const char fmts[N_ARGS - 1] = {'i', 'd', 'd', 'd', 'd', 'd'};
    static const int writable[N_ARGS - 1] = {0, 0, 0, 0, 1, 1};
    Py_buffer b[N_ARGS - 1];
    int got = 0, with_closest;
    if (nargs != N_ARGS) {
        PyErr_SetString(PyExc_TypeError,
                        "distances(index, pack, seg, q, d, closest, prune) takes 7 arguments");
        return NULL;
    }
    int prune = PyObject_IsTrue(args[6]);
    if (prune < 0)
        return NULL;
    with_closest = args[5] != Py_None;
    for (; got < N_ARGS - 1; ++got) {
        if (got == 5 && !with_closest)
            break;
        if (get_buffer(args[got], &b[got], writable[got], fmts[got], names[got]) < 0)
            goto fail;
    }
    const int *ix = b[0].buf;
    if (check_layout(ix, b[0].len, b[1].len, b[2].len) < 0)
        goto fail;
    const int n = ix[0], n_paths = ix[1];
    Py_ssize_t m = b[3].len / (Py_ssize_t)(sizeof(double) * n);
    if (b[3].len != m * n * (Py_ssize_t)sizeof(double)
        || b[4].len != m * n_paths * (Py_ssize_t)sizeof(double)
        || (with_closest && b[5].len != m * n_paths * n * (Py_ssize_t)sizeof(double))) {
        PyErr_SetString(PyExc_ValueError,
                        "q, d, closest: shapes (m, n), (n_paths, m), (m, n_paths, n) expected");
        goto fail;
    }
    const double *pack = b[1].buf, *seg = b[2].buf, *q = b[3].buf;
    double *d = b[4].buf, *closest = with_closest ? b[5].buf : NULL;
    Py_ssize_t result = distances_core(ix, pack, seg, q, m, d, closest, prune);
    if (result == HDRRT_NO_MEMORY) {
        PyErr_NoMemory();
        goto fail;
    }
    release_buffers(b, got);
    return PyLong_FromSsize_t(result);
fail:
    release_buffers(b, got);
    return NULL;
}

/* kernel(index, pack, seg, prune) -> a PyCapsule HDRRT_POLYLINE_KERNEL (_kernel_api.h):
 * the distances of this layout (checked once here), without the closest points, for
 * another extension; the capsule keeps the three arrays alive */
typedef struct {
    hdrrt_polyline_kernel api;
    Py_buffer b[3];
    int prune;
} polyline_capsule_t;

static Py_ssize_t capsule_distances(const void *self, const double *q, Py_ssize_t m,
                                    double *d)
{
    const polyline_capsule_t *k = self;
    return distances_core(k->b[0].buf, k->b[1].buf, k->b[2].buf, q, m, d, NULL, k->prune);
}

static void capsule_free(PyObject *capsule)
{
    polyline_capsule_t *k = PyCapsule_GetPointer(capsule, HDRRT_POLYLINE_KERNEL);
    if (k == NULL)
        return;
    release_buffers(k->b, 3);
    PyMem_Free(k);
}

static PyObject *py_kernel(PyObject *self, PyObject *const *args, Py_ssize_t nargs)
{
    (void)self;
    static const char *names[3] = {"index", "pack", "seg"};
    static const char fmts[3] = {'i', 'd', 'd'};
    if (nargs != 4) {
        PyErr_SetString(PyExc_TypeError, "kernel(index, pack, seg, prune) takes 4 arguments");
        return NULL;
    }
    int prune = PyObject_IsTrue(args[3]);
    if (prune < 0)
        return NULL;
    polyline_capsule_t *k = PyMem_Calloc(1, sizeof(polyline_capsule_t));
    if (k == NULL)
        return PyErr_NoMemory();
    int got = 0;
    for (; got < 3; ++got)
        if (get_buffer(args[got], &k->b[got], 0, fmts[got], names[got]) < 0)
            goto fail;
    const int *ix = k->b[0].buf;
    if (check_layout(ix, k->b[0].len, k->b[1].len, k->b[2].len) < 0)
        goto fail;
    k->api.distances = capsule_distances;
    k->api.self = k;
    k->api.n = ix[0];
    k->api.n_paths = ix[1];
    k->prune = prune;
    PyObject *capsule = PyCapsule_New(k, HDRRT_POLYLINE_KERNEL, capsule_free);
    if (capsule != NULL)
        return capsule;
fail:
    release_buffers(k->b, got);
    PyMem_Free(k);
    return NULL;
}

/* use_simd(flag) -> bool: use the AVX2 and FMA variants if flag and the CPU has them (the
 * default when the module loads); returns whether they are used now. Both give the same
 * numbers: the switch is there to check that. */
static int cpu_has_avx2 = 0;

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
     "use_simd(flag): use the AVX2 and FMA variants when flag and the CPU has them; returns "
     "whether they are used"},
    {"distances", (PyCFunction)(void (*)(void))py_distances, METH_FASTCALL,
     "distances(index, pack, seg, q, d, closest, prune): every configuration's distance to "
     "each polyline, and optionally the closest points"},
    {"kernel", (PyCFunction)(void (*)(void))py_kernel, METH_FASTCALL,
     "kernel(index, pack, seg, prune): the distances of this layout as a capsule for other "
     "extensions"},
    {NULL, NULL, 0, NULL}
};

static struct PyModuleDef module = {
    PyModuleDef_HEAD_INIT, "_polyline", "Point-to-polyline distances of the potential field.",
    -1, methods, NULL, NULL, NULL, NULL
};

PyMODINIT_FUNC PyInit__polyline(void)
{
    const char *simd = "none";
#ifdef HAVE_AVX2_VARIANT
    __builtin_cpu_init();
    if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma")) {
        use_avx2 = cpu_has_avx2 = 1;
        simd = "avx2+fma";
    }
#endif
    PyObject *mod = PyModule_Create(&module);
    if (mod != NULL && PyModule_AddStringConstant(mod, "SIMD", simd) < 0) {
        Py_DECREF(mod);
        return NULL;
    }
    return mod;
}
