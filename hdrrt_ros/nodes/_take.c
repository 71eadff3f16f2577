/*
 * Service requests taken with their sizes counted before any Python object exists.
 *
 * rclpy's take converts every request into Python objects while it holds the GIL:
 * for a request of 80 000 joint names that is 10-20 ms of one str per name, and a
 * service takes its requests one at a time, so every request behind it waits. This
 * module does the same take through rcl (the middleware's CDR into the request's C
 * struct, the GIL released), then walks the C struct with the type's introspection
 * and counts every sequence. Only a request whose sequences are all within a limit
 * is converted into its Python message; a larger one is answered from its counts
 * (the node refuses it by its sizes), and its C struct is freed with the GIL released.
 *
 * Functions (see hdrrt_ros/nodes/fast_take.py, their Python side):
 *   take_request(service_ptr, request_type, limit)
 *       -> None when no request was waiting, else
 *          (request or None, sizes, request_id, source_ns, received_ns)
 *       sizes: {field path: ("sequence", longest, total, longest string)} for every
 *       sequence (path "a.b", or "a.b[].c" inside a sequence of messages; lengths in
 *       elements, the longest string in bytes) and {path: ("string", longest, total,
 *       longest)} for every string outside a sequence (lengths in bytes).
 *   send_response(service_ptr, response_type, response, request_id) -> None
 *
 * service_ptr is rclpy's Service.pointer (an rcl_service_t *), used within
 * `with service.handle:`; the types are the generated Python message classes, whose
 * metaclass holds the C functions rclpy itself uses (_CREATE_ROS_MESSAGE, ...).
 */
#define PY_SSIZE_T_CLEAN
#include <Python.h>

#include <stdbool.h>
#include <stdio.h>
#include <string.h>

#include <rcl/error_handling.h>
#include <rcl/service.h>
#include <rosidl_runtime_c/message_type_support_struct.h>
#include <rosidl_runtime_c/string.h>
#include <rosidl_typesupport_introspection_c/field_types.h>
#include <rosidl_typesupport_introspection_c/identifier.h>
#include <rosidl_typesupport_introspection_c/message_introspection.h>

typedef void *(*create_fn)(void);
typedef void (*destroy_fn)(void *);
typedef PyObject *(*to_py_fn)(void *);
typedef bool (*from_py_fn)(PyObject *, void *);
typedef rosidl_typesupport_introspection_c__MessageMembers Members;
typedef rosidl_typesupport_introspection_c__MessageMember Member;

#define MAX_ENTRIES 128
#define MAX_PATH 192
#define MAX_DEPTH 16

typedef struct {
  const Member *member;    /* the field: its member and the path to it (prefix) */
  size_t prefix_len;
  bool sequence;           /* a sequence (array) field; else a string */
  char path[MAX_PATH];
  size_t longest, total, longest_string;
} Entry;

typedef struct {
  Entry entries[MAX_ENTRIES];
  int n;
  bool overflow;           /* more fields than entries: counted, not all reported */
  bool over;               /* a sequence longer than the limit */
  size_t limit;
} Walk;

static Entry *entry(Walk *w, const Member *m, const char *prefix, bool sequence) {
  size_t prefix_len = strlen(prefix);
  for (int i = 0; i < w->n; ++i) {
    const Entry *e = &w->entries[i];
    if (e->member == m && e->prefix_len == prefix_len && memcmp(e->path, prefix, prefix_len) == 0) {
      return &w->entries[i];
    }
  }
  if (w->n == MAX_ENTRIES) {
    w->overflow = true;
    return NULL;
  }
  Entry *e = &w->entries[w->n++];
  e->member = m;
  e->prefix_len = prefix_len;
  e->sequence = sequence;
  snprintf(e->path, MAX_PATH, "%s%s", prefix, m->name_);
  e->longest = e->total = e->longest_string = 0;
  return e;
}

static size_t string_size(const void *s) {
  return ((const rosidl_runtime_c__String *)s)->size;
}

/* Count the sequences and strings of one message (no Python, no allocation). */
static void walk(Walk *w, const Members *mm, const char *msg, const char *prefix, int depth) {
  if (depth > MAX_DEPTH) {
    w->overflow = true;
    return;
  }
  for (uint32_t k = 0; k < mm->member_count_; ++k) {
    const Member *m = &mm->members_[k];
    const char *field = msg + m->offset_;
    if (m->is_array_) {
      size_t n = m->size_function ? m->size_function(field) : m->array_size_;
      if (n > w->limit) {
        w->over = true;
      }
      Entry *e = entry(w, m, prefix, true);
      if (e != NULL) {
        if (n > e->longest) {
          e->longest = n;
        }
        e->total += n;
      }
      if (m->type_id_ == rosidl_typesupport_introspection_c__ROS_TYPE_STRING && e != NULL &&
          m->get_const_function != NULL) {
        for (size_t i = 0; i < n; ++i) {
          size_t len = string_size(m->get_const_function(field, i));
          if (len > e->longest_string) {
            e->longest_string = len;
          }
        }
      } else if (m->type_id_ == rosidl_typesupport_introspection_c__ROS_TYPE_MESSAGE &&
                 m->get_const_function != NULL) {
        char sub[MAX_PATH];
        snprintf(sub, MAX_PATH, "%s%s[].", prefix, m->name_);
        const Members *inner = (const Members *)m->members_->data;
        for (size_t i = 0; i < n; ++i) {
          walk(w, inner, (const char *)m->get_const_function(field, i), sub, depth + 1);
        }
      }
    } else if (m->type_id_ == rosidl_typesupport_introspection_c__ROS_TYPE_MESSAGE) {
      char sub[MAX_PATH];
      snprintf(sub, MAX_PATH, "%s%s.", prefix, m->name_);
      walk(w, (const Members *)m->members_->data, field, sub, depth + 1);
    } else if (m->type_id_ == rosidl_typesupport_introspection_c__ROS_TYPE_STRING) {
      Entry *e = entry(w, m, prefix, false);
      if (e != NULL) {
        size_t len = string_size(field);
        if (len > e->longest) {
          e->longest = e->longest_string = len;
        }
        e->total += len;
      }
    }
  }
}

/* The C function a message class's metaclass holds under `name`. */
static void *capsule(PyObject *type, const char *name) {
  PyObject *metaclass = PyObject_GetAttrString(type, "__class__");
  if (metaclass == NULL) {
    return NULL;
  }
  PyObject *c = PyObject_GetAttrString(metaclass, name);
  Py_DECREF(metaclass);
  if (c == NULL) {
    PyErr_Format(PyExc_TypeError, "%R has no %s: not a generated ROS message type "
                 "(import its type support first)", type, name);
    return NULL;
  }
  void *p = PyCapsule_GetPointer(c, PyCapsule_GetName(c));
  Py_DECREF(c);
  return p;
}

static bool import_type_support(PyObject *type) {
  PyObject *r = PyObject_CallMethod(type, "__import_type_support__", NULL);
  if (r == NULL) {
    return false;
  }
  Py_DECREF(r);
  return true;
}

static PyObject *rcl_failure(const char *what, rcl_ret_t ret) {
  PyErr_Format(PyExc_RuntimeError, "%s failed (rcl %d): %s", what, (int)ret,
               rcl_get_error_string().str);
  rcl_reset_error();
  return NULL;
}

static PyObject *sizes_dict(const Walk *w) {
  PyObject *d = PyDict_New();
  if (d == NULL) {
    return NULL;
  }
  for (int i = 0; i < w->n; ++i) {
    const Entry *e = &w->entries[i];
    PyObject *v = Py_BuildValue("(snnn)", e->sequence ? "sequence" : "string",
                                (Py_ssize_t)e->longest, (Py_ssize_t)e->total,
                                (Py_ssize_t)e->longest_string);
    if (v == NULL || PyDict_SetItemString(d, e->path, v) < 0) {
      Py_XDECREF(v);
      Py_DECREF(d);
      return NULL;
    }
    Py_DECREF(v);
  }
  return d;
}

static PyObject *take_request(PyObject *self, PyObject *args) {
  (void)self;
  unsigned long long service_ptr;
  PyObject *type;
  Py_ssize_t limit;
  if (!PyArg_ParseTuple(args, "KOn", &service_ptr, &type, &limit)) {
    return NULL;
  }
  if (limit < 0) {
    PyErr_SetString(PyExc_ValueError, "limit must be >= 0");
    return NULL;
  }
  const rcl_service_t *service = (const rcl_service_t *)(uintptr_t)service_ptr;
  if (!import_type_support(type)) {
    return NULL;
  }
  create_fn create = (create_fn)capsule(type, "_CREATE_ROS_MESSAGE");
  destroy_fn destroy = (destroy_fn)capsule(type, "_DESTROY_ROS_MESSAGE");
  to_py_fn to_py = (to_py_fn)capsule(type, "_CONVERT_TO_PY");
  const rosidl_message_type_support_t *ts = capsule(type, "_TYPE_SUPPORT");
  if (!create || !destroy || !to_py || !ts) {
    return NULL;
  }
  const rosidl_message_type_support_t *intro =
      get_message_typesupport_handle(ts, rosidl_typesupport_introspection_c__identifier);
  if (intro == NULL) {
    rcutils_reset_error();
    PyErr_Format(PyExc_RuntimeError, "%R: no introspection type support "
                 "(rosidl_typesupport_introspection_c) to count its fields", type);
    return NULL;
  }
  void *msg = create();
  if (msg == NULL) {
    return PyErr_NoMemory();
  }
  rmw_service_info_t info;
  memset(&info, 0, sizeof(info));
  Walk local;
  rcl_ret_t ret;
  Py_BEGIN_ALLOW_THREADS
  ret = rcl_take_request_with_info(service, &info, msg);
  if (ret == RCL_RET_OK) {
    local.n = 0;
    local.overflow = local.over = false;
    local.limit = (size_t)limit;
    walk(&local, (const Members *)intro->data, (const char *)msg, "", 0);
  }
  Py_END_ALLOW_THREADS
  if (ret == RCL_RET_SERVICE_TAKE_FAILED) {
    destroy(msg);
    Py_RETURN_NONE;
  }
  if (ret != RCL_RET_OK) {
    destroy(msg);
    return rcl_failure("rcl_take_request_with_info", ret);
  }
  PyObject *request;
  if (local.over) {
    Py_BEGIN_ALLOW_THREADS
    destroy(msg);
    Py_END_ALLOW_THREADS
    request = Py_None;
    Py_INCREF(request);
  } else {
    request = to_py(msg);
    destroy(msg);
    if (request == NULL) {
      return NULL;
    }
  }
  PyObject *sizes = sizes_dict(&local);
  if (sizes == NULL) {
    Py_DECREF(request);
    return NULL;
  }
  if (local.overflow && PyDict_SetItemString(sizes, "", Py_None) < 0) {
    Py_DECREF(request);
    Py_DECREF(sizes);
    return NULL;
  }
  PyObject *rid = PyBytes_FromStringAndSize((const char *)&info.request_id,
                                            sizeof(info.request_id));
  if (rid == NULL) {
    Py_DECREF(request);
    Py_DECREF(sizes);
    return NULL;
  }
  return Py_BuildValue("(NNNLL)", request, sizes, rid, (long long)info.source_timestamp,
                       (long long)info.received_timestamp);
}

static PyObject *send_response(PyObject *self, PyObject *args) {
  (void)self;
  unsigned long long service_ptr;
  PyObject *type, *response;
  const char *rid;
  Py_ssize_t rid_len;
  if (!PyArg_ParseTuple(args, "KOOy#", &service_ptr, &type, &response, &rid, &rid_len)) {
    return NULL;
  }
  if ((size_t)rid_len != sizeof(rmw_request_id_t)) {
    PyErr_Format(PyExc_ValueError, "request_id has %zd bytes; expected %zu (from take_request)",
                 rid_len, sizeof(rmw_request_id_t));
    return NULL;
  }
  if (!import_type_support(type)) {
    return NULL;
  }
  create_fn create = (create_fn)capsule(type, "_CREATE_ROS_MESSAGE");
  destroy_fn destroy = (destroy_fn)capsule(type, "_DESTROY_ROS_MESSAGE");
  from_py_fn from_py = (from_py_fn)capsule(type, "_CONVERT_FROM_PY");
  if (!create || !destroy || !from_py) {
    return NULL;
  }
  void *msg = create();
  if (msg == NULL) {
    return PyErr_NoMemory();
  }
  if (!from_py(response, msg)) {
    destroy(msg);
    return NULL;
  }
  rmw_request_id_t request_id;
  memcpy(&request_id, rid, sizeof(request_id));
  rcl_ret_t ret;
  Py_BEGIN_ALLOW_THREADS
  ret = rcl_send_response((const rcl_service_t *)(uintptr_t)service_ptr, &request_id, msg);
  Py_END_ALLOW_THREADS
  destroy(msg);
  if (ret != RCL_RET_OK) {
    return rcl_failure("rcl_send_response", ret);
  }
  Py_RETURN_NONE;
}

static PyMethodDef methods[] = {
  {"take_request", take_request, METH_VARARGS,
   "take_request(service_ptr, request_type, limit): take one request; convert it only "
   "when no sequence is longer than limit. None, or (request or None, sizes, request_id, "
   "source_ns, received_ns)."},
  {"send_response", send_response, METH_VARARGS,
   "send_response(service_ptr, response_type, response, request_id): answer a request "
   "taken by take_request."},
  {NULL, NULL, 0, NULL},
};

static struct PyModuleDef module = {PyModuleDef_HEAD_INIT, "_take", NULL, -1, methods,
                                    NULL, NULL, NULL, NULL};

PyMODINIT_FUNC PyInit__take(void) { return PyModule_Create(&module); }
