"""A self-healing numba kernel cache.

The kernels are compiled with ``cache=True``: numba keeps them under ``src/replicate/__pycache__``
(or ``NUMBA_CACHE_DIR``) as an index (``.nbi``) and data (``.nbc``) per function.  A damaged file
(a disk that filled up, a copy cut short) makes every later call fail inside numba's cache loader
with a raw pickle error ("Ran out of input", "invalid load key", "unregistered extension code")
until the files are deleted by hand.  :func:`call` detects that failure (it is raised from numba's
``caching`` module), empties the cache index of every kernel of the modules given (numba's own
``Cache.flush``), says so in one line, and calls again: the kernels are then compiled afresh and
the cache rewritten.  Any other error is raised unchanged.
"""
from __future__ import annotations

import os
import sys

_CACHING = os.path.join("numba", "core", "caching.py")


def from_cache(err: BaseException) -> bool:
    """Whether ``err`` was raised while numba read its on-disk cache."""
    tb = err.__traceback__
    while tb is not None:
        if tb.tb_frame.f_code.co_filename.endswith(_CACHING):
            return True
        tb = tb.tb_next
    return False


def flush(modules=None) -> int:
    """Empty the cache index of every cached kernel of ``modules`` (default: every loaded module of
    this package); returns how many."""
    from numba.core.dispatcher import Dispatcher

    if modules is None:
        modules = [
            m
            for n, m in list(sys.modules.items())
            if (n == "replicate" or n.startswith("replicate.")) and m is not None
        ]
    n = 0
    for mod in modules:
        for v in list(vars(mod).values()):
            if isinstance(v, Dispatcher) and getattr(v, "_cache", None) is not None and hasattr(v._cache, "flush"):
                v._cache.flush()
                n += 1
    return n


def call(fn, *args, log=print, modules=None, **kwargs):
    """``fn(*args, **kwargs)``; if numba's cache cannot be read, flush it (:func:`flush`), warn in one
    line and call once more."""
    try:
        return fn(*args, **kwargs)
    except Exception as err:  # noqa: BLE001 -- only a cache failure is handled; anything else is re-raised
        if not from_cache(err):
            raise
        n = flush(modules)
        log(
            f"warning: numba's kernel cache could not be read ({type(err).__name__}: {err}); "
            f"emptied the cache index of {n} kernels, compiling them again"
        )
        return fn(*args, **kwargs)
