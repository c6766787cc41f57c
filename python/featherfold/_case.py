"""Case files and aircraft files from Python: parameters read and changed by key path, as the case files'
``overrides:`` change them (docs/CASE_FILES.md, Aircraft files, includes and overrides)."""

from __future__ import annotations

import json
import math
import os
import sys
import tempfile
import weakref
import shutil
from typing import Any, Dict, Iterator, List, Mapping, Optional, Tuple, Union

from . import _featherfold as _ff

__all__ = ["Case", "Aircraft", "Node", "Scale", "scale", "load", "new_case"]

PathLike = Union[str, "os.PathLike[str]"]
_HERE = os.path.dirname(os.path.abspath(__file__))


class Scale:
    """``{scale: k}`` of an override: multiplies a number, or every row of a table column."""

    def __init__(self, factor: float) -> None:
        self.factor = float(factor)

    def __repr__(self) -> str:
        return f"featherfold.scale({self.factor!r})"


def scale(factor: float) -> Scale:
    """The override value that multiplies the value at a key path by ``factor`` (``case[k] = scale(2)``)."""
    return Scale(factor)


def _caller() -> Tuple[str, int]:
    """File and line of the first frame outside this package: where an override was typed."""
    f = sys._getframe(1)
    while f is not None and os.path.dirname(os.path.abspath(f.f_code.co_filename)) == _HERE:
        f = f.f_back  # type: ignore[assignment]
    return (f.f_code.co_filename, f.f_lineno) if f is not None else ("<python>", 0)


def _plain(value: Any) -> Any:
    """NumPy scalars and arrays as Python numbers and lists."""
    if hasattr(value, "tolist") and not isinstance(value, (str, bytes)):
        return value.tolist()
    if isinstance(value, tuple):
        return [_plain(v) for v in value]
    if isinstance(value, list):
        return [_plain(v) for v in value]
    if isinstance(value, dict):
        return {str(k): _plain(v) for k, v in value.items()}
    return value


def _number_text(v: float) -> str:
    if math.isnan(v):
        return ".nan"
    if math.isinf(v):
        return ".inf" if v > 0 else "-.inf"
    return repr(v)  # the shortest decimal that reads back as exactly v


def _override_value(value: Any) -> Tuple[str, str]:
    """(kind, text) of an override value as the compiled core takes it."""
    if isinstance(value, Scale):
        return "scale", _number_text(value.factor)
    value = _plain(value)
    if isinstance(value, bool):
        return "value", "true" if value else "false"
    if isinstance(value, int):
        return "value", str(value)
    if isinstance(value, float):
        return "value", _number_text(value)
    if isinstance(value, str):
        return "value", value
    return "yaml", json.dumps(value)  # a list or map (JSON is YAML)


def _is_table(v: Any) -> bool:
    return isinstance(v, dict) and isinstance(v.get("columns"), list) and isinstance(v.get("rows"), list)


def _lookup(root: Any, key_path: str) -> Any:
    """The value at a dotted key path; at a table, the key names a column (its values, one per row)."""
    node = root
    walked = ""
    for part in key_path.split("."):
        if _is_table(node) and part in node["columns"]:
            c = node["columns"].index(part)
            return [row[c] if isinstance(row, list) and c < len(row) else None for row in node["rows"]]
        if not isinstance(node, dict) or part not in node:
            under = f" under '{walked}'" if walked else ""
            raise KeyError(f"no key '{part}'{under}")
        node = node[part]
        walked = f"{walked}.{part}" if walked else part
    return node


class Node:
    """A map inside a case (``case.rotor``, ``case.airframe.wing``): its keys read as attributes or items,
    set as attributes (an override of the case at that key path); a table's columns read by name."""

    __slots__ = ("_case", "_path")

    def __init__(self, case: "Case", path: str) -> None:
        object.__setattr__(self, "_case", case)
        object.__setattr__(self, "_path", path)

    def _value(self) -> Any:
        return _lookup(self._case.resolved(), self._path)

    def __getattr__(self, name: str) -> Any:
        if name.startswith("__"):
            raise AttributeError(name)
        try:
            return self[name]
        except KeyError as e:
            raise AttributeError(f"{self._path}: {e.args[0]}") from None

    def __getitem__(self, key: str) -> Any:
        path = f"{self._path}.{key}"
        v = self._case[path]
        return Node(self._case, path) if isinstance(v, dict) else v

    def __setattr__(self, name: str, value: Any) -> None:
        if name not in self:
            raise AttributeError(f"{self._path} has no key {name!r} (set new keys with case.set)")
        self._case.set(f"{self._path}.{name}", value)

    def __setitem__(self, key: str, value: Any) -> None:
        self._case.set(f"{self._path}.{key}", value)

    def __contains__(self, key: object) -> bool:
        v = self._value()
        return isinstance(key, str) and ((isinstance(v, dict) and key in v) or (_is_table(v) and key in v["columns"]))

    def __dir__(self) -> List[str]:
        v = self._value()
        keys = list(v) if isinstance(v, dict) else []
        return keys + (list(v["columns"]) if _is_table(v) else [])

    def to_dict(self) -> Any:
        """The map as plain Python data (a copy)."""
        return json.loads(json.dumps(self._value()))

    def __repr__(self) -> str:
        return f"<featherfold.Node {self._path}: {self._value()!r}>"


class Case:
    """A case file with overrides set from Python.

    Reading ``case["rotor.precone_deg"]`` gives the value the readers see (the aircraft file merged in, the
    file's own ``overrides:`` and those set here applied), in the case's units, as written; at a table
    column (``"airframe.wing.sections.gj"``) the column's values. Setting ``case[key] = value`` (or
    ``case.set``, or an attribute: ``case.rotor.precone_deg = 2``) adds an override of that key path: the
    same machinery as a case file's ``overrides:`` and a study's cases, so the run equals the run of a case
    file holding the same override. ``case[key] = featherfold.scale(k)`` (or ``case.scale``) multiplies a
    number or every row of a table column. Problems are reported at the Python file and line that set
    the value.
    """

    def __init__(self, path: PathLike, _overrides: Optional[List[Tuple[Any, ...]]] = None) -> None:
        object.__setattr__(self, "path", os.fspath(path))
        object.__setattr__(self, "_overrides", list(_overrides or []))
        object.__setattr__(self, "_cache", None)
        object.__setattr__(self, "_keep", None)  # a temporary folder this case lives in (new_case)

    # --- parameters by key path ---
    def resolved(self) -> Dict[str, Any]:
        """The whole case as its readers see it (a dict; do not modify it: use set)."""
        if self._cache is None:
            object.__setattr__(self, "_cache", _ff.resolve(self.path, self._overrides))
        return self._cache  # type: ignore[return-value]

    def to_dict(self) -> Dict[str, Any]:
        """The resolved case as plain Python data (a copy)."""
        return json.loads(json.dumps(self.resolved()))

    def __getitem__(self, key_path: str) -> Any:
        return _lookup(self.resolved(), key_path)

    def get(self, key_path: str, default: Any = None) -> Any:
        try:
            return self[key_path]
        except KeyError:
            return default

    def __contains__(self, key_path: object) -> bool:
        return isinstance(key_path, str) and self.get(key_path, _MISSING) is not _MISSING

    def __setitem__(self, key_path: str, value: Any) -> None:
        self.set(key_path, value)

    def set(self, key_path: str, value: Any) -> "Case":
        """Overrides the value at a dotted key path (every key above the last must exist; the last may be new
        and is then checked by the section's reader when the case runs). A plain value replaces earlier
        overrides of the same key; ``scale(k)`` multiplies what is there. Returns the case."""
        file, line = _caller()
        kind, text = _override_value(value)
        kept = [o for o in self._overrides if not (o[0] == key_path and kind != "scale")]
        overrides = kept + [(key_path, kind, text, file, line, f"case[{key_path!r}]")]
        _ff.resolve(self.path, overrides)  # a key path that does not exist raises here, at the caller's line
        object.__setattr__(self, "_overrides", overrides)
        object.__setattr__(self, "_cache", None)
        return self

    def scale(self, key_path: str, factor: float) -> "Case":
        """Multiplies the number, or every row of the table column, at a key path by ``factor``."""
        return self.set(key_path, Scale(factor))

    def reset(self, key_path: Optional[str] = None) -> "Case":
        """Removes the overrides set from Python (of one key path, or all)."""
        kept = [o for o in self._overrides if key_path is not None and o[0] != key_path]
        object.__setattr__(self, "_overrides", kept)
        object.__setattr__(self, "_cache", None)
        return self

    @property
    def overrides(self) -> Dict[str, Any]:
        """The overrides set from Python, key path -> value (``{"scale": k}`` for a scale), in order."""
        out: Dict[str, Any] = {}
        for key, kind, text, *_ in self._overrides:
            if kind == "scale":
                out[key] = {"scale": float(text)}
            elif kind == "yaml":
                out[key] = json.loads(text)
            else:
                out[key] = _ff.parse_scalar(text)
        return out

    def copy(self) -> "Case":
        """The same case file with the same overrides (changes to the copy leave this one)."""
        c = Case(self.path, self._overrides)
        object.__setattr__(c, "_keep", self._keep)
        return c

    # --- attributes: the top-level sections ---
    def __getattr__(self, name: str) -> Any:
        if name.startswith("_"):
            raise AttributeError(name)
        root = self.resolved()
        if name not in root:
            raise AttributeError(f"{self.path} has no section or key {name!r}")
        return Node(self, name) if isinstance(root[name], dict) else root[name]

    def __setattr__(self, name: str, value: Any) -> None:
        if name not in self.resolved():
            raise AttributeError(f"{self.path} has no key {name!r} (set new keys with case.set)")
        self.set(name, value)

    def __dir__(self) -> List[str]:
        return sorted(set(super().__dir__()) | set(self.resolved()))

    # --- the aircraft and running ---
    def show(self) -> str:
        """The resolved aircraft as YAML (``featherfold show CASE``), with the overrides set here."""
        return _ff.show(self.path, self._overrides)

    def aircraft(self) -> "Aircraft":
        """The aircraft this case runs (its aircraft file's sections with the case's additions and every
        override applied), as an :class:`Aircraft` to change and save."""
        return Aircraft._from_dict(_ff.parse_yaml(self.show(), self.path))

    def run(self, command: str, **kwargs: Any) -> Any:
        """``featherfold.run(self, command, **kwargs)``."""
        from . import run

        return run(self, command, **kwargs)

    def __repr__(self) -> str:
        return f"<featherfold.Case {self.path}, overrides {self.overrides}>"


_MISSING = object()


def load(path: PathLike) -> Case:
    """Opens a case file (checking that it parses, its aircraft file and its overrides)."""
    c = Case(path)
    c.resolved()
    return c


def _dump(value: Any, indent: int = 0) -> str:
    """JSON (which is YAML) with one line per map key and per table row: readable, and every problem's
    line points at its value."""
    pad = "  " * (indent + 1)
    if isinstance(value, dict):
        if not value:
            return "{}"
        items = [f"{pad}{json.dumps(str(k))}: {_dump(v, indent + 1)}" for k, v in value.items()]
        return "{\n" + ",\n".join(items) + "\n" + "  " * indent + "}"
    if isinstance(value, list):
        if all(not isinstance(v, (dict, list)) for v in value):
            return "[" + ", ".join(_dump(v) for v in value) + "]"
        return "[\n" + ",\n".join(pad + _dump(v, indent + 1) for v in value) + "\n" + "  " * indent + "]"
    if isinstance(value, float):
        if math.isnan(value) or math.isinf(value):
            return json.dumps(_number_text(value))  # an error at the reader, reported at its line
        return repr(value)
    return json.dumps(value)


def _write_yaml(path: str, doc: Mapping[str, Any], what: str) -> None:
    text = f"# featherfold {what}, written by the Python package (JSON is YAML)\n" + _dump(_plain(dict(doc))) + "\n"
    with open(path, "w") as f:
        f.write(text)


class Aircraft:
    """An aircraft file's content as Python data: ``units``, ``title`` and the sections (``rotor``,
    ``airframe``, ``folding``, ``airfoils``), with the same key paths as the YAML (docs/CASE_FILES.md).

    Build one from dicts (``Aircraft(units="SI", rotor={...})``), load one (:meth:`load`), or take the one a
    case runs (:meth:`Case.aircraft`); read and change it by key path (``a["rotor.radius"] = 5.0``; at a table
    column, a list replaces the column); :meth:`save` writes the aircraft file and :meth:`case` a case file
    that includes it. The readers check it when a case runs.
    """

    def __init__(self, units: str = "SI", title: Optional[str] = None, **sections: Any) -> None:
        self.units = units
        self.title = title
        self.sections: Dict[str, Any] = {k: _plain(v) for k, v in sections.items()}

    @classmethod
    def _from_dict(cls, d: Mapping[str, Any]) -> "Aircraft":
        d = dict(d)
        units = d.pop("units", "SI")
        title = d.pop("title", None)
        return cls(units, title, **d)

    @classmethod
    def load(cls, path: PathLike) -> "Aircraft":
        """Reads an aircraft file (YAML)."""
        return cls._from_dict(_ff.load_yaml(os.fspath(path)))

    def to_dict(self) -> Dict[str, Any]:
        d: Dict[str, Any] = {"units": self.units}
        if self.title is not None:
            d["title"] = self.title
        d.update(json.loads(json.dumps(self.sections)))
        return d

    def __getitem__(self, key_path: str) -> Any:
        return _lookup(self.sections, key_path)

    def __setitem__(self, key_path: str, value: Any) -> None:
        parts = key_path.split(".")
        node: Any = self.sections
        for i, part in enumerate(parts[:-1]):
            if _is_table(node) and part in node["columns"]:
                raise KeyError(f"'{'.'.join(parts[:i + 1])}' is a table column")
            if not isinstance(node, dict):
                raise KeyError(f"'{'.'.join(parts[:i])}' is not a map")
            node = node.setdefault(part, {})
        last = parts[-1]
        value = _plain(value)
        if _is_table(node) and last in node["columns"]:
            c = node["columns"].index(last)
            if len(value) != len(node["rows"]):
                raise ValueError(f"{key_path}: {len(value)} values for {len(node['rows'])} rows")
            for row, v in zip(node["rows"], value):
                row[c] = v
            return
        if not isinstance(node, dict):
            raise KeyError(f"'{'.'.join(parts[:-1])}' is not a map")
        node[last] = value

    def save(self, path: PathLike) -> str:
        """Writes the aircraft file; returns its path."""
        path = os.fspath(path)
        _write_yaml(path, self.to_dict(), "aircraft file")
        return path

    def case(self, path: Optional[PathLike] = None, title: Optional[str] = None, **sections: Any) -> Case:
        """A case of this aircraft: writes the aircraft file (``aircraft.yaml`` beside the case) and a case
        file (``path``, or ``case.yaml`` in a temporary folder kept while the case lives) with the given
        analysis sections (``fan={...}``, ``flutter={...}``)."""
        return new_case(path, aircraft=self, title=title, **sections)

    def __repr__(self) -> str:
        return f"<featherfold.Aircraft units {self.units}, sections {list(self.sections)}>"


def new_case(path: Optional[PathLike] = None, *, aircraft: Union[Aircraft, PathLike, None] = None,
             units: Optional[str] = None, title: Optional[str] = None, overrides: Optional[Mapping[str, Any]] = None,
             **sections: Any) -> Case:
    """Writes a case file and opens it.

    ``aircraft``: an :class:`Aircraft` (saved as ``aircraft.yaml`` beside the case file) or the path of an
    aircraft file (included by its absolute path); ``units`` defaults to the aircraft's; ``sections`` are the
    case's own (``blade_modes={...}``, ``folding={"fold_angles_deg": [0]}``). Without ``path`` the case lives
    in a temporary folder, removed when the case (and every copy) is gone.
    """
    keep = None
    if path is None:
        keep = tempfile.mkdtemp(prefix="featherfold-case-")
        path = os.path.join(keep, "case.yaml")
    path = os.path.abspath(os.fspath(path))
    folder = os.path.dirname(path)
    doc: Dict[str, Any] = {}
    if isinstance(aircraft, Aircraft):
        aircraft_file = os.path.join(folder, "aircraft.yaml")
        aircraft.save(aircraft_file)
        doc["units"] = units or aircraft.units
        doc["aircraft"] = "aircraft.yaml"
    elif aircraft is not None:
        doc["units"] = units or "SI"
        doc["aircraft"] = os.path.abspath(os.fspath(aircraft))
    else:
        doc["units"] = units or "SI"
    if title is not None:
        doc["title"] = title
    if overrides:
        doc["overrides"] = {k: ({"scale": v.factor} if isinstance(v, Scale) else v) for k, v in overrides.items()}
    doc.update(sections)
    _write_yaml(path, doc, "case file")
    c = load(path)
    if keep is not None:
        holder = _Folder(keep)
        object.__setattr__(c, "_keep", holder)
    return c


class _Folder:
    """A temporary folder removed when the last case holding it is gone."""

    def __init__(self, path: str) -> None:
        self.path = path
        weakref.finalize(self, shutil.rmtree, path, True)
