"""Scene documents: Python dicts in the scene format (docs/scene-format.md), read by the
core's reader. A dict is written as JSON with one value a line, so that the reader's
`line:column` locates the key or value at fault, and that place is told back as the
subscripts of the dict: `scene['objects'][0]['material']['shine']: "shine" must be in [0,1],
got 1.5`."""

import json
import math
import numbers
import re
from collections.abc import Mapping

from . import _illum

_LOCATED = re.compile(r"(\d+):(\d+): (.*)", re.S)


def _where(root, path):
    return root + "".join("[%r]" % (k,) for k in path)


def _scalar(v, root, path):
    if v is None:
        return "null"
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, numbers.Integral):
        return str(int(v))
    if isinstance(v, numbers.Real):
        f = float(v)
        if not math.isfinite(f):
            raise _illum.InputError("%s: %r is not a finite number" % (_where(root, path), v))
        return repr(f)
    if isinstance(v, str):
        return json.dumps(v, ensure_ascii=False)
    raise TypeError("%s: expected a number, a string, a bool, a list or a dict, got %s %r"
                    % (_where(root, path), type(v).__name__, v))


def dump(doc, root="scene"):
    """The document as JSON text, one value a line, and the subscripts of each line."""
    lines, paths = [], []

    def put(text, path):
        lines.append(text)
        paths.append(path)

    def value(v, path, lead):
        if hasattr(v, "tolist") and not isinstance(v, (str, bytes)):  # NumPy arrays, scalars
            v = v.tolist()
        if isinstance(v, Mapping):
            put(lead + "{", path)
            items = list(v.items())
            for i, (k, x) in enumerate(items):
                if not isinstance(k, str):
                    raise TypeError("%s: keys must be strings, got %r" % (_where(root, path), k))
                value(x, path + (k,), json.dumps(k, ensure_ascii=False) + ": ")
                if i + 1 < len(items):
                    lines[-1] += ","
            put("}", path)
        elif isinstance(v, (list, tuple)):
            put(lead + "[", path)
            for i, x in enumerate(v):
                value(x, path + (i,), "")
                if i + 1 < len(v):
                    lines[-1] += ","
            put("]", path)
        else:
            put(lead + _scalar(v, root, path), path)

    value(doc, (), "")
    return "\n".join(lines) + "\n", paths


def parse(doc, base_dir=".", root="scene"):
    """The NativeScene of a document; InputError names the subscripts of the value at fault."""
    text, paths = dump(doc, root)
    name = "<document>"
    try:
        return _illum.parse_scene(text, name, base_dir)
    except _illum.InputError as e:
        message = str(e)
        if message.startswith(name + ":"):
            m = _LOCATED.match(message, len(name) + 1)
            if m:
                line = int(m.group(1))
                path = paths[line - 1] if 0 < line <= len(paths) else ()
                message = "%s: %s" % (_where(root, path), m.group(3))
        raise _illum.InputError(message) from None


def check(label, doc):
    """Reads a document that holds one part, to check it as a scene file's would be; an
    InputError is told as `label: message`, without the document's place."""
    text = json.dumps(doc, ensure_ascii=False, allow_nan=False)
    name = "<" + label + ">"
    try:
        _illum.parse_scene(text, name, ".")
    except _illum.InputError as e:
        message = str(e)
        if message.startswith(name + ":"):
            m = _LOCATED.match(message, len(name) + 1)
            message = m.group(3) if m else message[len(name) + 1:].lstrip()
        raise _illum.InputError("%s: %s" % (label, message)) from None
