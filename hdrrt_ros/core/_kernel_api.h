/* Compiled kernels handed from one extension to another in a PyCapsule.
 *
 * The primitive scene (hdrrt_ros/robot/_primitives.c, kernel()) and the point-polyline
 * distances (hdrrt_ros/core/_polyline.c, kernel()) export their batch functions with the
 * model arrays they read, so that the motion evaluation (hdrrt_ros/core/_motion.c) calls
 * them without going through Python and without hdrrt_ros.core knowing hdrrt_ros.robot:
 * it only sees these two structures. A capsule keeps the arrays it points into alive
 * (it holds buffer views of them) until it is destroyed.
 */
#ifndef HDRRT_KERNEL_API_H
#define HDRRT_KERNEL_API_H

#include <Python.h>

/* returned by a kernel when it cannot allocate its scratch memory */
#define HDRRT_NO_MEMORY PY_SSIZE_T_MIN

#define HDRRT_SCENE_KERNEL "hdrrt_ros.scene_kernel"
#define HDRRT_POLYLINE_KERNEL "hdrrt_ros.polyline_kernel"

/* A scene's batched distances: for q (m, n_q), in the kernel's joint order,
 *   est (m, n_groups): each group's best estimate [m], low (m, n_groups): a lower bound
 *   (both clamped at 0), low_min (m): the minimum of the lower bounds, valid (m): free.
 * Returns the number of rows whose lower bound says contact while the estimate says free
 * (the exact model decides those: the caller must not use such rows as they are), or
 * -1 - the first row with a non-finite value (nothing computed), or HDRRT_NO_MEMORY. */
typedef struct {
    Py_ssize_t (*query)(const void *self, const double *q, Py_ssize_t m, double *est,
                        double *low, double *low_min, char *valid);
    const void *self;
    int n_q, n_groups;
} hdrrt_scene_kernel;

/* Distances of configurations q (m, n) to each of n_paths polylines, d (n_paths, m).
 * Returns 0, or -1 - the first row the kernel declines (not finite, or above its range:
 * nothing computed), or HDRRT_NO_MEMORY. */
typedef struct {
    Py_ssize_t (*distances)(const void *self, const double *q, Py_ssize_t m, double *d);
    const void *self;
    int n, n_paths;
} hdrrt_polyline_kernel;

#endif
