"""Helpers shared by the Python binding tests (imported from the scripts' folder)."""
import json
import subprocess


def cli_json(cli, *args):
    """The loci CLI's --json output of `args`, parsed."""
    out = subprocess.run([cli, *args, "--json"], check=True, capture_output=True, text=True).stdout
    return json.loads(out)


def expect_raises(exc, fn, needle):
    """fn() raises exc with `needle` in its message."""
    try:
        fn()
    except exc as e:
        assert needle in str(e), (needle, str(e))
    else:
        raise AssertionError(f"expected {exc.__name__} containing {needle!r}")
