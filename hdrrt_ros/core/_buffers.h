/* Buffer views of the arrays the extensions read and write (hdrrt_ros/core/_polyline.c,
 * hdrrt_ros/robot/_primitives.c): the argument check they share, and the release of a
 * capsule's or a call's views. */
#ifndef HDRRT_BUFFERS_H
#define HDRRT_BUFFERS_H

#include <Python.h>

/* A C-contiguous view of obj with the one-character format fmt ('d' float64, 'i' int32,
 * '?' or 'B' bool/bytes; a byte-order prefix '=', '<', '@' is accepted), writable if
 * asked; -1 with a TypeError naming the argument otherwise (no view is held then) */
static inline int get_buffer(PyObject *obj, Py_buffer *view, int writable, char fmt,
                             const char *name)
{
    if (PyObject_GetBuffer(obj, view, PyBUF_C_CONTIGUOUS | PyBUF_FORMAT
                           | (writable ? PyBUF_WRITABLE : 0)) < 0)
        return -1;
    const char *f = view->format;
    if (f[0] == '=' || f[0] == '<' || f[0] == '@') ++f;
    if (f[0] != fmt || f[1] != '\0') {
        PyErr_Format(PyExc_TypeError, "%s: expected a C-contiguous %s array, got format '%s'",
                     name, fmt == 'd' ? "float64" : (fmt == 'i' ? "int32" : "bool"),
                     view->format);
        PyBuffer_Release(view);
        return -1;
    }
    return 0;
}

/* release the first n views of b */
static inline void release_buffers(Py_buffer *b, int n)
{
    for (int j = 0; j < n; ++j)
        PyBuffer_Release(&b[j]);
}

#endif
