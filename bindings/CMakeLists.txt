# C API and Python module come with the bindings issue work; nothing yet.
