"""The PyBullet world. The only package that imports pybullet or reads ground truth.

PyBullet prints its build time when first imported; it is imported here once with the process's
standard output and error silenced at the file-descriptor level, so that tables, JSON and the
one-line error messages stay clean.
"""
import ctypes as _ctypes
import os as _os
import sys as _sys


def _import_pybullet_quietly() -> None:
    _sys.stdout.flush()
    _sys.stderr.flush()
    saved = {fd: _os.dup(fd) for fd in (1, 2)}
    devnull = _os.open(_os.devnull, _os.O_WRONLY)
    try:
        for fd in saved:
            _os.dup2(devnull, fd)
        import pybullet  # noqa: F401

        _ctypes.CDLL(None).fflush(None)  # the message may sit in C's stdio buffer
    finally:
        for fd, copy in saved.items():
            _os.dup2(copy, fd)
            _os.close(copy)
        _os.close(devnull)


_import_pybullet_quietly()
