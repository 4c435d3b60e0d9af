#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Markdown pages: filled from the templates in scripts/templates/ (jinja2,
Debian's python3-jinja2, scripts/setup-deps.sh), and written whole
(write_atomic: a temporary, fsync, rename).

A template holds the fixed prose and the layout; every figure, and every
word that depends on one (met / not met, more / fewer, N times), comes in
from the script's code as a value.  An undefined name is an error, never an
empty string.
"""
import os
import tempfile

import jinja2

TEMPLATES = os.path.join(os.path.dirname(os.path.abspath(__file__)), "templates")


def environment():
    return jinja2.Environment(loader=jinja2.FileSystemLoader(TEMPLATES),
                              undefined=jinja2.StrictUndefined, keep_trailing_newline=True,
                              trim_blocks=True, lstrip_blocks=True, autoescape=False)


def render(name, **context):
    """The text of template NAME filled with CONTEXT."""
    return environment().get_template(name).render(**context)


def write_atomic(path, text):
    """A temporary in the same directory, flushed, synced and renamed over
    the page (a symlink's target is replaced, the link stays)."""
    path = os.path.realpath(path)
    fd, tmp = tempfile.mkstemp(dir=os.path.dirname(path), prefix="." + os.path.basename(path) + ".tmp")
    try:
        with os.fdopen(fd, "w") as f:
            f.write(text)
            f.flush()
            os.fsync(f.fileno())
        os.chmod(tmp, 0o644)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise
