# Static types for the compiled build of rows.py: the agents' reads of the weight rows as loops.
cimport cython

@cython.locals(n=Py_ssize_t, a=Py_ssize_t, t=Py_ssize_t, total=double, out=list)
cpdef list column_sums(double[:] wf, Py_ssize_t[:] x, Py_ssize_t n_actions)

@cython.locals(t=Py_ssize_t)
cpdef list flat_indices(Py_ssize_t[:] x, Py_ssize_t n_actions, Py_ssize_t action)

@cython.locals(total=double, f=Py_ssize_t)
cpdef double sum_at(double[:] wf, list flats) except? -1.0
