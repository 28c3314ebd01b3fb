"""Helpers shared by the Python binding tests (imported from the scripts' folder)."""
import json
import os
import subprocess


def cli_env():
    """The environment for the loci CLI. A sanitized build's Python tests run with the
    ASan runtime preloaded and leak detection off, for the interpreter's sake
    (tests/CMakeLists.txt); the CLI links its own runtime and refuses a second one, so
    the preload stays with the interpreter, and the CLI's leaks are reported again."""
    env = dict(os.environ)
    if env.pop("LD_PRELOAD", None) is not None and "ASAN_OPTIONS" in env:
        env["ASAN_OPTIONS"] += ":detect_leaks=1"  # the last setting of a flag wins
    return env


def cli_json(cli, *args):
    """The loci CLI's --json output of `args`, parsed."""
    out = subprocess.run([cli, *args, "--json"], check=True, capture_output=True, text=True, env=cli_env()).stdout
    return json.loads(out)


def expect_raises(exc, fn, needle):
    """fn() raises exc with `needle` in its message."""
    try:
        fn()
    except exc as e:
        assert needle in str(e), (needle, str(e))
    else:
        raise AssertionError(f"expected {exc.__name__} containing {needle!r}")
