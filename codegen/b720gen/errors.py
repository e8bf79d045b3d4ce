"""Located errors: the one place the generator turns a position in a file into a diagnostic.

Every check, in every module, reports through an ErrorList (directly, or through a Ctx for one
file): errors are collected across all files and printed gcc/nanopb style,
`tables/aero/lift.yaml:14:7: error: ...` followed by its `note:` lines, sorted by file, line and
column (errors at the same place keep the order they were found in). Nothing is emitted when the
list is not empty (STYLE.md section 4).
"""
import difflib
from dataclasses import dataclass
from typing import List, Tuple


@dataclass(frozen=True)
class Mark:
    """A position in a file, as editors and CI annotate it."""

    path: str  # repo-relative
    line: int  # 1-based
    col: int  # 1-based

    def __str__(self):
        return f"{self.path}:{self.line}:{self.col}"

    @classmethod
    def of_yaml(cls, path, yaml_mark):
        """PyYAML's marks are 0-based; ours are 1-based."""
        return cls(path, yaml_mark.line + 1, yaml_mark.column + 1)

    def right(self, cols):
        """The mark `cols` columns further along the same line (a column inside a scalar)."""
        return Mark(self.path, self.line, self.col + cols)


@dataclass(frozen=True)
class Diagnostic:
    mark: Mark
    message: str
    notes: Tuple[str, ...] = ()


class ErrorList:
    """Every error of a run, in the order found."""

    def __init__(self):
        self.items: List[Diagnostic] = []

    def add(self, mark, msg, *notes):
        self.items.append(Diagnostic(mark, msg, tuple(notes)))

    def __bool__(self):
        return bool(self.items)

    def __len__(self):
        return len(self.items)

    def render(self):
        out = []
        for d in sorted(self.items, key=lambda d: (d.mark.path, d.mark.line, d.mark.col)):
            out.append(f"{d.mark}: error: {d.message}")
            for n in d.notes:
                out.append(f"{d.mark}: note: {n}")
        return "\n".join(out)


class Ctx:
    """One file's view of the error list: errors at YAML nodes of that file."""

    def __init__(self, relpath, errors):
        self.path = relpath
        self.errors = errors

    def mark(self, node):
        return Mark.of_yaml(self.path, node.start_mark)

    def err(self, node, msg, *notes):
        """An error at a YAML node (its first character)."""
        self.errors.add(self.mark(node), msg, *notes)

    def err_at(self, mark, msg, *notes):
        """An error at a mark worked out otherwise (a column inside a scalar, a YAML parser mark)."""
        self.errors.add(mark, msg, *notes)

    def err_file(self, msg, line=1):
        """An error about the file as a whole (it cannot be opened, read or parsed into nodes)."""
        self.errors.add(Mark(self.path, line, 1), msg)

    def scalar_mark(self, node, col_offset):
        """The mark of column `col_offset` of a scalar's text (past its opening quote when quoted)."""
        return self.mark(node).right(col_offset if node.style is None else col_offset + 1)


def did_you_mean(word, choices):
    """A note naming the closest of `choices` to a likely typo, or no note."""
    close = difflib.get_close_matches(word, sorted(choices), n=1)
    return (f"did you mean '{close[0]}'?",) if close else ()
