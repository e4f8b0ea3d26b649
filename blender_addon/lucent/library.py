"""Lazy loading of liblucent for the addon, remembering why it failed.

The library is loaded on first use (a render, the viewport, the import
operator or the Render Properties panel), never at registration, so a
missing or mismatched library never stops the addon from enabling: the panel
and the console say what is wrong and a render fails with that message.
"""

from . import capi

_lib = None
_error = None


def get():
    """The loaded capi.Library; raises capi.LucentLoadError (message kept)."""
    global _lib, _error
    if _lib is not None:
        return _lib
    try:
        _lib = capi.load()
        _error = None
        print("Lucent: loaded %s (version %s)" % (_lib.path, capi.version_string(_lib.version)))
    except capi.LucentLoadError as e:
        if _error != str(e):
            print("Lucent: ERROR: %s" % e)
        _error = str(e)
        raise
    return _lib


def status():
    """(ok, message) for the UI: tries to load once, never raises."""
    try:
        lib = get()
    except capi.LucentLoadError as e:
        return False, str(e)
    return True, "liblucent %s (%s)" % (capi.version_string(lib.version), lib.path)


def reset():
    """Forget the loaded library (tests switch LUCENT_LIBRARY between renders)."""
    global _lib, _error
    _lib = None
    _error = None
